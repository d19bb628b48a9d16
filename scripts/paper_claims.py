#!/usr/bin/env python3
"""The paper's claims against a campaign's runs, with Mann-Whitney rank tests.

    paper_claims.py CAMPAIGN [--variants FOLDER] --out FOLDER

CAMPAIGN is a serene_campaign folder of the paper's grid (docs/results/paper_budget
was made from the 500 000-evaluation one). --variants names a folder of
campaigns at one budget, one per sub-folder: `default` and the variants of the
rules (docs/choices.md), each compared with `default` run by run. Writes into
--out: runs.csv (one row per complete run of every campaign read, every final
metric), claims.md (the paper's claims, point by point, against ours) and, with
--variants, variants.md. Only complete runs are read; the unfinished ones are
named on stderr. Needs Debian's python3-scipy.
"""
import argparse
import math
import os
import statistics
import sys

from scipy.stats import mannwhitneyu

from serene_results import budget_shares, budget_shares_by_phase, read_campaign, write_atomically

# "Almost the maximum reward" (the maximum is 1): the level whose first crossing
# dates when an area is exploited.
THRESHOLD = 0.9
# The harder reward area of each two-area task (docs/spec.md §2): HardMaze's area 0
# is the far end of the maze, Curling's area 1 has half the radius of area 0. The
# arm's three areas are equally easy.
HARDER_AREA = {"hardmaze": 0, "curling": 1}
# The evaluation count at which "in under 10^5 evaluations" and the pace of the
# reward are read.
EARLY = 100000
ALPHA = 0.05


def areas(run):
    return run["config"]["problem"]["reward_areas"]


def easier_areas(task, count):
    if task in HARDER_AREA:
        return [a for a in range(count) if a != HARDER_AREA[task]]
    return list(range(count))


def value_at(run, name, evaluations):
    """Metrics column `name` at the last row at or before `evaluations`."""
    rows = [row for row in run["metrics"] if float(row["evaluations"]) <= evaluations]
    return float(rows[-1][name]) if rows else 0.0


def first_reaching(run, area, level=THRESHOLD):
    """The first metrics row whose archive max reward in `area` is >= level; inf if none."""
    for row in run["metrics"]:
        if float(row["max_reward_archive_area_%d" % area]) >= level:
            return float(row["evaluations"])
    return math.inf


def exploitation_by_area(run, shares):
    """Each area's part of the exploitation budget (the non-exploration shares, renormalised);
    None for a run that exploited nothing."""
    parts = shares(run, areas(run))[1:]
    total = sum(parts)
    return [p / total for p in parts] if total > 0 else None


def run_row(name, run):
    s = run["summary"]
    n = areas(run)
    evaluations = s["evaluations"]
    row = {
        "campaign": name, "task": s["task"], "algorithm": s["algorithm"], "seed": s["seed"],
        "budget": run["config"]["budget"], "coverage": s["coverage"],
        "coverage_exploration": s["coverage_exploration"], "uniformity": s["uniformity"],
    }
    for archive, figures in sorted(s["archives"].items()):
        row["%s_coverage" % archive] = figures["coverage"]
        row["%s_size" % archive] = figures["size"]
    for a in range(n):
        row["max_reward_area_%d" % a] = s["max_reward_per_area"][a]
        row["max_reward_archive_area_%d" % a] = s["max_reward_archive_per_area"][a]
        reached = first_reaching(run, a)
        row["evaluations_to_%g_area_%d" % (THRESHOLD, a)] = "" if math.isinf(reached) else int(reached)
    row["share_exploration"] = s["evals_exploration"] / evaluations
    for a in range(n):
        row["share_area_%d" % a] = s["evals_per_area"][a] / evaluations
    for phase, count in sorted(s.get("evals_per_phase", {}).items()):
        row["share_phase_%s" % phase] = count / evaluations
    for key, value in sorted(s.get("algorithm_summary", {}).items()):
        row[key] = value
    for key in ("wall_seconds", "evaluation_seconds", "evaluations_per_second"):
        row[key] = s[key]
    return row


def runs_csv(rows):
    header = []
    for row in rows:
        header += [key for key in row if key not in header]
    lines = [",".join(header)]
    for row in rows:
        lines.append(",".join(format_cell(row.get(key, "")) for key in header))
    return "\n".join(lines) + "\n"


def format_cell(value):
    return "%.17g" % value if isinstance(value, float) else str(value)


def mean_sd(values):
    if not values:
        return "no runs"
    finite = [v for v in values if not math.isinf(v)]
    if not finite:
        return "never"
    mean = statistics.mean(finite)
    sd = statistics.stdev(finite) if len(finite) > 1 else 0.0
    text = "%.0f ± %.0f" % (mean, sd) if mean >= 100 else "%.3f ± %.3f" % (mean, sd)
    return text if len(finite) == len(values) else "%s (%d of %d)" % (text, len(finite), len(values))


def compare(a, b, direction):
    """(test text, verdict) of the claim `a direction b`, direction 'greater', 'less' or 'similar'."""
    if len(a) < 2 or len(b) < 2:
        return "too few runs", "not tested"
    if len(set(a) | set(b)) == 1:
        return "all values equal", "holds" if direction == "similar" else "does not hold (equal)"
    if direction == "similar":
        p = mannwhitneyu(a, b, alternative="two-sided").pvalue
        higher = "higher" if statistics.median(a) > statistics.median(b) else "lower"
        return "two-sided p = %.3g" % p, "holds (no difference detected)" if p >= ALPHA else "does not hold (%s)" % higher
    opposite = "less" if direction == "greater" else "greater"
    p = mannwhitneyu(a, b, alternative=direction).pvalue
    p_opposite = mannwhitneyu(a, b, alternative=opposite).pvalue
    if p < ALPHA:
        verdict = "holds"
    elif p_opposite < ALPHA:
        verdict = "opposite"
    else:
        verdict = "not significant"
    return "one-sided p = %.3g" % p, verdict


class Claims:
    """The rows of claims.md."""

    def __init__(self, runs):
        self.runs = runs
        self.rows = []

    def tasks(self):
        return sorted({task for task, _ in self.runs})

    def have(self, task, *algorithms):
        return all((task, a) in self.runs for a in algorithms)

    def add(self, claim, task, measure, ours, test, verdict):
        self.rows.append((claim, task, measure, ours, test, verdict))

    def comparison(self, claim, task, measure, a, b, values, direction, shown=None):
        """Claim `a direction b` on one value per run, `values(run)`; the table shows `shown(run)`
        (default: the values)."""
        xs = [values(run) for run in self.runs[(task, a)]]
        ys = [values(run) for run in self.runs[(task, b)]]
        test, verdict = compare(xs, ys, direction)
        if shown:
            xs = [shown(run) for run in self.runs[(task, a)]]
            ys = [shown(run) for run in self.runs[(task, b)]]
        self.add(claim, task, measure, "%s %s; %s %s" % (a, mean_sd(xs), b, mean_sd(ys)), test, verdict)

    def markdown(self):
        lines = ["| claim (paper) | task | measure | ours (mean ± sd over seeds) | Mann-Whitney | verdict |",
                 "|---|---|---|---|---|---|"]
        lines += ["| " + " | ".join(row) + " |" for row in self.rows]
        return "\n".join(lines) + "\n"


def coverage_claims(claims):
    final = lambda run: run["summary"]["coverage_exploration"]  # noqa: E731 (the paper's reading)
    for task in claims.tasks():
        if claims.have(task, "serene", "ns"):
            claims.comparison("SERENE explores about as well as NS", task, "final coverage", "serene", "ns", final,
                              "similar")
        for other in ("ns", "serene"):
            if claims.have(task, "me", other):
                claims.comparison("ME's final coverage is similar to NS's and SERENE's", task, "final coverage", "me",
                                  other, final, "similar")
        if claims.have(task, "cmame", "me"):
            claims.comparison("CMA-ME explores less than ME", task, "final coverage", "cmame", "me", final, "less")
        if claims.have(task, "nsga2", "ns"):
            claims.comparison("NSGA-II explores poorly", task, "final coverage", "nsga2", "ns", final, "less")
        if task == "redarm" and claims.have(task, "nsga2", "rnd"):
            claims.comparison("on the arm NSGA-II explores less than random search", task, "final coverage", "nsga2",
                              "rnd", final, "less")
        if claims.have(task, "serene", "me"):
            claims.comparison("SERENE's coverage is lower than ME's", task, "final coverage", "serene", "me", final,
                              "less")


def budget_claims(claims):
    unrewarded = lambda run: budget_shares(run, areas(run))[0]  # noqa: E731
    balance = lambda run: abs(unrewarded(run) - 0.5)  # noqa: E731
    for task in claims.tasks():
        if (task, "serene") not in claims.runs:
            continue
        for other in ("ns", "nsga2", "me", "cmame", "rnd"):
            if claims.have(task, other):
                claims.comparison("SERENE splits exploration and exploitation more evenly than the baselines", task,
                                  "unrewarded share (tested: its distance from 0.5)", "serene", other, balance,
                                  "less", shown=unrewarded)
        serene = claims.runs[(task, "serene")]
        for shares, measure in ((budget_shares, "rewarded evaluations"),
                                (budget_shares_by_phase, "emitter evaluations by ancestor area")):
            split = [s for s in (exploitation_by_area(run, shares) for run in serene) if s]
            measure = "share of exploitation, %s (%d of %d runs exploited)" % (measure, len(split), len(serene))
            if task in HARDER_AREA:
                harder = HARDER_AREA[task]
                easier = easier_areas(task, areas(serene[0]))[0]
                xs, ys = [s[harder] for s in split], [s[easier] for s in split]
                test, verdict = compare(xs, ys, "greater")
                claims.add("most of SERENE's exploitation goes to the harder area", task, measure,
                           "area %d %s; area %d %s" % (harder, mean_sd(xs), easier, mean_sd(ys)), test, verdict)
            else:
                by_area = list(zip(*split))
                claims.add("on the arm SERENE's exploitation is split about evenly over the areas", task, measure,
                           "; ".join("area %d %s" % (a, mean_sd(list(v))) for a, v in enumerate(by_area)), "",
                           "see values")


def reward_claims(claims):
    for task in claims.tasks():
        if (task, "serene") not in claims.runs:
            continue
        serene = claims.runs[(task, "serene")]
        count = areas(serene[0])
        for a in easier_areas(task, count):
            reached = [first_reaching(run, a) for run in serene]
            early = sum(1 for r in reached if r <= EARLY)
            claims.add("SERENE nears the maximum on the easier areas in under 10^5 evaluations", task,
                       "evaluations to reach %g in area %d" % (THRESHOLD, a), "serene %s" % mean_sd(reached), "",
                       "holds in %d of %d runs" % (early, len(reached)))
        if task in HARDER_AREA:
            harder = HARDER_AREA[task]
            easier = easier_areas(task, count)[0]
            xs = [first_reaching(run, harder) for run in serene]
            ys = [first_reaching(run, easier) for run in serene]
            test, verdict = compare(xs, ys, "greater")
            claims.add("SERENE reaches high reward on the harder area later", task,
                       "evaluations to reach %g" % THRESHOLD,
                       "area %d %s; area %d %s" % (harder, mean_sd(xs), easier, mean_sd(ys)), test, verdict)
        for other, claim in (("me", "ME improves reward more slowly than SERENE"),
                             ("cmame", "CMA-ME improves reward more slowly than SERENE")):
            if claims.have(task, other):
                for a in range(count):
                    claims.comparison(claim, task, "max reward area %d at %d evaluations" % (a, EARLY), "serene",
                                      other, lambda run: value_at(run, "max_reward_archive_area_%d" % a, EARLY),
                                      "greater")
        if claims.have(task, "ns"):
            for a in range(count):
                claims.comparison("NS reaches high but not maximal reward", task, "final max reward area %d" % a,
                                  "serene", "ns", lambda run: run["summary"]["max_reward_archive_per_area"][a],
                                  "greater")
    for task in claims.tasks():
        if not claims.have(task, "nsga2"):
            continue
        nsga2 = claims.runs[(task, "nsga2")]
        found = sum(1 for run in nsga2 if max(run["summary"]["max_reward_per_area"]) > 0)
        claims.add("NSGA-II always finds at least one area", task, "runs rewarded in some area", "", "",
                   "holds in %d of %d runs" % (found, len(nsga2)))
        if task in HARDER_AREA:
            harder = HARDER_AREA[task]
            high = sum(1 for run in nsga2 if run["summary"]["max_reward_archive_per_area"][harder] >= THRESHOLD)
            claims.add("NSGA-II seldom exploits the harder area", task,
                       "runs reaching %g in area %d" % (THRESHOLD, harder), "", "",
                       "%d of %d runs reach it" % (high, len(nsga2)))


def variant_markdown(default, variants):
    """Each variant against the defaults, per task and metric, over the seeds both hold."""
    lines = ["| variant | task | algorithm | measure | default | variant | Mann-Whitney (two-sided) |",
             "|---|---|---|---|---|---|---|"]
    for name, (grid, runs) in sorted(variants.items()):
        flags = " ".join(grid.get("run_arguments", []))
        for (task, algorithm), group in sorted(runs.items()):
            base = default.get((task, algorithm))
            if not base:
                continue
            measures = [("final coverage", lambda run: run["summary"]["coverage_exploration"])]
            for a in range(areas(group[0])):
                measures.append(("final max reward area %d" % a,
                                 lambda run, a=a: run["summary"]["max_reward_archive_per_area"][a]))
                measures.append(("runs rewarded in area %d" % a,
                                 lambda run, a=a: float(run["summary"]["max_reward_per_area"][a] > 0)))
            if algorithm == "serene":
                for key in ("emitters", "emitters_discarded_at_bootstrap"):
                    measures.append((key.replace("_", " "), lambda run, key=key: run["summary"]["algorithm_summary"][key]))
            for measure, value in measures:
                xs, ys = [value(r) for r in base], [value(r) for r in group]
                if measure.startswith("runs rewarded"):
                    cells = ["%d of %d" % (sum(xs), len(xs)), "%d of %d" % (sum(ys), len(ys)), ""]
                else:
                    test = "all equal" if len(set(xs) | set(ys)) == 1 else "p = %.3g" % mannwhitneyu(
                        xs, ys, alternative="two-sided").pvalue
                    cells = [mean_sd(xs), mean_sd(ys), test]
                lines.append("| " + " | ".join(["%s (`%s`)" % (name, flags), task, algorithm, measure] + cells) + " |")
    return "\n".join(lines) + "\n"


def read_or_exit(folder, whole=False):
    """A campaign's grid and complete runs; with `whole`, no runs at all unless every run is
    complete (a variant compared on fewer seeds than the defaults would mislead)."""
    try:
        grid, runs, missing = read_campaign(folder)
    except (OSError, ValueError, KeyError) as error:
        sys.exit("paper_claims.py: error: cannot read campaign %s: %s" % (folder, error))
    if whole and missing:
        print("paper_claims.py: %d runs not complete, campaign left out: %s" % (len(missing), folder), file=sys.stderr)
        return grid, {}
    for path in missing:
        print("paper_claims.py: not complete, left out: %s" % path, file=sys.stderr)
    return grid, runs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("campaign", help="campaign folder of the paper's grid")
    parser.add_argument("--variants", help="folder of campaigns: default/ and one per variant")
    parser.add_argument("--out", required=True, help="folder for runs.csv, claims.md and variants.md")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    campaigns = {os.path.basename(os.path.normpath(args.campaign)): read_or_exit(args.campaign)}
    if args.variants:
        for name in sorted(os.listdir(args.variants)):
            if os.path.exists(os.path.join(args.variants, name, "campaign.json")):
                campaigns["%s/%s" % (os.path.basename(os.path.normpath(args.variants)), name)] = read_or_exit(
                    os.path.join(args.variants, name), whole=True)
    rows = [run_row(name, run) for name, (_, runs) in campaigns.items() for group in runs.values() for run in group]
    if not rows:
        sys.exit("paper_claims.py: error: no complete run in %s" % args.campaign)
    written = [os.path.join(args.out, "runs.csv")]
    write_atomically(written[-1], runs_csv(rows))
    claims = Claims(campaigns[os.path.basename(os.path.normpath(args.campaign))][1])
    coverage_claims(claims)
    budget_claims(claims)
    reward_claims(claims)
    written.append(os.path.join(args.out, "claims.md"))
    write_atomically(written[-1], claims.markdown())
    if args.variants:
        variants = {name.split("/", 1)[1]: value for name, value in campaigns.items() if "/" in name}
        default = variants.pop("default", (None, {}))[1]
        written.append(os.path.join(args.out, "variants.md"))
        write_atomically(written[-1], variant_markdown(default, variants))
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
