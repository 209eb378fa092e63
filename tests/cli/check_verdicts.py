#!/usr/bin/python3
"""The report's verdict rules (tools/report/verdicts.py) on synthetic samples
whose answer is known by construction: identical distributions give "no
difference" or "inconclusive", never "better"; a shift well past the
threshold gives "better" (or "worse"); an interval straddling the paper's
range is "inconclusive"; the bootstrap's interval covers the true mean about
as often as it says; the Wilson interval matches its closed form.

Usage: check_verdicts.py REPO_ROOT
"""
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.join(sys.argv[1] if len(sys.argv) > 1 else ".", "tools", "report"))
import verdicts  # noqa: E402


def paired_differences(shift, n, rng, spread=1.0):
    """closed loop − paper, seed by seed: each seed's own level cancels."""
    out = []
    for _ in range(n):
        level = rng.gauss(10.0, 3.0)
        out.append((level + shift + rng.gauss(0.0, spread)) - (level + rng.gauss(0.0, spread)))
    return out


class Improves(unittest.TestCase):
    def test_identical_distributions_are_never_better_or_worse(self):
        rng = random.Random(7)
        seen = set()
        for trial in range(60):
            diffs = paired_differences(0.0, 10, rng)
            v = verdicts.improves(verdicts.bootstrap_interval(diffs, seed=trial), threshold=1.5, higher_is_better=True)
            seen.add(v)
        self.assertTrue(seen <= {"no difference", "inconclusive"}, seen)
        self.assertIn("no difference", seen)

    def test_a_shift_past_the_threshold_is_better_and_its_mirror_worse(self):
        rng = random.Random(11)
        diffs = paired_differences(4.0, 10, rng)
        interval = verdicts.bootstrap_interval(diffs)
        self.assertEqual(verdicts.improves(interval, 1.0, higher_is_better=True), "better")
        self.assertEqual(verdicts.improves(interval, 1.0, higher_is_better=False), "worse")
        mirrored = verdicts.bootstrap_interval([-d for d in diffs])
        self.assertEqual(verdicts.improves(mirrored, 1.0, higher_is_better=False), "better")

    def test_a_shift_near_the_threshold_is_not_decided(self):
        self.assertEqual(verdicts.improves((0.5, 1.5), 1.0, True), "inconclusive")
        self.assertEqual(verdicts.improves((-0.2, 0.3), 1.0, True), "no difference")


class Reproduces(unittest.TestCase):
    def test_inside_outside_and_straddling(self):
        self.assertEqual(verdicts.reproduces((0.021, 0.027), (0.02, 0.03)), "reproduced")
        self.assertEqual(verdicts.reproduces((0.012, 0.016), (0.02, 0.03)), "not reproduced (below)")
        self.assertEqual(verdicts.reproduces((0.031, 0.04), (0.02, 0.03)), "not reproduced (above)")
        self.assertEqual(verdicts.reproduces((0.018, 0.022), (0.02, 0.03)), "inconclusive")
        self.assertEqual(verdicts.reproduces((0.40, 0.49), (None, 0.5)), "reproduced")
        self.assertEqual(verdicts.reproduces((1.01, 1.3), (1.0, None)), "reproduced")


class Intervals(unittest.TestCase):
    def test_the_bootstrap_covers_the_true_mean_about_as_often_as_it_says(self):
        rng = random.Random(3)
        covered, trials = 0, 200
        for trial in range(trials):
            xs = [rng.gauss(5.0, 2.0) for _ in range(30)]
            lo, hi = verdicts.bootstrap_interval(xs, seed=trial)
            covered += lo <= 5.0 <= hi
        # Percentile intervals run a little narrow at small n: 95 % nominal, 88-99 % seen.
        self.assertGreater(covered / trials, 0.88)
        self.assertLess(covered / trials, 0.995)

    def test_the_same_runs_give_the_same_interval(self):
        xs = [1.0, 2.0, 4.0, 3.5, 2.2]
        self.assertEqual(verdicts.bootstrap_interval(xs), verdicts.bootstrap_interval(xs))

    def test_wilson_against_its_closed_form(self):
        lo, hi = verdicts.wilson_interval(5, 5)
        self.assertAlmostEqual(lo, 0.5655, places=3)  # 5 of 5: [0.566, 1]
        self.assertAlmostEqual(hi, 1.0)
        lo, hi = verdicts.wilson_interval(0, 10)
        self.assertAlmostEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.2775, places=3)

    def test_a_ratio_of_equal_means_is_about_one(self):
        rng = random.Random(5)
        a = [rng.gauss(2.0, 0.2) for _ in range(20)]
        b = [rng.gauss(2.0, 0.2) for _ in range(20)]
        lo, hi = verdicts.bootstrap_ratio_interval(a, b)
        self.assertLess(lo, 1.0)
        self.assertGreater(hi, 1.0)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=1)
