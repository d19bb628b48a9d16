#!/usr/bin/env python3
"""Wall time of one SERENE run against the number of MPI ranks: a model.

    ant_scaling_model.py [--run FOLDER] [--eval-seconds S] [--batch-overhead-ms MS] ... --out PNG

A run evaluates its batches one after another; only the genomes of one batch
spread over the ranks (docs/cli.md, "Over several MPI ranks"). So each batch
costs ceil(batch / cores) evaluations of wall time plus the spread's messages,
and the run's wall time is the sum over its batches:
- exploration: NS generations of 200 children (docs/spec.md §4);
- bootstrap: per candidate, 6 genomes then 5 generations of 12 (66 evaluations);
- emitter phase: one emitter step of 12 children at a time (N at a time with
  N emitters stepped together, which changes the schedule and so the results).
The shares of the three phases come from a run's summary.json (--run), or
from --shares. Every constant is a measured input; README and
docs/tasks/antmaze.md say where each was measured. Prints a table and draws
the curve (matplotlib) for 1 to 1024 ranks.
"""
import argparse
import json
import math
import os
import sys

GENERATION = 200  # NS: 100 parents x 2 children
EMITTER_STEP = 12  # SERENE: 6 members x 2 children
BOOTSTRAP = (6, 12, 12, 12, 12, 12)  # the first population, then 5 generations


def batch_seconds(size, cores, args, ranks):
    """One batch: its evaluations spread over the cores, plus the spread's messages."""
    overhead = (args.batch_overhead_ms + args.rank_overhead_ms * ranks) / 1000.0 if ranks > 1 else 0.0
    return math.ceil(size / cores) * args.eval_seconds + overhead


def wall_seconds(ranks, args, shares, parallel_emitters=1):
    """(total, per phase) wall seconds of a run of args.budget evaluations on `ranks` ranks."""
    cores = ranks * args.threads
    evaluations = {phase: args.budget * share for phase, share in shares.items()}
    phases = {
        "exploration": evaluations["exploration"] / GENERATION * batch_seconds(GENERATION, cores, args, ranks),
        "bootstrap": evaluations["bootstrap"] / sum(BOOTSTRAP) *
        sum(batch_seconds(size, cores, args, ranks) for size in BOOTSTRAP),
        "emitter": evaluations["emitter"] / (EMITTER_STEP * parallel_emitters) *
        batch_seconds(EMITTER_STEP * parallel_emitters, cores, args, ranks),
    }
    algorithm = args.budget * args.algorithm_ms_per_eval / 1000.0  # serial, on rank 0
    return sum(phases.values()) + algorithm, phases


def shares_of(args):
    if args.run:
        with open(os.path.join(args.run, "summary.json")) as f:
            summary = json.load(f)
        counts = summary["evals_per_phase"]
        total = sum(counts.values())
        return {phase: counts[phase] / total for phase in ("exploration", "bootstrap", "emitter")}
    values = [float(v) for v in args.shares.split(",")]
    if len(values) != 3 or abs(sum(values) - 1) > 1e-9 or min(values) < 0:
        sys.exit("ant_scaling_model.py: error: --shares needs three shares adding up to 1")
    return dict(zip(("exploration", "bootstrap", "emitter"), values))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--run", help="a SERENE run folder: its phase shares")
    parser.add_argument("--shares", default="1,0,0",
                        help="exploration,bootstrap,emitter shares of the budget (default: exploration only)")
    parser.add_argument("--budget", type=int, default=500000)
    parser.add_argument("--eval-seconds", type=float, default=1.5, help="one evaluation on one core")
    parser.add_argument("--threads", type=int, default=1, help="threads per rank")
    parser.add_argument("--batch-overhead-ms", type=float, default=1.0, help="messages of one spread batch")
    parser.add_argument("--rank-overhead-ms", type=float, default=0.05, help="and per rank taking part")
    parser.add_argument("--algorithm-ms-per-eval", type=float, default=0.1,
                        help="the algorithm's own serial work per evaluation (archives, novelty)")
    parser.add_argument("--parallel-emitters", default="1", help="comma-separated N to draw (1 = the paper)")
    parser.add_argument("--out", help="PNG of the curve")
    args = parser.parse_args()
    shares = shares_of(args)
    ranks = [2 ** k for k in range(11)]
    emitters = [int(n) for n in args.parallel_emitters.split(",")]
    print("shares: " + ", ".join("%s %.3f" % item for item in shares.items()))
    print("| ranks | " + " | ".join("wall h (N=%d)" % n for n in emitters) + " | speed-up (N=1) |")
    print("|---|" + "---|" * (len(emitters) + 1))
    one = wall_seconds(1, args, shares)[0]
    for r in ranks:
        walls = [wall_seconds(r, args, shares, n)[0] for n in emitters]
        print("| %d | %s | %.1f |" % (r, " | ".join("%.2f" % (w / 3600) for w in walls), one / walls[0]))
    # With a core for every genome of every batch, each batch costs one evaluation.
    unlimited = argparse.Namespace(**dict(vars(args), batch_overhead_ms=0.0, rank_overhead_ms=0.0))
    floor = wall_seconds(GENERATION, unlimited, shares)[1]
    print("floor (a core per genome, no messages): " +
          ", ".join("%s %.2f h" % (p, s / 3600) for p, s in floor.items()))
    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        dense = sorted(set(int(round(2 ** (k / 8))) for k in range(81)))
        for n in emitters:
            ax.plot(dense, [wall_seconds(r, args, shares, n)[0] / 3600 for r in dense],
                    label="N = %d emitters a batch" % n if len(emitters) > 1 else "model")
        ax.plot(dense, [one / r / 3600 for r in dense], ":", color="grey", label="linear in the ranks")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("MPI ranks (%d thread%s each)" % (args.threads, "s" if args.threads > 1 else ""))
        ax.set_ylabel("wall time of one run (hours)")
        ax.set_title("SERENE, %d evaluations of %.2f s" % (args.budget, args.eval_seconds), fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
        print(args.out)


if __name__ == "__main__":
    main()
