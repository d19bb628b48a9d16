#!/usr/bin/env python3
"""The paper's claims against a campaign's runs, with Mann-Whitney rank tests.

    paper_claims.py CAMPAIGN [--variants FOLDER] --out FOLDER
    paper_claims.py --from RESULTS --out FOLDER

CAMPAIGN is a serene_campaign folder of the paper's grid (docs/results/paper_budget
was made from the 500 000-evaluation one); a campaign folder inside it (with its own
campaign.json, e.g. paper_budget/serene_sigma_distance) is read as a campaign of its own,
set against the grid in claims.md's "Beyond the paper". --variants names a folder of
campaigns at one budget, one per sub-folder: `default` and the variants of the rules
(docs/choices.md), each compared with `default` run by run. --from reads instead the run
records that `run_records.py collect` put into RESULTS (docs/results/paper_budget) and
writes the same files, byte for byte. Writes into --out: runs.csv (one row per complete run
of every campaign read, every final metric), claims.md (the paper's claims, point by point,
against ours) and, with variants, variants.md. Only complete runs are read; the unfinished
ones are named on stderr. Needs Debian's python3-scipy.
"""
import argparse
import os
import sys

from campaign_comparison import comparison_markdown, every_measure, variant_measures
from rank_tests import compare, deviations_from_median, mean_sd
from run_readings import (EARLY, PAPER, READINGS, RELEASED, THRESHOLD, areas, exploitation_by_area, first_reaching,
                          reaching, reward_at, shares)
from run_records import RecordsError, inputs_of
import serene_checkout  # noqa: F401 (before serene: the checkout's package)
from atomic_write import write_atomically
from serene.results import campaign_folders_in, load_campaign, released_first_reaching

# The harder reward area of each two-area task (docs/spec.md §2): HardMaze's area 0
# is the far end of the maze, Curling's area 1 has half the radius of area 0. The
# arm's three areas are equally easy.
HARDER_AREA = {"hardmaze": 0, "curling": 1}
BASELINES = ("ns", "nsga2", "me", "cmame", "rnd")

INTRODUCTION = """# The paper's claims against our runs

Each claim of the paper's §6 (docs/spec.md §6), per task: our values, mean ± sd over the
seeds, and a Mann-Whitney test, one-sided where the claim is a comparison, two-sided where
it claims no difference; a verdict at p < 0.05. Where the paper's text and the released
analysis (the authors' code that drew the paper's figures) read a measure differently, the
measure names its reading:
- budget split: *paper's text*, each evaluation under the area that rewarded it, the
  unrewarded ones as exploration; *released analysis*, SERENE's NS phase as exploration and
  each of its bootstrap and emitter evaluations under its ancestor's area, whatever the
  reward, and the baselines by reward;
- reward over time: *paper's text*, the returned archives as they stood after that many
  evaluations; *released analysis*, the final archives restricted to the policies evaluated
  by then.

Pace is the evaluations after which an area's max reward is at least %g; a run that never
gets there ranks after every run that does, and the values show the runs that do. Spread
("more variable") is tested on each run's absolute deviation from its algorithm's median,
CMA-ME's against the other algorithm's, one-sided (a rank form of the Brown-Forsythe test);
the values are mean ± sd. scipy takes the exact test without ties and the normal
approximation with them.
""" % THRESHOLD

BEYOND = """## Beyond the paper

The grid's runs (SERENE's σ_i applied per gene, the paper's formula) against each campaign
kept in the grid's folder, whose flags the first column gives, on every measure: two-sided
Mann-Whitney over the complete runs of each (`runs`: the grid's against the campaign's).

"""


def easier_areas(task, count):
    if task in HARDER_AREA:
        return [a for a in range(count) if a != HARDER_AREA[task]]
    return list(range(count))


def run_row(name, run):
    s = run.summary
    n = areas(run)
    evaluations = s["evaluations"]
    row = {
        "campaign": name, "task": s["task"], "algorithm": s["algorithm"], "seed": s["seed"],
        "budget": run.config["budget"], "coverage": s["coverage"],
        "coverage_exploration": s["coverage_exploration"], "uniformity": s["uniformity"],
    }
    for archive, figures in sorted(s["archives"].items()):
        row["%s_coverage" % archive] = figures["coverage"]
        row["%s_size" % archive] = figures["size"]
    for a in range(n):
        row["max_reward_area_%d" % a] = s["max_reward_per_area"][a]
        row["max_reward_archive_area_%d" % a] = s["max_reward_archive_per_area"][a]
        row["evaluations_to_%g_area_%d" % (THRESHOLD, a)] = whole_or_empty(first_reaching(run, a))
    for a in range(n):
        row["max_reward_archive_area_%d_at_%d" % (a, EARLY)] = reward_at(run, a, EARLY, PAPER)
        row["released_max_reward_area_%d_at_%d" % (a, EARLY)] = reward_at(run, a, EARLY, RELEASED)
        row["released_evaluations_to_%g_area_%d" % (THRESHOLD, a)] = whole_or_empty(
            released_first_reaching(run, a, THRESHOLD))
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


def whole_or_empty(evaluations):
    """An evaluation count for runs.csv; empty for inf (never)."""
    return "" if evaluations == float("inf") else int(evaluations)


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


class Claims:
    """The sections of claims.md, each a table of claims."""

    def __init__(self, runs):
        self.runs = runs
        self.sections = []

    def section(self, title):
        self.sections.append((title, []))

    def tasks(self):
        return sorted({task for task, _ in self.runs})

    def have(self, task, *algorithms):
        return all((task, a) in self.runs for a in algorithms)

    def add(self, claim, task, measure, ours, test, verdict):
        self.sections[-1][1].append((claim, task, measure, ours, test, verdict))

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
        lines = [INTRODUCTION]
        for title, rows in self.sections:
            lines += ["## %s" % title, "",
                      "| claim (paper) | task | measure | ours (mean ± sd over seeds) | Mann-Whitney | verdict |",
                      "|---|---|---|---|---|---|"]
            lines += ["| " + " | ".join(row) + " |" for row in rows]
            lines.append("")
        return "\n".join(lines)


def coverage_claims(claims):
    claims.section("Exploration")
    final = lambda run: run.summary["coverage_exploration"]  # noqa: E731 (the paper's reading)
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
    claims.section("Budget")
    for task in claims.tasks():
        if (task, "serene") not in claims.runs:
            continue
        for other in BASELINES:
            if not claims.have(task, other):
                continue
            for reading in READINGS:
                unrewarded = lambda run, reading=reading: shares(run, reading)[0]  # noqa: E731
                claims.comparison("SERENE splits exploration and exploitation more evenly than the baselines", task,
                                  "%s: unrewarded share (tested: its distance from 0.5)" % reading, "serene", other,
                                  lambda run: abs(unrewarded(run) - 0.5), "less", shown=unrewarded)
        serene = claims.runs[(task, "serene")]
        for reading in READINGS:
            split = [s for s in (exploitation_by_area(run, reading) for run in serene) if s]
            measure = "%s: share of exploitation (%d of %d runs exploited)" % (reading, len(split), len(serene))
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
    claims.section("Reward")
    for task in claims.tasks():
        if (task, "serene") not in claims.runs:
            continue
        serene = claims.runs[(task, "serene")]
        count = areas(serene[0])
        for a in easier_areas(task, count):
            for reading in READINGS:
                reached = [reaching(run, a, reading) for run in serene]
                early = sum(1 for r in reached if r <= EARLY)
                claims.add("SERENE nears the maximum on the easier areas in under 10^5 evaluations", task,
                           "%s: evaluations to reach %g in area %d" % (reading, THRESHOLD, a),
                           "serene %s" % mean_sd(reached), "", "holds in %d of %d runs" % (early, len(reached)))
        if task in HARDER_AREA:
            harder = HARDER_AREA[task]
            easier = easier_areas(task, count)[0]
            for reading in READINGS:
                xs = [reaching(run, harder, reading) for run in serene]
                ys = [reaching(run, easier, reading) for run in serene]
                test, verdict = compare(xs, ys, "greater")
                claims.add("SERENE reaches high reward on the harder area later", task,
                           "%s: evaluations to reach %g" % (reading, THRESHOLD),
                           "area %d %s; area %d %s" % (harder, mean_sd(xs), easier, mean_sd(ys)), test, verdict)
        for other, claim in (("me", "ME improves reward more slowly than SERENE"),
                             ("cmame", "CMA-ME improves reward more slowly than SERENE")):
            if not claims.have(task, other):
                continue
            for a in range(count):
                for reading in READINGS:
                    claims.comparison(claim, task, "%s: max reward area %d at %d evaluations" % (reading, a, EARLY),
                                      "serene", other, lambda run: reward_at(run, a, EARLY, reading), "greater")
            for a in range(count):
                for reading in READINGS:
                    claims.comparison(claim, task, "%s: evaluations to reach %g in area %d (pace; never ranks last)"
                                      % (reading, THRESHOLD, a), "serene", other,
                                      lambda run: reaching(run, a, reading), "less")
        if claims.have(task, "ns"):
            for a in range(count):
                claims.comparison("NS reaches high but not maximal reward", task, "final max reward area %d" % a,
                                  "serene", "ns", lambda run: run.summary["max_reward_archive_per_area"][a],
                                  "greater")
    for task in claims.tasks():
        if not claims.have(task, "nsga2"):
            continue
        nsga2 = claims.runs[(task, "nsga2")]
        found = sum(1 for run in nsga2 if max(run.summary["max_reward_per_area"]) > 0)
        claims.add("NSGA-II always finds at least one area", task, "runs rewarded in some area", "", "",
                   "holds in %d of %d runs" % (found, len(nsga2)))
        if task in HARDER_AREA:
            harder = HARDER_AREA[task]
            high = sum(1 for run in nsga2 if run.summary["max_reward_archive_per_area"][harder] >= THRESHOLD)
            claims.add("NSGA-II seldom exploits the harder area", task,
                       "runs reaching %g in area %d" % (THRESHOLD, harder), "", "",
                       "%d of %d runs reach it" % (high, len(nsga2)))


def spread_claims(claims):
    """CMA-ME's spread over seeds against each other algorithm's, on the final coverage and
    each area's final max reward."""
    claims.section("Variability")
    for task in claims.tasks():
        if (task, "cmame") not in claims.runs:
            continue
        cmame = claims.runs[(task, "cmame")]
        measures = [("final coverage", lambda run: run.summary["coverage_exploration"])]
        measures += [("final max reward area %d" % a, lambda run, a=a: run.summary["max_reward_archive_per_area"][a])
                     for a in range(areas(cmame[0]))]
        for other in ("serene",) + BASELINES:
            if other == "cmame" or not claims.have(task, other):
                continue
            for measure, value in measures:
                xs = [value(run) for run in cmame]
                ys = [value(run) for run in claims.runs[(task, other)]]
                test, verdict = compare(deviations_from_median(xs), deviations_from_median(ys), "greater")
                claims.add("CMA-ME is more variable", task,
                           "%s (tested: absolute deviation from the median)" % measure,
                           "cmame %s; %s %s" % (mean_sd(xs), other, mean_sd(ys)), test, verdict)


def read_or_exit(folder, whole=False):
    """A campaign's grid and complete runs; with `whole`, no runs at all unless every run is
    complete (a variant compared on fewer seeds than the defaults would mislead)."""
    try:
        grid, runs, missing = load_campaign(folder, frames=False, genes=False)
    except (OSError, ValueError, KeyError) as error:
        sys.exit("paper_claims.py: error: cannot read campaign %s: %s" % (folder, error))
    if whole and missing:
        print("paper_claims.py: %d runs not complete, campaign left out: %s" % (len(missing), folder), file=sys.stderr)
        return grid, {}
    for path in missing:
        print("paper_claims.py: not complete, left out: %s" % path, file=sys.stderr)
    return grid, runs


def folder_name(folder):
    return os.path.basename(os.path.normpath(folder))


def labelled(name, recorded):
    """A campaign's name in the comparison tables, with the flags it adds to every run."""
    flags = " ".join(recorded.get("run_arguments", []))
    return "%s (`%s`)" % (name, flags) if flags else name


def beyond_markdown(grid_name, grid, nested):
    """claims.md's last section: the grid against each campaign nested in its folder."""
    if not nested:
        return BEYOND + "No campaign is kept in the grid's folder.\n"
    return BEYOND + comparison_markdown(
        ("campaign", grid_name, "that campaign"),
        [(labelled("%s/%s" % (grid_name, name), recorded), grid, runs)
         for name, (recorded, runs) in sorted(nested.items())], every_measure)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("campaign", nargs="?", help="campaign folder of the paper's grid")
    parser.add_argument("--variants", help="folder of campaigns: default/ and one per variant")
    parser.add_argument("--from", dest="results", help="results folder holding the run records (run_records.py)")
    parser.add_argument("--out", required=True, help="folder for runs.csv, claims.md and variants.md")
    args = parser.parse_args()
    if bool(args.campaign) == bool(args.results) or (args.results and args.variants):
        parser.error("give either CAMPAIGN [--variants FOLDER] or --from RESULTS")
    if args.results:
        try:
            args.campaign, args.variants = inputs_of(args.results)
        except RecordsError as error:
            sys.exit("paper_claims.py: error: %s" % error)
    grid_name = folder_name(args.campaign)
    grid = read_or_exit(args.campaign)[1]
    campaigns = {grid_name: grid}
    nested = {}
    for name in campaign_folders_in(args.campaign):
        nested[name] = read_or_exit(os.path.join(args.campaign, name))
        campaigns["%s/%s" % (grid_name, name)] = nested[name][1]
    variants = {}
    for name in campaign_folders_in(args.variants) if args.variants else []:
        variants[name] = read_or_exit(os.path.join(args.variants, name), whole=True)
        campaigns["%s/%s" % (folder_name(args.variants), name)] = variants[name][1]
    rows = [run_row(name, run) for name, runs in campaigns.items() for group in runs.values() for run in group]
    if not rows:
        sys.exit("paper_claims.py: error: no complete run in %s" % args.campaign)
    os.makedirs(args.out, exist_ok=True)
    written = [os.path.join(args.out, "runs.csv")]
    write_atomically(written[-1], runs_csv(rows))
    claims = Claims(grid)
    coverage_claims(claims)
    budget_claims(claims)
    reward_claims(claims)
    spread_claims(claims)
    written.append(os.path.join(args.out, "claims.md"))
    write_atomically(written[-1], claims.markdown() + beyond_markdown(grid_name, grid, nested))
    if args.variants:
        default = variants.pop("default", (None, {}))[1]
        written.append(os.path.join(args.out, "variants.md"))
        write_atomically(written[-1], comparison_markdown(
            ("variant", "default", "variant"),
            [(labelled(name, recorded), default, runs) for name, (recorded, runs) in sorted(variants.items())],
            variant_measures))
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
