"""scripts/plot_quasi_steady.py --thresholds: one figure per plane the threshold CSV covers,
and the capture boundaries taken from a `broach maps` boundaries.csv."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import plot_quasi_steady  # noqa: E402

THRESHOLD_HEADER = ("lambda_over_L,H_over_lambda,Fr_celerity,Fr_saddle_node,Fr_heteroclinic,Fr_melnikov,"
                    "n_saddle_node,n_heteroclinic,n_melnikov,f_N,xi_over_lambda_heteroclinic,status")
BOUNDARY_HEADER = "variant,heading_deg,H_over_lambda,lambda_over_L,kind,from,to,Fr,Fr_below,Fr_above,rule"


def write(path, header, rows):
    with open(path, "w") as f:
        f.write(header + "\n" + "".join(",".join(str(v) for v in r) + "\n" for r in rows))


class ThresholdPlanes(unittest.TestCase):
    def test_every_plane_of_the_csv_gets_a_figure_and_no_other(self):
        with tempfile.TemporaryDirectory() as d:
            rows = [(L, 0.05, 0.4, 0, 0.3, 0.29, 0, 9, 9, 1e4, 0.5, "ok") for L in (1.0, 1.4, 1.8)]
            rows += [(1.4, H, 0.47, 0, 0.3, 0.29, 0, 9, 9, 1e4, 0.5, "ok") for H in (0.03, 0.08)]
            rows += [(1.4, 0.1, 0.47, 0, 0.3, 0.29, 0, 9, 9, 1e4, 0.5, "failed")]
            csv = os.path.join(d, "lines.csv")
            write(csv, THRESHOLD_HEADER, rows)
            names = plot_quasi_steady.plot_thresholds(csv, os.path.join(d, "t"))
            self.assertEqual(sorted(os.path.basename(n) for n in names),
                             ["t_H_at_lambda1.4.png", "t_lambda_at_H0.05.png"])
            for n in names:
                self.assertTrue(os.path.getsize(n) > 0)

    def test_capture_intervals_are_the_heading_zero_boundaries_into_surf_riding_on_the_plane(self):
        rows = [dict(zip(BOUNDARY_HEADER.split(","), r.split(","))) for r in (
            "bare,0,0.05,1.4,surf,marginal,surf-riding,0.31,0.3,0.32,midpoint",
            "bare,0,0.05,1.4,surf,surf-riding,wave-blocking,0.47,0.45,0.5,U0 = c",
            "bare,20,0.05,1.4,surf,none,surf-riding,0.33,0.3,0.35,midpoint",
            "bare,0,0.06,1.4,surf,none,surf-riding,0.33,0.3,0.35,midpoint",
            "bare,0,0.05,1.8,broach,none,broach,0.4,0.35,0.45,midpoint",
            "bare,0,0.05,1.8,surf,,none,0.2,,0.2,lowest labelled grid point (begins at or below)")]
        got = plot_quasi_steady.capture_intervals(rows, "lambda_over_L", "H_over_lambda", 0.05)
        self.assertEqual(got, [(1.4, 0.3, 0.32)])


if __name__ == "__main__":
    unittest.main()
