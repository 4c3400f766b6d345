// The pipelines of a host netlist (network/host_pipelines.h): connected parts without the
// reference node, their chamber ports, and every error a host can have, with its text.
#include "network/host_pipelines.h"

#include <gtest/gtest.h>

#include <string>

#include "network/errors.h"

namespace hisnet {
namespace {

Netlist shipped_host() {
  return Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net");
}

std::vector<std::string> element_names(const Netlist& n) {
  std::vector<std::string> out;
  for (const auto& e : n.elements()) out.push_back(e.name);
  return out;
}

TEST(HostPipelines, ShippedHostHasTwoPipelinesSharingOnlyTheReference) {
  const auto pipelines = host_pipelines(shipped_host());
  ASSERT_EQ(pipelines.size(), 2u);
  EXPECT_EQ(element_names(pipelines[0].netlist),
            (std::vector<std::string>{"R_Au", "R_Al", "R_Aa", "C_A"}));
  EXPECT_EQ(pipelines[0].netlist.port_names(), (std::vector<std::string>{"A1", "A2"}));
  EXPECT_EQ(pipelines[0].chambers,
            (std::vector<HostChamber>{HostChamber::LeftUpper, HostChamber::RightLower}));
  EXPECT_EQ(element_names(pipelines[1].netlist),
            (std::vector<std::string>{"R_Bl", "R_Bu", "R_Ba", "C_B"}));
  EXPECT_EQ(pipelines[1].chambers,
            (std::vector<HostChamber>{HostChamber::LeftLower, HostChamber::RightUpper}));
  EXPECT_EQ(pipeline_label(pipelines[1], 1), "pipeline 2 (ports B1, B2)");
}

TEST(HostPipelines, ChamberNamesAreCaseInsensitiveAndLegacyNamesMapToChambers) {
  EXPECT_EQ(chamber_of_port_name("Left_Upper"), HostChamber::LeftUpper);
  EXPECT_EQ(chamber_of_port_name("RIGHT_LOWER"), HostChamber::RightLower);
  EXPECT_EQ(chamber_of_port_name("a2"), HostChamber::RightLower);
  EXPECT_EQ(chamber_of_port_name("B1"), HostChamber::LeftLower);
  EXPECT_EQ(chamber_of_port_name("B2"), HostChamber::RightUpper);
  EXPECT_EQ(chamber_of_port_name("A3"), std::nullopt);
  EXPECT_STREQ(chamber_name(HostChamber::RightUpper), "right_upper");
}

// A one-pipeline-per-side host with chamber-named ports; `extra` is appended.
std::string host_text(const std::string& ports, const std::string& extra = "") {
  return "R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\n"
         "R3 c n 1e8\nR4 d n 1e8\nC2 n 0 1e-10\n" +
         extra + ports;
}
const std::string kPorts =
    "port left_upper a\nport right_lower b\nport left_lower c\nport right_upper d\n";

TEST(HostPipelines, ThreeChambersInOnePipelineAreThreePortsOfIt) {
  const Netlist h = Netlist::parse(
      "R1 a m 1e8\nR2 b m 1e8\nR3 c m 1e8\nC1 m 0 1e-10\nR4 d n 1e8\nC2 n 0 1e-10\n" + kPorts,
      "three.net");
  const auto pipelines = host_pipelines(h);
  ASSERT_EQ(pipelines.size(), 2u);
  EXPECT_EQ(pipelines[0].netlist.port_names(),
            (std::vector<std::string>{"left_upper", "right_lower", "left_lower"}));
  EXPECT_EQ(pipelines[1].netlist.port_names(), (std::vector<std::string>{"right_upper"}));
}

std::string error_of(const std::string& text) {
  try {
    host_pipelines(Netlist::parse(text, "h.net"));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(HostPipelines, PortThatIsNoChamberIsAnErrorAtItsLine) {
  const std::string m = error_of(
      host_text("port left_upper a\nport right_lower b\nport left_lower c\nport front d\n"));
  expect_contains(m, "h.net:10: port front is not a cylinder chamber");
  expect_contains(m, "left_upper, left_lower, right_upper, right_lower");
}

TEST(HostPipelines, ChamberGivenTwiceIsAnError) {
  const std::string m =
      error_of(host_text("port left_upper a\nport right_lower b\nport left_lower c\nport A1 d\n"));
  expect_contains(m, "h.net:10: port A1 is the left_upper chamber, which port left_upper (line 7)");
}

TEST(HostPipelines, MissingChamberIsAnError) {
  const std::string m = error_of(
      "R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\nR3 c n 1e8\nC2 n 0 1e-10\n"
      "port left_upper a\nport right_lower b\nport left_lower c\n");
  expect_contains(m, "h.net: the host has no port for the right_upper chamber");
}

TEST(HostPipelines, PortOnTheReferenceOrBetweenTwoNodesIsAnError) {
  expect_contains(error_of(host_text("port left_upper 0 a\nport right_lower b\nport left_lower c\n"
                                     "port right_upper d\n")),
                  "h.net:7: port left_upper must join its chamber's node to the reference");
  expect_contains(error_of(host_text("port left_upper a b\nport right_lower b\nport left_lower c\n"
                                     "port right_upper d\n")),
                  "h.net:7: port left_upper must join");
}

TEST(HostPipelines, PipelineWithoutPortsIsAnErrorNamingItsFirstElement) {
  const std::string m = error_of(host_text(kPorts, "R9 x 0 1e8\nC9 x 0 1e-10\n"));
  expect_contains(m, "h.net:7: the pipeline of element R9 has no port");
}

TEST(HostPipelines, PipelineWithoutAPathToTheReferenceHasNoImpedance) {
  // Parsing refuses such a host already (its ports are open circuits); a host assembled in code
  // without validate() gets the pipeline's own error. Pipeline 2 joins its chambers by
  // resistances only: a closed pipeline whose pressures are undetermined.
  const Netlist parsed =
      Netlist::parse("R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\nR3 c d 1e8\nC2 d 0 1e-10\n" + kPorts);
  Netlist h;
  for (const auto& e : parsed.elements()) {
    NetlistElement copy = e;
    if (copy.name == "C2") copy.node_a = "c";  // C2 from c to d: nothing reaches 0
    if (copy.name == "C2") copy.node_b = "d";
    h.add_element(copy);
  }
  for (const auto& p : parsed.ports()) h.add_port(p);
  try {
    host_pipelines(h);
    FAIL() << "no error";
  } catch (const SingularNetworkError& e) {
    const std::string m = e.what();
    expect_contains(m, ":8: pipeline 2 (ports left_lower, right_upper) has no impedance");
    expect_contains(m, "no element joins it to the reference node 0");
  }
  EXPECT_THROW(
      Netlist::parse("R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\nR3 c d 1e8\nC2 c d 1e-10\n" + kPorts),
      SingularNetworkError);
}

// The full car's hosts (issue 17, docs/MODEL.md §3.9): eight corner chambers.

Netlist cross_axle_host() {
  return Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_cross_axle.net");
}

TEST(HostPipelines, ShippedCrossAxleHostHasTwoFiveTerminalPipelines) {
  const auto pipelines = host_pipelines(cross_axle_host());
  ASSERT_EQ(pipelines.size(), 2u);
  EXPECT_TRUE(is_full_car_host(pipelines));
  EXPECT_FALSE(is_full_car_host(host_pipelines(shipped_host())));
  // Pipeline A: the left upper chambers with the right lower ones; B the mirror.
  EXPECT_EQ(pipelines[0].chambers,
            (std::vector<HostChamber>{HostChamber::FrontLeftUpper, HostChamber::RearLeftUpper,
                                      HostChamber::FrontRightLower, HostChamber::RearRightLower}));
  EXPECT_EQ(pipelines[1].chambers,
            (std::vector<HostChamber>{HostChamber::FrontLeftLower, HostChamber::RearLeftLower,
                                      HostChamber::FrontRightUpper, HostChamber::RearRightUpper}));
  EXPECT_EQ(pipelines[0].netlist.elements().size(), 14u);  // 4 valves, 4 legs of 2, inlet, C_A
  const auto per_axle = host_pipelines(
      Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_per_axle_full_car.net"));
  ASSERT_EQ(per_axle.size(), 4u);
  EXPECT_TRUE(is_full_car_host(per_axle));
  for (const auto& p : per_axle) EXPECT_EQ(p.chambers.size(), 2u);
}

TEST(HostPipelines, CornerChamberNamesMapToTheirCornerAndSide) {
  EXPECT_EQ(chamber_of_port_name("Front_Left_Upper"), HostChamber::FrontLeftUpper);
  EXPECT_EQ(chamber_of_port_name("REAR_RIGHT_LOWER"), HostChamber::RearRightLower);
  EXPECT_EQ(chamber_of_port_name("front_left"), std::nullopt);
  // Corners in the order of runtime::full_car::Corner: FL, FR, RL, RR.
  const std::vector<std::pair<HostChamber, std::pair<int, bool>>> expected = {
      {HostChamber::FrontLeftUpper, {0, true}},  {HostChamber::FrontLeftLower, {0, false}},
      {HostChamber::FrontRightUpper, {1, true}}, {HostChamber::FrontRightLower, {1, false}},
      {HostChamber::RearLeftUpper, {2, true}},   {HostChamber::RearLeftLower, {2, false}},
      {HostChamber::RearRightUpper, {3, true}},  {HostChamber::RearRightLower, {3, false}}};
  for (const auto& [c, where] : expected) {
    SCOPED_TRACE(chamber_name(c));
    EXPECT_TRUE(is_corner_chamber(c));
    EXPECT_EQ(chamber_corner(c), where.first);
    EXPECT_EQ(chamber_is_upper(c), where.second);
    EXPECT_EQ(chamber_of_port_name(chamber_name(c)), c);
  }
  EXPECT_FALSE(is_corner_chamber(HostChamber::RightLower));
  EXPECT_TRUE(chamber_is_upper(HostChamber::RightUpper));
  EXPECT_FALSE(chamber_is_upper(HostChamber::LeftLower));
}

TEST(HostPipelines, HalfCarAndFullCarChambersInOneHostAreAnError) {
  const std::string m = error_of(
      "R1 a m 1e8\nR2 b m 1e8\nC1 m 0 1e-10\nR3 c n 1e8\nR4 d n 1e8\nC2 n 0 1e-10\n"
      "port left_upper a\nport front_right_lower b\nport left_lower c\nport right_upper d\n");
  expect_contains(m,
                  "h.net:8: port front_right_lower is a full-car chamber, but port left_upper "
                  "(line 7) is a half-car one");
}

TEST(HostPipelines, MissingCornerChamberIsAnErrorNamingIt) {
  std::string text = "C1 m 0 1e-10\n";
  const char* chambers[] = {"front_left_upper",  "front_left_lower", "front_right_upper",
                            "front_right_lower", "rear_left_upper",  "rear_left_lower",
                            "rear_right_upper"};  // rear_right_lower left out
  std::string ports;
  int i = 0;
  for (const char* c : chambers) {
    const std::string node = "x" + std::to_string(i++);
    text += "R" + std::to_string(i) + " " + node + " m 1e8\n";
    ports += std::string("port ") + c + " " + node + "\n";
  }
  const std::string m = error_of(text + ports);
  expect_contains(m, "h.net: the host has no port for the rear_right_lower chamber");
  expect_contains(m, "front_left_upper, front_left_lower");
}

}  // namespace
}  // namespace hisnet
