// Batch libraries (codegen/models/batch_compile.h): many models compiled in one library give
// the same models as compiled one by one, are found through the cache by structure, and a torn
// or altered batch library is rebuilt rather than loaded.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "codegen/models/batch_compile.h"
#include "codegen/models/compiled_models.h"
#include "codegen/models/derivation_count.h"
#include "network/sp_network.h"

namespace hisnet {
namespace {

namespace fs = std::filesystem;
using runtime::NetworkModel;

codegen::ModelCompilerOptions fresh_cache(const std::string& name) {
  codegen::ModelCompilerOptions o;
  o.jit.cache_dir =
      ::testing::TempDir() + "hisnet-batch-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(o.jit.cache_dir);
  return o;
}

// Networks outside the built-ins (two resistances), served by the checked-in host.
std::vector<SpNetwork> networks() {
  return {parse_sp_network("R1 + (R2 | C)"), parse_sp_network("R1 | (R2 + C)"),
          parse_sp_network("R1 + (R2 | I)"), parse_sp_network("(R1 + I) | R2")};
}

std::vector<fs::path> libraries(const codegen::ModelCompilerOptions& o) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(o.jit.cache_dir)) {
    if (e.path().extension() == ".so") out.push_back(e.path());
  }
  return out;
}

// P and Q of the branch at `points` random element values (log-uniform in the design bounds).
std::vector<double> coefficients_at_random_points(const NetworkModel& m, int points) {
  std::mt19937_64 rng(7);
  std::vector<double> out;
  for (int k = 0; k < points; ++k) {
    std::vector<double> bound;
    for (const std::string& p : m.parameters()) {
      const char kind = p[0];
      const double lo = kind == 'R' ? 1e5 : kind == 'I' ? 1e3 : 1e-13;
      const double hi = kind == 'R' ? 1e11 : kind == 'I' ? 1e10 : 2e-9;
      std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
      bound.push_back(std::exp(u(rng)));
    }
    const auto g = m.branch(bound);
    out.insert(out.end(), g.P.begin(), g.P.end());
    out.insert(out.end(), g.Q.begin(), g.Q.end());
  }
  return out;
}

TEST(BatchCompile, ABatchLibrarysModelsEqualSinglyCompiledOnes) {
  const auto batch = fresh_cache("batch");
  const auto single = fresh_cache("single");
  const codegen::BatchCompileSummary s =
      codegen::compile_in_batches(networks(), codegen::CompiledModels(batch));
  EXPECT_EQ(s.compiled, 4u);
  EXPECT_EQ(s.libraries, 1u);
  EXPECT_EQ(libraries(batch).size(), 1u);  // one compiler run for the four

  // A later provider (another process) finds every model in the batch library: no GiNaC.
  for (const SpNetwork& n : networks()) {
    const std::uint64_t warm = codegen::symbolic_derivations();
    const NetworkModel from_batch = codegen::CompiledModels(batch).model(n, "b");
    EXPECT_EQ(codegen::symbolic_derivations(), warm) << n.to_string();
    const NetworkModel alone = codegen::CompiledModels(single).model(n, "s");
    EXPECT_EQ(from_batch.parameters(), alone.parameters());
    EXPECT_EQ(from_batch.has_branch_jacobian(), alone.has_branch_jacobian());
    const auto a = coefficients_at_random_points(from_batch, 5);
    const auto b = coefficients_at_random_points(alone, 5);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i], b[i], 1e-13 * std::abs(b[i])) << n.to_string() << " coefficient " << i;
    }
  }
  EXPECT_EQ(libraries(single).size(), 4u);  // one per network
  // Nothing is left to compile the second time.
  const auto again = codegen::compile_in_batches(networks(), codegen::CompiledModels(batch));
  EXPECT_EQ(again.compiled, 0u);
  EXPECT_EQ(again.not_needed, 4u);
  fs::remove_all(batch.jit.cache_dir);
  fs::remove_all(single.jit.cache_dir);
}

TEST(BatchCompile, ATornOrAlteredBatchLibraryIsRebuilt) {
  const auto batch = fresh_cache("torn");
  (void)codegen::compile_in_batches(networks(), codegen::CompiledModels(batch));
  ASSERT_EQ(libraries(batch).size(), 1u);
  const fs::path so = libraries(batch).front();
  const auto size = fs::file_size(so);
  // Computed, and the library unloaded again, before the file is damaged.
  const auto expected =
      coefficients_at_random_points(codegen::CompiledModels(batch).model(networks()[1], "x"), 3);
  for (const char* damage : {"torn", "altered"}) {
    if (std::string(damage) == "torn") {
      fs::resize_file(so, size / 2);
    } else {
      std::fstream f(so, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size / 3));
      f.put('\x5a');
    }
    const NetworkModel m = codegen::CompiledModels(batch).model(networks()[1], "x");
    EXPECT_EQ(fs::file_size(so), size) << damage;  // rebuilt whole
    EXPECT_EQ(coefficients_at_random_points(m, 3), expected) << damage;
  }
  fs::remove_all(batch.jit.cache_dir);
}

}  // namespace
}  // namespace hisnet
