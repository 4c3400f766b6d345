// Validation of the physical parameters and branch designs: every bad value names the
// parameter, its value and the allowed range.
#include <gtest/gtest.h>

#include <string>

#include "physical/his_model.h"
#include "physical/physical_parameters.h"
#include "physical/realisation.h"
#include "runtime/errors.h"
#include "tests/physical/test_support.h"

namespace hisnet::physical {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const runtime::ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(PhysicalParameters, DefaultsAreValidAndMatchModelMdSection63) {
  const PhysicalParameters p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.get("system_pressure"), 2.0e6);
  EXPECT_EQ(p.get("precharge_pressure"), 1.5e6);
  EXPECT_EQ(p.get("accumulator_volume"), 1.4e-3);
  EXPECT_EQ(p.get("polytropic_index"), 1.4);
  EXPECT_EQ(p.get("fluid_density"), 870.0);
  EXPECT_EQ(p.get("kinematic_viscosity"), 20e-6);
  EXPECT_EQ(p.get("bulk_modulus"), 1.2e9);
  EXPECT_EQ(p.get("leg_pipe_diameter"), 0.025);
  EXPECT_EQ(p.get("entrained_air_fraction"), 0.005);
  EXPECT_EQ(p.get("leg_pipe_length"), 1.0);
  EXPECT_EQ(p.get("discharge_coefficient"), 0.7);
  for (const auto& e : p.table()) {
    EXPECT_FALSE(e.unit.empty()) << e.name;
    EXPECT_FALSE(e.description.empty()) << e.name;
  }
}

TEST(PhysicalParameters, NegativeVolumeNamesTheParameterAndRange) {
  PhysicalParameters p;
  p.set("accumulator_volume", -1e-3);
  const std::string m = error_of([&] { p.validate(); });
  EXPECT_NE(m.find("accumulator_volume = -0.001"), std::string::npos) << m;
  EXPECT_NE(m.find("[1e-6, 0.1]"), std::string::npos) << m;
}

TEST(PhysicalParameters, PrechargeAboveSystemPressureIsRejected) {
  PhysicalParameters p;
  p.set("precharge_pressure", 2.2e6);
  const std::string m = error_of([&] { p.validate(); });
  EXPECT_NE(m.find("precharge_pressure = 2.2e6"), std::string::npos) << m;
  EXPECT_NE(m.find("p_0 = 2e6"), std::string::npos) << m;
}

TEST(PhysicalParameters, ZeroLegDiameterIsRejected) {
  PhysicalParameters p;
  p.set("leg_pipe_diameter", 0.0);
  const std::string m = error_of([&] { p.validate(); });
  EXPECT_NE(m.find("leg_pipe_diameter = 0"), std::string::npos) << m;
}

TEST(PhysicalParameters, UnknownNameListsTheAllowedOnes) {
  PhysicalParameters p;
  const std::string m = error_of([&] { p.set("accumulator_size", 1.0); });
  EXPECT_NE(m.find("unknown physical parameter 'accumulator_size'"), std::string::npos) << m;
  EXPECT_NE(m.find("accumulator_volume"), std::string::npos) << m;
}

TEST(PhysicalParameters, JsonOverridesAreValidatedWithTheSourceName) {
  PhysicalParameters p;
  const std::string m = error_of([&] {
    p.apply_json(nlohmann::json{{"cylinder_stroke", 5.0}}, "phys.json");
  });
  EXPECT_NE(m.find("phys.json: cylinder_stroke = 5"), std::string::npos) << m;
  EXPECT_THROW(p.apply_json(nlohmann::json{{"valve_model", "magic"}}, "phys.json"),
               runtime::OptionError);
}

TEST(StaticLoads, SpringsCarryTheWeightNotCarriedByTheRods) {
  const auto v = runtime::VehicleParameters::defaults();
  const PhysicalParameters p;
  const StaticLoads s = static_loads(v, p);
  const double rod = 3.14159265358979 * v.D_r * v.D_r / 4;
  EXPECT_NEAR(s.his_force, (p.system_pressure - p.atmospheric_pressure) * rod, 1e-6);
  EXPECT_NEAR(s.spring_preload_R + s.his_force, v.m_s * p.gravity / 2, 1e-6);
  PhysicalParameters high = p;
  high.system_pressure = 5e7;
  high.accumulator.precharge_pressure = 4e7;
  const std::string m = error_of([&] { static_loads(v, high); });
  EXPECT_NE(m.find("system_pressure = 5e7"), std::string::npos) << m;
  EXPECT_NE(m.find("preload would be negative"), std::string::npos) << m;
}

TEST(BranchDesign, APartOfTheWrongKindIsRejected) {
  const PhysicalParameters p;
  BranchDesign b = testing::n17(p);
  b.parts["I"].kind = PartKind::kOrifice;
  const std::string m = error_of([&] { b.validate(); });
  EXPECT_NE(m.find("element 'I' must be realised by a straight pipe"), std::string::npos) << m;
  BranchDesign missing = testing::n17(p);
  missing.parts.erase("C");
  EXPECT_NE(error_of([&] { missing.validate(); }).find("'C'"), std::string::npos);
}

TEST(BranchDesign, ZeroOrificeDiameterInAPartNamesTheElement) {
  const PhysicalParameters p;
  BranchDesign b = testing::n17(p);
  b.parts["R"].orifice.diameter = 0.0;
  const std::string m = error_of([&] { b.validate(); });
  EXPECT_NE(m.find("R.diameter = 0"), std::string::npos) << m;
}

TEST(BranchCircuit, SeriesAddsJunctionsAndParallelSharesNodes) {
  // C | (R + I): C from N to M; R from N to a junction; I from the junction to M.
  const BranchCircuit c = layout_circuit(parse_sp_network("C | (R + I)"));
  ASSERT_EQ(c.num_nodes, 3);
  ASSERT_EQ(c.edges.size(), 3u);
  for (const auto& e : c.edges) {
    if (e.element == "C") {
      EXPECT_EQ(e.a, 0);
      EXPECT_EQ(e.b, 1);
    }
  }
  EXPECT_EQ(layout_circuit(parse_sp_network("R + I + C")).num_nodes, 4);
  EXPECT_EQ(layout_circuit(parse_sp_network("R | I | C")).num_nodes, 2);
}

TEST(Realisation, InitialDesignInvertsTheLinearLaws) {
  const PhysicalParameters p;
  const std::map<std::string, double> values{{"R", 2e8}, {"I", 1e7}, {"C", 5e-10}, {"C_A", 4e-10}};
  const InitialDesign init = initial_design(parse_sp_network("C | (R + I)"), values, p, 2.5e-3);
  const auto lin = linearised_values(init.design, p);
  EXPECT_NEAR(lin.at("I"), 1e7, 1e-6 * 1e7);
  EXPECT_NEAR(lin.at("C"), 5e-10, 1e-6 * 5e-10);
  EXPECT_NEAR(lin.at("C_A"), 4e-10, 1e-6 * 4e-10);
  // The pipe takes half of the series R as laminar friction; the orifice is fitted to the rest.
  EXPECT_NEAR(lin.at("I.R_lam"), 1e8, 1e-6 * 1e8);
  const auto& o = init.design.branch.parts.at("R").orifice;
  EXPECT_NEAR(equivalent_linear_resistance(o.diameter, o.discharge_coefficient, 870.0, 2.5e-3), 1e8,
              1e-3 * 1e8);
  EXPECT_TRUE(init.adjustments.empty());
}

TEST(Realisation, MissingLinearValueNamesTheElement) {
  const PhysicalParameters p;
  const std::string m = error_of([&] {
    initial_design(parse_sp_network("C | (R + I)"), {{"R", 1e8}, {"C_A", 4e-10}}, p, 2e-3);
  });
  EXPECT_NE(m.find("no linear value for element 'I'"), std::string::npos) << m;
}

}  // namespace
}  // namespace hisnet::physical
