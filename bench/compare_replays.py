#!/usr/bin/env python3
"""How far two replays of the same genomes (serene_* --eval, e.g. --math exact
and --math fast) are apart: the share of genomes whose BD moved by more than
1e-6 (and more than a 50x50 cell), the largest move, and each replay's 50x50
coverage, the cells both reach and the rewarded share.

    bench/compare_replays.py EXACT.csv FAST.csv --bd-range LOW HIGH
"""
import argparse
import csv
import math


def read(path):
    with open(path) as f:
        return [(float(r["bd_x"]), float(r["bd_y"]), float(r["reward"])) for r in csv.DictReader(f)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--bd-range", nargs=2, type=float, default=[0.0, 1.0], metavar=("LOW", "HIGH"))
    parser.add_argument("--cells", type=int, default=50)
    args = parser.parse_args()
    a, b = read(args.first), read(args.second)
    if len(a) != len(b):
        raise SystemExit("the replays hold %d and %d genomes" % (len(a), len(b)))
    low, high = args.bd_range
    width = (high - low) / args.cells

    def cell(p):
        return tuple(min(args.cells - 1, max(0, int(math.floor((v - low) / width)))) for v in p[:2])

    moves = [math.hypot(p[0] - q[0], p[1] - q[1]) for p, q in zip(a, b)]
    cells_a, cells_b = {cell(p) for p in a}, {cell(q) for q in b}
    n = len(a)
    print("genomes %d; BD moved > 1e-6: %.4f; other cell: %.4f; largest move %.3g" % (
        n, sum(m > 1e-6 for m in moves) / n, sum(cell(p) != cell(q) for p, q in zip(a, b)) / n, max(moves)))
    print("coverage %.4f and %.4f; cells both reach: %d of %d and %d; rewarded %.4f and %.4f" % (
        len(cells_a) / args.cells ** 2, len(cells_b) / args.cells ** 2, len(cells_a & cells_b), len(cells_a),
        len(cells_b), sum(p[2] > 0 for p in a) / n, sum(q[2] > 0 for q in b) / n))


if __name__ == "__main__":
    main()
