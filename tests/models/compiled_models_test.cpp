// The compiled-models provider (codegen::CompiledModels): the built-ins first, then the on-disk
// cache by structure, then one GiNaC derivation. A warm cache serves a second provider (as a
// second process would be) without any derivation; a netlist's values are not part of its
// structure.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "codegen/models/compiled_models.h"
#include "codegen/models/derivation_count.h"
#include "network/netlist.h"
#include "network/sp_network.h"

namespace hisnet {
namespace {

namespace fs = std::filesystem;
using runtime::NetworkModel;
using runtime::VehicleParameters;

// A cache of its own per test, empty at the start.
codegen::ModelCompilerOptions fresh_cache(const std::string& name) {
  codegen::ModelCompilerOptions o;
  o.jit.cache_dir =
      ::testing::TempDir() + "hisnet-compiled-models-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(o.jit.cache_dir);
  return o;
}

std::vector<double> branch_coefficients(const NetworkModel& m, const std::vector<double>& bound) {
  const auto g = m.branch(bound);
  std::vector<double> out = g.P;
  out.insert(out.end(), g.Q.begin(), g.Q.end());
  return out;
}

TEST(CompiledModels, DerivesANewNetworkOnceAndAWarmCacheNeverAgain) {
  const auto options = fresh_cache("warm");
  const SpNetwork network = parse_sp_network("R1 + (R2 | C)");
  const std::uint64_t before = codegen::symbolic_derivations();
  const NetworkModel first = codegen::CompiledModels(options).model(network, "mine");
  EXPECT_EQ(codegen::symbolic_derivations() - before, 1u);  // one derivation per model
  EXPECT_EQ(first.id(), "mine");

  // A second provider (a later process) on the same cache: no GiNaC work at all.
  const std::uint64_t warm = codegen::symbolic_derivations();
  const NetworkModel second = codegen::CompiledModels(options).model(network, "again");
  EXPECT_EQ(codegen::symbolic_derivations(), warm);
  EXPECT_EQ(second.id(), "again");
  EXPECT_EQ(second.parameters(), first.parameters());
  EXPECT_EQ(second.signature(), first.signature());
  EXPECT_EQ(second.has_branch_jacobian(), first.has_branch_jacobian());
  const std::vector<double> bound{1e8, 3e8, 2e-10, 1.5e-9};  // R1, R2, C, C_A
  EXPECT_EQ(branch_coefficients(second, bound), branch_coefficients(first, bound));
}

TEST(CompiledModels, ABuiltInNetworkCostsNoDerivation) {
  const auto options = fresh_cache("builtin");
  const std::uint64_t before = codegen::symbolic_derivations();
  const NetworkModel m =
      codegen::CompiledModels(options).model(parse_sp_network("(C | I) + R"), "mine");
  EXPECT_EQ(codegen::symbolic_derivations(), before);
  EXPECT_EQ(m.expr(), "R + (I | C)");
  EXPECT_NE(m.id(), "mine");                                    // the built-in's own id
  EXPECT_FALSE(fs::exists(options.jit.cache_dir + "/models"));  // nothing compiled
}

TEST(CompiledModels, ANetlistIsCachedByStructureNotByValues) {
  const auto options = fresh_cache("netlist");
  const Netlist a = Netlist::parse("R a m 1e8\nC m 0 1e-10\nport P a\n", "a.net");
  const Netlist b = Netlist::parse("R a m 4e8\nC m 0 3e-10\nport P a\n", "b.net");
  const std::uint64_t before = codegen::symbolic_derivations();
  const NetworkModel ma = codegen::CompiledModels(options).model(a, "a");
  EXPECT_EQ(codegen::symbolic_derivations() - before, 1u);
  const std::uint64_t warm = codegen::symbolic_derivations();
  const NetworkModel mb = codegen::CompiledModels(options).model(b, "b");
  EXPECT_EQ(codegen::symbolic_derivations(), warm);
  EXPECT_EQ(mb.signature(), ma.signature());
  EXPECT_EQ(mb.expr(), "netlist b.net");
  // Each model's defaults are its own netlist's values.
  const VehicleParameters v = VehicleParameters::defaults();
  EXPECT_EQ(mb.default_values(v).at("R"), 4e8);
  EXPECT_EQ(ma.default_values(v).at("R"), 1e8);
}

TEST(CompiledModels, ADamagedCacheRecordIsAMiss) {
  const auto options = fresh_cache("damaged");
  const SpNetwork network = parse_sp_network("R1 + (R2 | I)");
  (void)codegen::CompiledModels(options).model(network, "x");
  for (const auto& e : fs::directory_iterator(options.jit.cache_dir + "/models")) {
    std::ofstream(e.path()) << "{ not json";
  }
  const std::uint64_t before = codegen::symbolic_derivations();
  const NetworkModel m = codegen::CompiledModels(options).model(network, "x");
  EXPECT_EQ(codegen::symbolic_derivations() - before, 1u);  // derived again, then recorded
  EXPECT_EQ(m.parameters(), (std::vector<std::string>{"R1", "R2", "I", "C_A"}));
}

}  // namespace
}  // namespace hisnet
