"""hisnet's errors reach Python as exceptions of one hierarchy, with the program's messages."""
import os
import unittest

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
        self.assertIn("state space", hisnet.run(["ss", "--help"]))
        self.assertEqual(hisnet.Model("R").ss()["A"].shape[0], hisnet.ss()["A"].shape[0])


if __name__ == "__main__":
    unittest.main()
