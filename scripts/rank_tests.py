"""The Mann-Whitney tests of the claims tables, and how their values are shown.

scipy takes the exact test without ties and the normal approximation with them. inf (a run
that never reached a level) ranks after every finite value.
"""
import math
import statistics

from scipy.stats import mannwhitneyu

ALPHA = 0.05


def mean_sd(values):
    """'mean ± sd' over the finite values, '(k of n)' when some are inf; 'never' if all are."""
    if not values:
        return "no runs"
    finite = [v for v in values if not math.isinf(v)]
    if not finite:
        return "never"
    mean = statistics.mean(finite)
    sd = statistics.stdev(finite) if len(finite) > 1 else 0.0
    text = "%.0f ± %.0f" % (mean, sd) if mean >= 100 else "%.3f ± %.3f" % (mean, sd)
    return text if len(finite) == len(values) else "%s (%d of %d)" % (text, len(finite), len(values))


def two_sided(a, b):
    """The two-sided test of a against b, as text."""
    if len(set(a) | set(b)) == 1:
        return "all equal"
    return "p = %.3g" % mannwhitneyu(a, b, alternative="two-sided").pvalue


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


def deviations_from_median(values):
    """Each value's distance from the group's median: the spread test (a rank form of the
    Brown-Forsythe test) compares these between two groups with Mann-Whitney."""
    median = statistics.median(values)
    return [abs(v - median) for v in values]
