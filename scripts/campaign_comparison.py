"""One campaign against another, measure by measure, each a two-sided Mann-Whitney test over
the complete runs both hold of a (task, algorithm): the rule variants against the defaults
(variants.md) and, in claims.md's "Beyond the paper", a campaign nested in the grid's folder
against the grid.
"""
from rank_tests import mean_sd, two_sided
from run_readings import EARLY, READINGS, THRESHOLD, areas, reaching, reward_at, shares

# A measure: (name, value of a run, counted); a counted measure is a yes or no per run, shown
# as how many runs say yes.


def variant_measures(runs):
    """The measures of variants.md."""
    measures = [("final coverage", lambda run: run.summary["coverage_exploration"], False)]
    for a in range(areas(runs[0])):
        measures.append(("final max reward area %d" % a,
                         lambda run, a=a: run.summary["max_reward_archive_per_area"][a], False))
        measures.append(("runs rewarded in area %d" % a,
                         lambda run, a=a: float(run.summary["max_reward_per_area"][a] > 0), True))
    if runs[0].summary["algorithm"] == "serene":
        for key in ("emitters", "emitters_discarded_at_bootstrap"):
            measures.append((key.replace("_", " "), lambda run, key=key: run.summary["algorithm_summary"][key],
                             False))
    return measures


def every_measure(runs):
    """Every final metric of the runs, both readings where they differ: the measures of
    "Beyond the paper"."""
    summary = lambda name: lambda run: run.summary[name]  # noqa: E731
    measures = [("final coverage", summary("coverage_exploration"), False),
                ("final coverage, every evaluation", summary("coverage"), False),
                ("uniformity", summary("uniformity"), False)]
    count = areas(runs[0])
    for a in range(count):
        measures += [
            ("final max reward area %d" % a, lambda run, a=a: run.summary["max_reward_archive_per_area"][a], False),
            ("final max reward area %d, every evaluation" % a,
             lambda run, a=a: run.summary["max_reward_per_area"][a], False),
            ("runs rewarded in area %d" % a, lambda run, a=a: float(run.summary["max_reward_per_area"][a] > 0),
             True)]
        for reading in READINGS:
            measures += [
                ("%s: max reward area %d at %d evaluations" % (reading, a, EARLY),
                 lambda run, a=a, reading=reading: reward_at(run, a, EARLY, reading), False),
                ("%s: evaluations to reach %g in area %d (never ranks last)" % (reading, THRESHOLD, a),
                 lambda run, a=a, reading=reading: reaching(run, a, reading), False)]
    for reading in READINGS:
        measures.append(("%s: unrewarded share" % reading, lambda run, reading=reading: shares(run, reading)[0], False))
        for a in range(count):
            measures.append(("%s: share of area %d" % (reading, a),
                             lambda run, a=a, reading=reading: shares(run, reading)[1 + a], False))
    for key in sorted(runs[0].summary.get("algorithm_summary", {})):
        measures.append((key.replace("_", " "), lambda run, key=key: run.summary["algorithm_summary"][key], False))
    return measures


def comparison_markdown(header, comparisons, measures_of):
    """A table of `header` (campaign, base and other column names) with a row per measure of
    each comparison (label, base runs by (task, algorithm), other runs by (task, algorithm));
    the (task, algorithm)s the base lacks are left out."""
    lines = ["| %s | task | algorithm | runs | measure | %s | %s | Mann-Whitney (two-sided) |" % header,
             "|---|---|---|---|---|---|---|---|"]
    for label, base, other in comparisons:
        for (task, algorithm), group in sorted(other.items()):
            if (task, algorithm) not in base:
                continue
            reference = base[(task, algorithm)]
            runs = "%d vs %d" % (len(reference), len(group))
            for measure, value, counted in measures_of(group):
                xs, ys = [value(r) for r in reference], [value(r) for r in group]
                if counted:
                    cells = ["%d of %d" % (sum(xs), len(xs)), "%d of %d" % (sum(ys), len(ys)), ""]
                else:
                    cells = [mean_sd(xs), mean_sd(ys), two_sided(xs, ys)]
                lines.append("| " + " | ".join([label, task, algorithm, runs, measure] + cells) + " |")
    return "\n".join(lines) + "\n"
