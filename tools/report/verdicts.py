"""The report's two questions, each with its own rule (tools/report/report.py).

1. Does the simulation reproduce the hardware? The paper's controller on the
   realistic plant against a figure the paper reports: the 95 % bootstrap
   interval of our mean over the seeds against the paper's range.
   "reproduced" when the interval lies inside the range, "not reproduced"
   when it lies wholly outside, "inconclusive" when it straddles an end.
2. Does the closed loop improve on the paper's controller? The two on the
   same plant and seeds: the 95 % bootstrap interval of the mean paired
   difference (closed loop minus paper, seed by seed) against a stated
   practical threshold. "better" or "worse" when the whole interval is past
   the threshold on that side, "no difference" when it lies within
   ±threshold, "inconclusive" otherwise.

Fewer than MIN_SAMPLES runs or pairs get no verdict. No rule compares a
simulated controller but the paper's with the hardware.
Resampling is seeded: the same runs give the same intervals.
"""
import math
import random
import statistics

RESAMPLES = 10000
LEVEL = 0.95
# Fewer runs (or pairs) than this get no verdict: a percentile bootstrap of
# a handful of seeds is narrower than what it estimates (assumed: the
# evaluation issue's "at least 10 seeds").
MIN_SAMPLES = 10


def bootstrap_interval(samples, statistic=statistics.fmean, seed=1):
    """(lo, hi), the percentile interval of `statistic` over resamples of
    `samples` drawn with replacement; (x, x) for a single sample."""
    values = list(samples)
    if not values:
        raise ValueError("no samples")
    if len(values) == 1:
        x = statistic(values)
        return x, x
    rng = random.Random(seed)
    n = len(values)
    stats = sorted(statistic([values[rng.randrange(n)] for _ in range(n)]) for _ in range(RESAMPLES))
    tail = (1.0 - LEVEL) / 2.0
    return stats[int(tail * (RESAMPLES - 1))], stats[int(math.ceil((1.0 - tail) * (RESAMPLES - 1)))]


def bootstrap_ratio_interval(numerator, denominator, seed=1):
    """(lo, hi) of mean(numerator) / mean(denominator), each resampled on its own."""
    a, b = list(numerator), list(denominator)
    rng = random.Random(seed)
    ratios = []
    for _ in range(RESAMPLES):
        na = statistics.fmean(a[rng.randrange(len(a))] for _ in a)
        nb = statistics.fmean(b[rng.randrange(len(b))] for _ in b)
        if nb > 0:
            ratios.append(na / nb)
    ratios.sort()
    tail = (1.0 - LEVEL) / 2.0
    return ratios[int(tail * (len(ratios) - 1))], ratios[int(math.ceil((1.0 - tail) * (len(ratios) - 1)))]


def wilson_interval(successes, n, z=1.959964):
    """The 95 % Wilson score interval of a success rate."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def reproduces(interval, paper):
    """Question 1's verdict: our interval against the paper's range [lo, hi] (None: open)."""
    lo, hi = interval
    p_lo, p_hi = paper
    inside = (p_lo is None or lo >= p_lo) and (p_hi is None or hi <= p_hi)
    if inside:
        return "reproduced"
    if p_hi is not None and lo > p_hi:
        return "not reproduced (above)"
    if p_lo is not None and hi < p_lo:
        return "not reproduced (below)"
    return "inconclusive"


def improves(interval, threshold, higher_is_better):
    """Question 2's verdict: the interval of (closed loop − paper) against ±threshold."""
    lo, hi = interval
    if lo > threshold:
        return "better" if higher_is_better else "worse"
    if hi < -threshold:
        return "worse" if higher_is_better else "better"
    if -threshold <= lo and hi <= threshold:
        return "no difference"
    return "inconclusive"
