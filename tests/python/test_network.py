"""hisnet.parse, hisnet.enumerate and hisnet.impedance."""
import os
import unittest

import hisnet
from support import cli_json, temporary_folder


class ParseReadsExpressionsAndNetlists(unittest.TestCase):
    def test_an_expression_gives_its_parameters_kinds_and_one_port(self):
        n = hisnet.parse("R1 + (R2 | C)")
        self.assertEqual(n.parameters, ["R1", "R2", "C"])
        self.assertEqual(n.kinds, {"R1": "R", "R2": "R", "C": "C"})
        self.assertEqual(n.ports, ["P"])
        self.assertEqual(n.expression, str(n))
        self.assertEqual(n.values, {})
        self.assertIn("R1", n.netlist)

    def test_a_netlist_file_gives_its_nodes_and_bound_values(self):
        with temporary_folder() as d:
            path = os.path.join(d, "bridge.net")
            with open(path, "w") as f:
                f.write("port P a b\nR1 a c 1e8\nR2 c b\nC1 a b 2e-10\n")
            n = hisnet.parse(path)
        self.assertIsNone(n.expression)
        self.assertEqual(n.values, {"R1": 1e8, "C1": 2e-10})
        self.assertEqual(sorted(n.nodes), ["a", "b", "c"])
        self.assertEqual(n.kinds["C1"], "C")

    def test_bad_text_is_a_parse_error_with_its_column(self):
        with self.assertRaisesRegex(hisnet.ParseError, r":1:8: missing '\)'"):
            hisnet.parse("R | ( I")

    def test_a_bad_netlist_line_is_a_parse_error_with_file_and_line(self):
        with temporary_folder() as d:
            path = os.path.join(d, "bad.net")
            with open(path, "w") as f:
                f.write("port P a b\nR1 a b -5\n")
            with self.assertRaises(hisnet.ParseError) as caught:
                hisnet.parse(path)
        self.assertIn("bad.net:2:", str(caught.exception))


class EnumerateAndImpedanceReturnWhatTheCliPrints(unittest.TestCase):
    def test_enumerate_equals_the_cli_json(self):
        self.assertEqual(hisnet.enumerate("R=1,I=1,C=1"),
                         cli_json("enumerate", "--elements", "R=1,I=1,C=1"))
        self.assertEqual(hisnet.enumerate("R=1,I=1,C=1")["count"], 17)

    def test_enumerate_takes_the_command_options_as_keywords(self):
        exact = hisnet.enumerate("R=1,C=1", exact=True)
        self.assertEqual(exact, cli_json("enumerate", "--elements", "R=1,C=1", "--exact"))
        self.assertEqual(exact["count"], 2)

    def test_impedance_equals_the_cli_json_closed_form_and_value(self):
        values = {"R": 1e8, "I": 1e5, "C": 1e-9}
        got = hisnet.impedance("R | (I + C)", values=values, s=9.42j)
        want = cli_json("impedance", "R | (I + C)", "--set", "R=1e8,I=1e5,C=1e-9",
                        "--eval", "0+9.42j")
        self.assertEqual(got, want)
        self.assertEqual(got["Z"][0][0]["den"], "C*I*s^2 + C*R*s + 1")

    def test_an_unknown_parameter_is_a_value_error(self):
        with self.assertRaisesRegex(hisnet.ValueError, "no parameter 'Q'"):
            hisnet.impedance("R | C", values={"Q": 1.0})


if __name__ == "__main__":
    unittest.main()
