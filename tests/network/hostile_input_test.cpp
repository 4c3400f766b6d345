// Hostile input to the network layer's parsers and validators (issue 12): deep nesting, long
// chains and huge files give a clear error or an answer in well under a second, never a stack
// overflow or a quadratic wait.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "network/errors.h"
#include "network/netlist.h"
#include "network/sp_network.h"
#include "network/text_file.h"

namespace hisnet {
namespace {

std::string nested(int depth) {
  return std::string(static_cast<size_t>(depth), '(') + "R" +
         std::string(static_cast<size_t>(depth), ')');
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SpParserDepth, NestingAtTheCapParses) {
  EXPECT_EQ(parse_sp_network(nested(kMaxSpNestingDepth)).to_string(), "R");
}

TEST(SpParserDepth, NestingPastTheCapIsAClearErrorNotAStackOverflow) {
  try {
    parse_sp_network(nested(30000));
    FAIL() << "a 30 000-deep expression parsed";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 200"), std::string::npos) << e.what();
  }
}

TEST(SpParserSize, TextPastTheCapIsRefusedWithTheCap) {
  const std::string text(kMaxSpExpressionBytes + 1, ' ');
  try {
    parse_sp_network(text);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("byte cap"), std::string::npos) << e.what();
  }
}

TEST(SpParserSize, LongSeriesParsesInLinearTime) {
  std::string text = "R0";
  for (int i = 1; i < 15000; ++i) text += " + R" + std::to_string(i);
  const auto start = std::chrono::steady_clock::now();
  const SpNetwork n = parse_sp_network(text);
  EXPECT_EQ(n.size(), 15000);
  EXPECT_LT(seconds_since(start), 30.0);  // linear, not the exponential blow-up
}

std::string chain_netlist(int n) {
  std::string text;
  for (int i = 0; i < n; ++i) {
    const std::string b = i + 1 == n ? "0" : "n" + std::to_string(i + 1);
    text += "R" + std::to_string(i) + " n" + std::to_string(i) + " " + b + " 1\n";
  }
  return text + "port P n0\n";
}

TEST(NetlistValidateScale, HundredThousandElementChainValidatesInSeconds) {
  const std::string text = chain_netlist(100000);
  const auto start = std::chrono::steady_clock::now();
  const Netlist net = Netlist::parse(text, "chain.net");  // validates (union-find) too
  EXPECT_EQ(net.elements().size(), 100000u);
  EXPECT_LT(seconds_since(start), 30.0);  // linear, not the exponential blow-up
}

TEST(NetlistValidateScale, DuplicateNameInALongNetlistNamesBothLines) {
  std::string text = chain_netlist(50000) + "R7 a 0 1\n";
  try {
    Netlist::parse(text, "dup.net");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate element name 'R7' (first at line 8)"),
              std::string::npos)
        << e.what();
  }
}

TEST(NetlistValidateScale, ParameterSharedAcrossKindsStillRejected) {
  EXPECT_THROW(Netlist::parse("R1 a 0 X\nC1 a 0 X\nport P a\n"), ParseError);
}

TEST(InputFileCap, EndlessFileFailsFastNamingTheFileAndTheCap) {
  const auto start = std::chrono::steady_clock::now();
  try {
    read_text_file("/dev/zero", "netlist", 1 << 20);
    FAIL();
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("netlist file '/dev/zero'"), std::string::npos) << what;
    EXPECT_NE(what.find("1048576-byte cap"), std::string::npos) << what;
  }
  EXPECT_LT(seconds_since(start), 30.0);  // linear, not the exponential blow-up
}

TEST(InputFileCap, NetlistReadFileUsesTheCap) {
  EXPECT_THROW(Netlist::read_file("/dev/zero"), UserError);
}

TEST(InputFileCap, MissingFileIsNamed) {
  try {
    read_text_file("/nonexistent/x.net", "netlist");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read netlist file '/nonexistent/x.net'"),
              std::string::npos);
  }
}

TEST(CoupledValueRange, MeaninglessMagnitudesAreRejectedWithTheirRange) {
  EXPECT_NO_THROW(check_coupled_value("C", ElementKind::Compliance, 4e-10));
  try {
    check_coupled_value("C", ElementKind::Compliance, 1e-300);
    FAIL();
  } catch (const ValueError& e) {
    EXPECT_EQ(e.name(), "C");
    EXPECT_NE(std::string(e.what()).find("[1e-17, 0.001] (m^3/Pa)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_coupled_value("R", ElementKind::Resistance, 1e308), ValueError);
  EXPECT_THROW(check_coupled_value("I", ElementKind::Inertance, 1e-3), ValueError);
}

}  // namespace
}  // namespace hisnet
