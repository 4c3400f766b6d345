"""hisnet.Model: ss, tf, bode and simulate against the program's JSON, and their NumPy contracts."""
import gc
import unittest

import numpy as np

import hisnet
from support import N17_VALUES, cli_json, set_text


class StateSpaceEqualsTheCliJsonToTheLastBit(unittest.TestCase):
    def check_network(self, network, values):
        got = hisnet.Model(network, values=values).ss()
        args = ["ss", "--network", network] + (["--set", set_text(values)] if values else [])
        want = cli_json(*args)
        for key in ("A", "B", "C", "D", "D1"):
            a = got[key]
            self.assertEqual(a.dtype, np.float64, key)
            self.assertEqual(a.ndim, 2, key)
            # JSON writes each double in its shortest round-trip form: equal means bit-equal.
            np.testing.assert_array_equal(a, np.array(want[key], dtype=np.float64), err_msg=key)
        self.assertEqual(got["state_names"], want["states"])
        self.assertEqual(got["input_names"], want["inputs"])
        self.assertEqual(got["output_names"], want["outputs"])
        self.assertEqual(got["A"].shape, (len(got["state_names"]), len(got["state_names"])))
        self.assertEqual(got["B"].shape, (len(got["state_names"]), 3))
        self.assertEqual(got["C"].shape, (9, len(got["state_names"])))
        self.assertEqual(got["poles"].dtype, np.complex128)

    def test_the_benchmark(self):
        self.check_network("R", {})

    def test_a_checked_in_candidate_at_given_values(self):
        self.check_network("N17", N17_VALUES)

    def test_a_network_compiled_on_demand(self):
        self.check_network("(R1 | C) + I", {"R1": 3e8, "I": 2e5, "C": 1e-10})

    def test_the_poles_and_the_verdict(self):
        got = hisnet.ss("N17", values=N17_VALUES)
        want = cli_json("ss", "--network", "N17", "--set", set_text(N17_VALUES))
        np.testing.assert_array_equal(got["poles"].real, [p[0] for p in want["poles"]])
        np.testing.assert_array_equal(got["poles"].imag, [p[1] for p in want["poles"]])
        self.assertEqual(got["stable"], want["stable"])
        self.assertTrue(got["stable"])
        self.assertFalse(got["marginal"])

    def test_the_model_reports_its_values_with_the_defaults_filled_in(self):
        m = hisnet.Model("N17", values=N17_VALUES)
        self.assertEqual(m.id, "N17")
        self.assertEqual(m.expression, "C | (R + I)")
        self.assertEqual(m.parameters, ["R", "I", "C", "C_A"])
        self.assertEqual(m.values["R"], 1e8)
        self.assertGreater(m.values["C_A"], 0)
        self.assertFalse(m.is_port_model)


class TransferFunctionsFollowTheNumpyShapeContract(unittest.TestCase):
    def setUp(self):
        self.m = hisnet.Model("N17", values=N17_VALUES)

    def test_a_scalar_gives_a_python_complex_equal_to_the_cli(self):
        got = self.m.tf(9.42j, output="F_R", input="z_rR")
        want = cli_json("tf", "--network", "N17", "--set", set_text(N17_VALUES), "--eval",
                        "0+9.42j")["value"]
        self.assertIsInstance(got, complex)
        self.assertEqual((got.real, got.imag), (want[0], want[1]))

    def test_a_real_scalar_is_taken_as_complex(self):
        self.assertEqual(self.m.tf(2.0), self.m.tf(2.0 + 0j))

    def test_an_array_gives_complex128_of_the_same_shape(self):
        s = 1j * np.linspace(1.0, 100.0, 12).reshape(3, 4)
        h = self.m.tf(s, output="theta", input="M_x")
        self.assertEqual(h.shape, (3, 4))
        self.assertEqual(h.dtype, np.complex128)
        for index in np.ndindex(s.shape):
            self.assertEqual(h[index], self.m.tf(complex(s[index]), output="theta", input="M_x"))

    def test_an_array_of_one_element_stays_an_array_whatever_its_dtype(self):
        for s in (np.array([0.5]), np.array([1]), np.array([0.5j], dtype=np.complex64),
                  [2j], (2j,)):
            h = self.m.tf(s)
            self.assertIsInstance(h, np.ndarray, repr(s))
            self.assertEqual(h.shape, (1,), repr(s))
            self.assertEqual(h.dtype, np.complex128, repr(s))
            self.assertEqual(h[0], self.m.tf(complex(np.asarray(s)[0])), repr(s))
        self.assertIsInstance(self.m.tf(3), complex)

    def test_something_that_is_no_number_is_an_error(self):
        with self.assertRaises(Exception):
            self.m.tf("abc")

    def test_a_list_and_a_non_contiguous_array_are_accepted(self):
        s = 1j * np.arange(1.0, 21.0)
        np.testing.assert_array_equal(self.m.tf(s[::2]), self.m.tf(list(s[::2])))

    def test_bode_equals_the_cli_bode(self):
        got = self.m.bode(0.1, 100.0, 7, output="F_R", input="z_rR")
        want = cli_json("tf", "--network", "N17", "--set", set_text(N17_VALUES), "--bode",
                        "0.1:100:7")["bode"]
        np.testing.assert_array_equal(got["f"], [row[0] for row in want])
        np.testing.assert_array_equal(got["magnitude"], [row[1] for row in want])
        np.testing.assert_array_equal(got["phase_deg"], [row[2] for row in want])
        self.assertEqual(got["value"].dtype, np.complex128)
        # NumPy's and the C++ library's |z| may differ in the last bit.
        np.testing.assert_allclose(np.abs(got["value"]), got["magnitude"], rtol=1e-15)

    def test_module_level_tf_is_the_model_tf(self):
        self.assertEqual(hisnet.tf("N17", 3j, values=N17_VALUES), self.m.tf(3j))
        b = hisnet.bode("N17", 1.0, 10.0, 3, values=N17_VALUES)
        np.testing.assert_array_equal(b["value"], self.m.bode(1.0, 10.0, 3)["value"])


class SimulateReturnsZeroCopyHistoriesWithTheCliPeaks(unittest.TestCase):
    def test_bump_peaks_equal_the_cli(self):
        m = hisnet.Model("N17", values=N17_VALUES)
        r = m.simulate("bump", step=1e-3)
        want = cli_json("simulate", "--network", "N17", "--set", set_text(N17_VALUES),
                        "--scenario", "bump", "--step", "0.001")
        for name, out in want["outputs"].items():
            self.assertEqual(r["peak"][name], out["peak"], name)
            self.assertEqual(r["rms"][name], out["rms"], name)
        self.assertEqual(len(r["t"]), want["samples"])

    def test_histories_are_float64_views_with_samples_as_rows(self):
        r = hisnet.Model("N17", values=N17_VALUES).simulate("fishhook")
        n = len(r["t"])
        self.assertEqual(r["t"].shape, (n,))
        self.assertEqual(r["y"].shape, (n, 9))
        self.assertEqual(r["u"].shape, (n, 3))
        self.assertEqual(r["du"].shape, (n, 3))
        for key in ("t", "y", "u", "du"):
            self.assertEqual(r[key].dtype, np.float64, key)
            self.assertFalse(r[key].flags["OWNDATA"], key)  # a view of the C++ result: no copy
        self.assertEqual(r["output_names"][1], "theta")
        # The views read the right elements: the fishhook is a roll moment alone.
        np.testing.assert_array_equal(r["u"][:, 0], 0.0)
        np.testing.assert_array_equal(r["u"][:, 1], 0.0)
        self.assertGreater(np.max(np.abs(r["u"][:, 2])), 0.0)
        self.assertEqual(r["input_names"], ["z_rL", "z_rR", "M_x"])
        theta = r["y"][:, 1]
        self.assertAlmostEqual(np.max(np.abs(theta)), r["peak"]["theta"], delta=1e-3 * r["peak"]["theta"])
        self.assertEqual(r["t"][1] - r["t"][0], r["step"])

    def test_the_bump_is_under_the_right_wheel_of_its_height(self):
        r = hisnet.Model("R").simulate("bump", bump_height=0.04, step=1e-3)
        np.testing.assert_array_equal(r["u"][:, 0], 0.0)
        self.assertAlmostEqual(np.max(r["u"][:, 1]), 0.04, delta=1e-12)
        np.testing.assert_array_equal(r["u"][:, 2], 0.0)
        k = int(np.argmax(r["u"][:, 1]))
        self.assertGreater(r["du"][k - 5, 1], 0.0)  # rising before the top
        self.assertAlmostEqual(r["t"][k], 0.5 + 0.05, places=9)  # half the bump: L/2 at 10 m/s

    def test_the_arrays_outlive_the_model_and_the_result(self):
        m = hisnet.Model("R")
        y = m.simulate("bump")["y"]
        first = y.copy()
        del m
        gc.collect()
        np.testing.assert_array_equal(y, first)

    def test_module_level_simulate_splits_model_and_load_case_keywords(self):
        r = hisnet.simulate("N17", "bump", values=N17_VALUES, bump_height=0.02)
        s = hisnet.Model("N17", values=N17_VALUES).simulate("bump", bump_height=0.02)
        np.testing.assert_array_equal(r["y"], s["y"])
        self.assertLess(r["peak"]["F_R"], hisnet.simulate("N17", "bump", values=N17_VALUES)["peak"]["F_R"])

    def test_a_rough_road_takes_its_seed(self):
        a = hisnet.simulate("R", "road", road_seed=3, road_duration=1.0)
        b = hisnet.simulate("R", "road", road_seed=4, road_duration=1.0)
        self.assertNotEqual(a["peak"]["F_R"], b["peak"]["F_R"])


if __name__ == "__main__":
    unittest.main()
