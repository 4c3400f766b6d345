// The built-in model provider (runtime::BuiltinModels): networks are matched by structure, not
// by the text a user typed; a network that is not built in is a clear error; the benchmark is a
// role (its element R takes the vehicle's R_a), not an id. No GiNaC: runs in every build.
#include <gtest/gtest.h>

#include <string>

#include "network/sp_network.h"
#include "runtime/errors.h"
#include "runtime/models/builtin_models.h"

namespace hisnet {
namespace {

using runtime::BuiltinModels;
using runtime::NetworkModel;
using runtime::VehicleParameters;

TEST(BuiltinModels, FindsACandidateByStructureInAnySpelling) {
  const BuiltinModels& b = BuiltinModels::instance();
  const auto a = b.find(parse_sp_network("R + (I | C)"), "x");
  const auto c = b.find(parse_sp_network("(C|I)+R"), "y");
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(a->id(), c->id());  // a built-in keeps its own id
  EXPECT_EQ(a->expr(), "R + (I | C)");
  EXPECT_EQ(runtime::structure_key(parse_sp_network("(C|I)+R")), a->signature());
}

TEST(BuiltinModels, FindBuiltinMatchesTextByStructure) {
  // The old text match (spaces removed) did not see through reordering.
  EXPECT_EQ(NetworkModel::find_builtin("(C | I) + R").id(),
            NetworkModel::find_builtin("R + (I | C)").id());
  EXPECT_EQ(NetworkModel::find_builtin("N12").id(), "N12");
  EXPECT_EQ(NetworkModel::find_builtin("R").id(), "benchmark");
  EXPECT_THROW((void)NetworkModel::find_builtin("R + R2"), runtime::OptionError);
}

TEST(BuiltinModels, NetworkNotBuiltInIsAClearError) {
  const BuiltinModels& b = BuiltinModels::instance();
  const SpNetwork n = parse_sp_network("R1 + R2 + C");
  EXPECT_FALSE(b.find(n, "x").has_value());
  try {
    (void)b.model(n, "x");
    FAIL() << "expected ModelUnavailableError";
  } catch (const runtime::ModelUnavailableError& e) {
    EXPECT_NE(std::string(e.what()).find("network R1 + R2 + C is not built in"), std::string::npos)
        << e.what();
  }
}

TEST(BuiltinModels, ANetlistIsNeverBuiltIn) {
  const Netlist n = Netlist::parse("R a 0 1e8\nport P a\n", "r.net");
  EXPECT_FALSE(BuiltinModels::instance().find(n, "r").has_value());
  EXPECT_THROW((void)BuiltinModels::instance().model(n, "r"), runtime::ModelUnavailableError);
}

TEST(BuiltinModels, ModelForTextReadsNamesIdsAndExpressions) {
  const BuiltinModels& b = BuiltinModels::instance();
  EXPECT_EQ(runtime::model_for_text(b, "R").id(), "benchmark");
  EXPECT_EQ(runtime::model_for_text(b, "benchmark").id(), "benchmark");
  EXPECT_EQ(runtime::model_for_text(b, "N17").expr(), "C | (R + I)");
  EXPECT_EQ(runtime::model_for_text(b, "(I + R) | C").id(), "N17");
  EXPECT_THROW((void)runtime::model_for_text(b, "R + R2"), runtime::ModelUnavailableError);
}

TEST(BenchmarkRole, TheBenchmarksResistanceDefaultsToTheVehiclesRa) {
  VehicleParameters v = VehicleParameters::defaults();
  v.set("R_a", 2.5e8);
  const NetworkModel& bench = BuiltinModels::instance().benchmark();
  EXPECT_EQ(bench.id(), "benchmark");
  EXPECT_EQ(bench.vehicle_defaults().at("R"), "R_a");
  EXPECT_EQ(bench.bind(v, {}), (std::vector<double>{2.5e8, v.C_A}));
  EXPECT_EQ(bench.default_values(v).at("R"), 2.5e8);
  // The same evaluator as a plain candidate has no such default.
  const NetworkModel n1 = BuiltinModels::instance().by_id("N1").value();
  EXPECT_TRUE(n1.vehicle_defaults().empty());
  EXPECT_THROW((void)n1.bind(v, {}), runtime::ParameterError);
}

TEST(BenchmarkRole, IsAPropertyOfTheModelNotItsId) {
  const VehicleParameters v = VehicleParameters::defaults();
  const NetworkModel& bench = BuiltinModels::instance().benchmark();
  // Called "benchmark" without the role: R has no value.
  const NetworkModel named("benchmark", bench.expr(), bench.parameters(), nullptr,
                           BuiltinModels::instance().host());
  EXPECT_THROW((void)named.bind(v, {}), runtime::ParameterError);
  EXPECT_EQ(named.default_values(v).count("R"), 0u);
  // The role under another id: R takes the vehicle's value.
  NetworkModel other("reference", bench.expr(), bench.parameters(), nullptr,
                     BuiltinModels::instance().host());
  other.set_vehicle_defaults({{"R", "R_a"}});
  EXPECT_EQ(other.bind(v, {}).front(), v.R_a);
  EXPECT_THROW(other.set_vehicle_defaults({{"I", "R_a"}}), runtime::ParameterError);
  EXPECT_THROW(other.set_vehicle_defaults({{"R", "no_such_parameter"}}), runtime::ParameterError);
}

}  // namespace
}  // namespace hisnet

namespace hisnet {
namespace {

// A stand-in for a model that could not be built (runtime::NetworkModel::unavailable): it has
// the id, text and parameters, binds values, and every evaluation throws the reason.
TEST(UnavailableModel, KeepsItsDescriptionAndEveryEvaluationThrowsTheReason) {
  const NetworkModel m = NetworkModel::unavailable("N9", "R1 + (R2 | C)", {"R1", "R2", "C", "C_A"},
                                                   "the compiler failed");
  EXPECT_FALSE(m.is_available());
  EXPECT_EQ(m.unavailable_reason(), "the compiler failed");
  EXPECT_EQ(m.id(), "N9");
  EXPECT_EQ(m.signature(), "R1 + (R2 | C)");
  EXPECT_FALSE(m.has_branch_jacobian());
  const VehicleParameters v;
  const std::vector<double> bound = m.bind(v, {{"R1", 1e8}, {"R2", 1e8}, {"C", 1e-10}});
  ASSERT_EQ(bound.size(), 4u);
  auto expect_reason = [](auto&& call, const char* what) {
    try {
      call();
      ADD_FAILURE() << what << " did not throw";
    } catch (const InternalError& e) {
      EXPECT_NE(
          std::string(e.what()).find("N9 (R1 + (R2 | C)) is unavailable: the compiler failed"),
          std::string::npos)
          << what << ": " << e.what();
    }
  };
  expect_reason([&] { (void)m.branch(bound); }, "branch");
  expect_reason([&] { (void)m.state_space(v, bound); }, "state_space");
  expect_reason([&] { (void)m.transfer_matrix(v, bound); }, "transfer_matrix");
  expect_reason([&] { (void)m.frequency_response(v, bound, {0.0, 1.0}); }, "frequency_response");
  std::vector<double> jacobian;
  expect_reason([&] { m.branch_jacobian(bound, jacobian); }, "branch_jacobian");
  EXPECT_TRUE(NetworkModel::find_builtin("N9").is_available());
}

}  // namespace
}  // namespace hisnet
