#include "network/netlist.h"

#include <gtest/gtest.h>

#include "network/errors.h"

namespace hisnet {
namespace {

const char* kPipeline =
    "# benchmark pipeline A\n"
    "R_Au A1 nA 2.5e8\n"
    "R_Al A2 nA R_l   # shared parameter\n"
    "R_Aa nA nC 1e8\n"
    "C_A nC gnd\n"
    "port A1 A1\n"
    "port A2 A2 0\n";

TEST(NetlistParse, ReadsElementsPortsValuesAndParameters) {
  const Netlist n = Netlist::parse(kPipeline, "pipe.net");
  ASSERT_EQ(n.elements().size(), 4u);
  EXPECT_EQ(n.elements()[0].value.value(), 2.5e8);
  EXPECT_EQ(n.elements()[1].parameter, "R_l");
  EXPECT_FALSE(n.elements()[3].value.has_value());
  EXPECT_EQ(n.elements()[3].node_b, "0");  // gnd is the reference
  EXPECT_EQ(n.port_names(), (std::vector<std::string>{"A1", "A2"}));
  EXPECT_EQ(n.parameter_names(), (std::vector<std::string>{"R_Aa", "R_Au", "R_l", "C_A"}));
}

TEST(NetlistParse, TextRoundTrips) {
  const Netlist n = Netlist::parse(kPipeline, "pipe.net");
  const Netlist again = Netlist::parse(n.to_text(), "again");
  EXPECT_EQ(again.to_text(), n.to_text());
}

void expect_parse_error(const std::string& text, int line, int column, const std::string& frag) {
  try {
    Netlist::parse(text, "bad.net");
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.source(), "bad.net");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
  }
}

TEST(NetlistErrors, UnknownElementLetter) {
  expect_parse_error("R1 a 0\nL1 a 0 1\nport P a\n", 2, 1, "unknown element kind 'L'");
}
TEST(NetlistErrors, DuplicateElementName) {
  expect_parse_error("R1 a 0\nR1 a 0\nport P a\n", 2, 1, "duplicate element name 'R1'");
}
TEST(NetlistErrors, NegativeValue) {
  expect_parse_error("R1 a 0 -5\nport P a\n", 1, 8, "out of range");
}
TEST(NetlistErrors, ZeroValue) { expect_parse_error("C1 a 0 0\nport P a\n", 1, 8, "> 0"); }
TEST(NetlistErrors, NonFiniteValue) {
  expect_parse_error("I1 a 0 inf\nport P a\n", 1, 8, "finite");
  expect_parse_error("I1 a 0 nan\nport P a\n", 1, 8, "finite");
}
TEST(NetlistErrors, MalformedValue) {
  expect_parse_error("R1 a 0 1e8x\nport P a\n", 1, 8, "invalid value");
}
TEST(NetlistErrors, TooFewFields) { expect_parse_error("R1 a\nport P a\n", 1, 1, "fields"); }
TEST(NetlistErrors, SelfLoop) { expect_parse_error("R1 a a\nport P a\n", 1, 6, "to itself"); }
TEST(NetlistErrors, DuplicatePort) {
  expect_parse_error("R1 a 0\nport P a\nport P a\n", 3, 6, "duplicate port");
}
TEST(NetlistErrors, ParameterSharedAcrossKinds) {
  expect_parse_error("R1 a b X\nC1 b 0 X\nport P a\n", 2, 8, "parameter 'X'");
}

void expect_topology_error(const std::string& text, const std::string& frag) {
  try {
    Netlist::parse(text, "bad.net");
    FAIL() << "expected an error for:\n" << text;
  } catch (const TopologyError& e) {
    EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
  } catch (const SingularNetworkError& e) {
    EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
  }
}

TEST(NetlistTopology, NodeWithOneConnectionIsNamed) {
  expect_topology_error("R1 a 0\nR2 a b\nport P a\n", "node 'b' has only one connection");
}
TEST(NetlistTopology, PortOnUnusedNode) {
  expect_topology_error("R1 a 0\nport P x\n", "node 'x' is not connected");
}
TEST(NetlistTopology, PortWithoutPathHasNoImpedance) {
  expect_topology_error("R1 a b\nR2 a b\nport P a\n", "impedance does not exist");
}
TEST(NetlistTopology, NoPorts) { expect_topology_error("R1 a 0\nR2 a 0\n", "no ports"); }
TEST(NetlistTopology, UnreachedPart) {
  expect_topology_error("R1 a 0\nR2 b c\nR3 b c\nport P a\n", "no port reaches");
}

TEST(NetlistFromSp, SeriesChainsGetInternalNodes) {
  const Netlist n = Netlist::from_sp_network(parse_sp_network("R + (I | C)"));
  EXPECT_EQ(n.elements().size(), 3u);
  EXPECT_EQ(n.port_names(), (std::vector<std::string>{"P"}));
  EXPECT_EQ(n.nodes(), (std::vector<std::string>{"n1", "p"}));
}

TEST(NetlistFile, MissingFileIsAClearError) {
  EXPECT_THROW(Netlist::read_file("/nonexistent/x.net"), Error);
}

}  // namespace
}  // namespace hisnet
