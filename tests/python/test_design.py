"""hisnet.design runs `hisnet design` in the process and returns its report."""
import importlib.util
import json
import os
import unittest

import numpy as np

import hisnet
from support import temporary_folder


def mat_files_supported():
    with temporary_folder() as d:
        try:
            hisnet.run(["ss", "--mat", os.path.join(d, "probe.mat")])
            return True
        except hisnet.UserError:
            return False


class DesignReturnsTheReportItWrites(unittest.TestCase):
    def test_the_returned_report_is_report_json(self):
        with temporary_folder() as d:
            out = os.path.join(d, "study")
            report = hisnet.design(network=["N4", "N2"], out=out, budget=400, threads=2, seed=3)
            with open(os.path.join(out, "report.json")) as f:
                self.assertEqual(report, json.load(f))
            ids = sorted(c["id"] for c in report["candidates"])
            self.assertEqual(len(ids), 2)
            self.assertIn("best", report)
            # --no-plots unless plots=True: the scripts are written, gnuplot is not run.
            self.assertFalse(any(name.endswith(".png") for name in os.listdir(out)))

    def test_a_rerun_reuses_the_stored_results(self):
        with temporary_folder() as d:
            out = os.path.join(d, "study")
            first = hisnet.design(network="N4", out=out, budget=400, threads=1)
            second = hisnet.design(network="N4", out=out, budget=400, threads=1)
            self.assertEqual([c["reused"] for c in second["candidates"]], [True])
            strip = lambda report: [{k: v for k, v in c.items() if k != "reused"}
                                    for c in report["candidates"]]
            self.assertEqual(strip(first), strip(second))

    @unittest.skipUnless(importlib.util.find_spec("scipy"), "scipy is not installed")
    @unittest.skipUnless(mat_files_supported(), "this build writes no MAT-files (libmatio)")
    def test_the_mat_file_loads_with_scipy(self):
        import scipy.io
        with temporary_folder() as d:
            out = os.path.join(d, "study")
            mat = os.path.join(d, "study.mat")
            report = hisnet.design(network=["N4", "N9"], out=out, budget=400, mat=mat)
            m = scipy.io.loadmat(mat)
            table = m["table"][0, 0]
            np.testing.assert_array_equal(
                table["J"].ravel(),
                [report["benchmark"]["J"], report["optimised_benchmark"]["J"]]
                + [c["J"] for c in report["candidates"]])
            first = m["candidates"][0, 0]
            self.assertEqual(str(first["id"][0]), report["candidates"][0]["id"])
            ss = hisnet.ss(report["candidates"][0]["network"], values=report["candidates"][0]["values"])
            np.testing.assert_array_equal(first["A"], ss["A"])

    def test_a_bad_option_is_refused_before_any_work(self):
        with temporary_folder() as d:
            out = os.path.join(d, "study")
            with self.assertRaisesRegex(hisnet.ValueError, r"--budget: 3 .*out of range"):
                hisnet.design(out=out, budget=3)
            self.assertFalse(os.path.exists(os.path.join(out, "runs.jsonl")))


if __name__ == "__main__":
    unittest.main()
