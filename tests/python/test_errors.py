"""hisnet's errors reach Python as exceptions of one hierarchy, with the program's messages."""
import os
import subprocess
import sys
import unittest

import numpy as np

import hisnet
from support import N17_VALUES, temporary_folder


class ErrorsAreTheCliErrorsAsPythonExceptions(unittest.TestCase):
    def test_the_hierarchy_follows_the_cpp_one_and_the_python_builtins(self):
        for cls in (hisnet.ParseError, hisnet.ValueError, hisnet.TopologyError,
                    hisnet.SingularNetworkError, hisnet.ModelError):
            self.assertTrue(issubclass(cls, hisnet.UserError), cls)
        for cls in (hisnet.ParameterError, hisnet.OptionError):
            self.assertTrue(issubclass(cls, hisnet.ValueError), cls)
        self.assertTrue(issubclass(hisnet.UserError, ValueError))
        self.assertTrue(issubclass(hisnet.InternalError, RuntimeError))
        self.assertTrue(issubclass(hisnet.UserError, hisnet.Error))
        self.assertTrue(issubclass(hisnet.InternalError, hisnet.Error))

    def test_a_value_out_of_range_names_the_option_the_value_and_the_range(self):
        with self.assertRaisesRegex(hisnet.ValueError,
                                    r"^--bump-height: 0.7 is out of range \(0, 0.5\] \(m\)$"):
            hisnet.Model("R").simulate("bump", bump_height=0.7)
        with self.assertRaisesRegex(hisnet.ValueError, r"--set R: -1 is out of range \[10, 1e\+15\]"):
            hisnet.Model("N17", values=dict(N17_VALUES, R=-1.0))

    def test_a_vehicle_parameter_out_of_range_is_a_parameter_error(self):
        with self.assertRaisesRegex(hisnet.ParameterError, "m_s"):
            hisnet.Model("R", values={"m_s": -5.0})

    def test_an_element_without_a_value_is_a_parameter_error(self):
        with self.assertRaisesRegex(hisnet.ParameterError, "parameter 'R' has no value"):
            hisnet.Model("N17")

    def test_an_unknown_output_is_an_option_error_listing_the_outputs(self):
        with self.assertRaisesRegex(hisnet.OptionError, "unknown output 'X'.*F_R"):
            hisnet.Model("R").tf(1j, output="X")

    def test_a_bad_bode_grid_is_a_value_error(self):
        with self.assertRaisesRegex(hisnet.ValueError, r"bode\(fmin=0, fmax=1, n=5\): need 0 < FMIN"):
            hisnet.Model("R").bode(0.0, 1.0, 5)
        with self.assertRaisesRegex(hisnet.ValueError, "N = 1 must be an integer"):
            hisnet.Model("R").bode(1.0, 2.0, 1)

    def test_an_unknown_keyword_is_named(self):
        with self.assertRaisesRegex(hisnet.ValueError, "unknown keyword 'colour'"):
            hisnet.Model("R", colour="red")
        with self.assertRaisesRegex(hisnet.UserError, "--foo"):
            hisnet.Model("R").simulate("bump", foo=1)
        with self.assertRaisesRegex(hisnet.UserError, "skid not in"):
            hisnet.Model("R").simulate("skid")

    def test_a_value_of_the_wrong_type_is_a_value_error(self):
        with self.assertRaisesRegex(hisnet.ValueError, "type object cannot be an option value"):
            hisnet.Model("R").simulate("bump", step=object())

    def test_a_nul_character_is_refused_not_cut(self):
        with self.assertRaisesRegex(hisnet.ValueError, "NUL"):
            hisnet.run(["ss", "--network", "N17\0junk"])
        with self.assertRaisesRegex(hisnet.ValueError, "NUL"):
            hisnet.Model("R").simulate("bump\0x")

    def test_help_as_a_keyword_is_named(self):
        with self.assertRaisesRegex(hisnet.ValueError, "help is not a keyword"):
            hisnet.tf("N17", 1j, values=N17_VALUES, help=True)

    def test_numpy_integers_and_bools_are_taken_exactly(self):
        big = 2**53 + 1
        a = hisnet.simulate("R", "road", road_seed=np.uint64(big), road_duration=1.0)
        b = hisnet.simulate("R", "road", road_seed=big, road_duration=1.0)
        c = hisnet.simulate("R", "road", road_seed=2**53, road_duration=1.0)
        self.assertEqual(a["peak"], b["peak"])
        self.assertNotEqual(a["peak"], c["peak"])
        self.assertEqual(hisnet.enumerate("R=1,C=1", exact=np.True_)["count"], 2)
        self.assertEqual(hisnet.enumerate("R=1,C=1", exact=np.False_)["count"], 4)

    def test_a_bytes_path_is_decoded(self):
        class BytesPath:
            def __fspath__(self):
                return b"/nonexistent-hisnet/vehicle.json"
        with self.assertRaisesRegex(hisnet.UserError, "'/nonexistent-hisnet/vehicle.json'"):
            hisnet.Model("R", vehicle=BytesPath())

    def test_a_missing_vehicle_file_is_named(self):
        with temporary_folder() as d:
            with self.assertRaisesRegex(hisnet.UserError, "nowhere.json"):
                hisnet.Model("R", vehicle=os.path.join(d, "nowhere.json"))

    def test_a_network_without_an_impedance_is_a_singular_network_error(self):
        with temporary_folder() as d:
            path = os.path.join(d, "open.net")
            with open(path, "w") as f:
                f.write("port P a b\nR1 c d 1e8\n")
            with self.assertRaises(hisnet.UserError) as caught:
                hisnet.impedance(path)
        self.assertIsInstance(caught.exception, (hisnet.TopologyError, hisnet.SingularNetworkError))

    def test_an_error_leaves_the_module_usable(self):
        with self.assertRaises(hisnet.Error):
            hisnet.run(["ss", "--network", "N99"])
        # The captured standard output was restored and is captured again.
        self.assertIn("poles", hisnet.run(["ss", "--network", "R"]))
        self.assertIn("state space", hisnet.run(["ss", "--help"]))
        self.assertEqual(hisnet.Model("R").ss()["A"].shape[0], hisnet.ss()["A"].shape[0])


class ThreadsMakingTheirFirstArraysAtOnceDoNotDeadlock(unittest.TestCase):
    def test_four_threads_call_ss_in_a_fresh_interpreter(self):
        # NumPy not imported by the script: the module imports it (pybind11 2.10 would otherwise
        # look it up at the first array, with two threads deadlocking there).
        code = ("import threading, hisnet\n"
                "m = hisnet.Model('R')\n"
                "ts = [threading.Thread(target=lambda: [m.ss() for _ in range(20)]) for _ in range(4)]\n"
                "[t.start() for t in ts]; [t.join() for t in ts]\n"
                "print('done')\n")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             timeout=60)
        self.assertEqual(out.stdout.strip(), "done", out.stderr)


if __name__ == "__main__":
    unittest.main()
