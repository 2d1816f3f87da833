"""bench/peer_ratios.py: the Pareto front, the time at an RMSE on it, and the
frame-rate ratios bench/vtk_peer.py reports (plain python, no VTK needed)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import peer_ratios  # noqa: E402
from peer_ratios import AT_MOST, NOT_REACHED, REACHED  # noqa: E402


def row(renderer, setting, ms, rmse, side=300):
    return {"renderer": renderer, "setting": setting, "width": side, "height": side, "median_ms": ms, "rmse": rmse,
            "share_over_4": 0.0}


class ParetoFront(unittest.TestCase):
    def test_dominated_points_leave_and_the_front_runs_from_finest_to_coarsest(self):
        points = [(100, 0.01, "a"), (50, 0.02, "b"), (60, 0.03, "slower and worse than b"), (10, 0.1, "c"),
                  (50, 0.05, "as fast as b, worse")]
        self.assertEqual([p[2] for p in peer_ratios.pareto_front(points)], ["a", "b", "c"])


class TimeAt(unittest.TestCase):
    # On a power law t = c e^-p, log-log interpolation is exact: any RMSE
    # between two front points gives the law's time (to rounding: 1e-12).
    def test_log_log_interpolation_is_exact_on_a_power_law(self):
        law = lambda e: 7.0 * e ** -1.5  # noqa: E731
        front = peer_ratios.pareto_front([(law(e), e, str(e)) for e in (0.001, 0.004, 0.03)])
        for rmse in (0.0015, 0.004, 0.01, 0.029):
            kind, ms, between = peer_ratios.time_at(front, rmse)
            self.assertEqual(kind, REACHED)
            self.assertAlmostEqual(math.log(ms), math.log(law(rmse)), delta=1e-12)
        self.assertEqual(peer_ratios.time_at(front, 0.01)[2], ["0.004", "0.03"])

    def test_outside_the_front_a_bound_or_not_reached(self):
        front = peer_ratios.pareto_front([(100, 0.01, "fine"), (10, 0.1, "coarse")])
        self.assertEqual(peer_ratios.time_at(front, 0.5), (AT_MOST, 10, ["coarse"]))
        self.assertEqual(peer_ratios.time_at(front, 0.005), (NOT_REACHED, None, []))
        self.assertEqual(peer_ratios.time_at([], 0.05), (NOT_REACHED, None, []))


class Ratios(unittest.TestCase):
    def setUp(self):
        # Ours: t = 1 / e on the front (a factor 10 in time per factor 10 in
        # error), one slow dominated row off it; VTK: two rows; another size
        # apart, where ours is slower.
        self.rows = [row("dovetail", "16", 10, 0.1), row("dovetail", "64", 100, 0.01),
                     row("dovetail", "dominated", 1000, 0.05),
                     row("vtk", "4 mm", 120, 0.02), row("vtk", "1 mm", 400, 0.012), row("vtk", "huge", 5, 0.5),
                     row("dovetail", "16", 1000, 0.1, side=512), row("vtk", "4 mm", 120, 0.02, side=512)]

    def test_at_vtk_rmse_our_time_from_our_front(self):
        entries = peer_ratios.at_equal_error(self.rows, "vtk", "dovetail")
        by_setting = {(e["width"], e["setting"]): e for e in entries}
        four = by_setting[(300, "4 mm")]
        self.assertEqual(four["other_kind"], REACHED)
        self.assertAlmostEqual(four["other_ms"], 1 / 0.02, delta=1e-9)  # on t = 1/e, the dominated row ignored
        self.assertEqual(four["other_between"], "64 .. 16")
        ratio, bound = peer_ratios.frame_rate_ratio(four)
        self.assertAlmostEqual(ratio, 120 / 50.0, delta=1e-9)  # VTK ms / our ms: our frame rate over VTK's
        self.assertEqual(bound, "=")
        # Coarser than our coarsest: our fastest row (10 ms) already beats it, the ratio is at least 5 / 10.
        self.assertEqual(peer_ratios.frame_rate_ratio(by_setting[(300, "huge")]), (0.5, ">="))
        # The other size is measured against its own rows only: 512's single row is coarser than VTK's.
        self.assertEqual(by_setting[(512, "4 mm")]["other_kind"], NOT_REACHED)
        self.assertEqual(peer_ratios.frame_rate_ratio(by_setting[(512, "4 mm")]), (None, "Dovetail"))

    def test_the_converse_at_our_rmse_vtk_time_from_its_front(self):
        entries = peer_ratios.at_equal_error(self.rows, "dovetail", "vtk")
        by_setting = {(e["width"], e["setting"]): e for e in entries}
        fine = by_setting[(300, "64")]  # finer than VTK's 0.012
        self.assertEqual(peer_ratios.frame_rate_ratio(fine), (None, "VTK"))
        coarse = by_setting[(300, "16")]  # between VTK's 4 mm (0.02) and "huge" (0.5)
        vtk_ms = math.exp(math.log(120) + (math.log(0.1) - math.log(0.02)) / (math.log(0.5) - math.log(0.02)) *
                          (math.log(5) - math.log(120)))
        ratio, bound = peer_ratios.frame_rate_ratio(coarse)
        self.assertAlmostEqual(ratio, vtk_ms / 10, delta=1e-9)
        self.assertEqual(bound, "=")

    def test_summary_counts_the_vtk_settings_at_the_target(self):
        entries = peer_ratios.at_equal_error(self.rows, "vtk", "dovetail")
        lines = peer_ratios.summary(entries, 3.0)
        # 300: 4 mm 2.4x, 1 mm 400 / (1 / 0.012) = 4.8x, huge at least 0.5x: one of three at 3x.
        self.assertIn("3x or more at 1 of 3", lines[0])
        self.assertIn("1 at an RMSE Dovetail does not reach", lines[1])
        self.assertIn("at 0 of 1", lines[1])


if __name__ == "__main__":
    unittest.main()
