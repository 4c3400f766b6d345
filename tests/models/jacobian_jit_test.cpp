// A network outside generated/, compiled on demand (codegen::model_for_network, runtime/jit),
// has the exact branch Jacobian too: it equals GiNaC's derivative of its closed form at seeded
// random points (relative error <= 1e-10), through NetworkModel::branch_jacobian. One small
// network, since every new source costs a compile.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "codegen/models/model_compiler.h"
#include "network/sp_network.h"
#include "symbolic/half_car.h"
#include "symbolic/sp_impedance.h"
#include "tests/models/exact_evaluation.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

TEST(CompiledNetworkJacobian, EqualsGinacDerivativeAtRandomPoints) {
  // Not among the checked-in candidates (two resistors), so its branch evaluator is compiled;
  // P of degree 3 and Q of degree 2 fit the checked-in host, so only the branch is.
  const SpNetwork network = parse_sp_network("(R1 | C) + (R2 | I)");
  codegen::ModelCompilerOptions options;
  options.jit.cache_dir = ::testing::TempDir() + "hisnet-jacobian-jit";
  const runtime::NetworkModel model = codegen::model_for_network(network, "jit", options);
  ASSERT_TRUE(model.has_branch_jacobian());
  ASSERT_EQ(model.parameters().size(), 5u);  // R1, R2, I, C, C_A in canonical order

  symbolic::SymbolTable t;
  const auto g = symbolic::candidate_branch(symbolic::sp_impedance(network, t), t);
  const runtime::HostModel host = runtime::NetworkModel::builtin_host();
  ASSERT_EQ(model.branch_coefficient_count(), host.deg_p + host.deg_q + 2);
  std::vector<GiNaC::ex> coefficients;
  for (int k = 0; k <= host.deg_p; ++k) coefficients.push_back(g.P.coefficient(k));
  for (int k = 0; k <= host.deg_q; ++k) coefficients.push_back(g.Q.coefficient(k));
  const auto& params = model.parameters();
  const size_t cols = params.size();

  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> e(-1.0, 1.0);
  std::vector<double> out;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> bound;
    GiNaC::exmap values;
    for (const auto& p : params) {
      const double scale = p == "C_A" ? 3.7e-10 : p[0] == 'R' ? 1e8 : p[0] == 'I' ? 1e6 : 1e-10;
      bound.push_back(scale * std::pow(10.0, e(rng)));
      values[t.get(p)] = testing::exact(bound.back());
    }
    model.branch_jacobian(bound, out);
    ASSERT_EQ(out.size(), coefficients.size() * cols);
    testing::ExactEvaluator eval(values);
    for (size_t i = 0; i < coefficients.size(); ++i) {
      std::vector<double> expected(cols);
      double row_scale = 0.0;
      for (size_t j = 0; j < cols; ++j) {
        expected[j] = eval(coefficients[i].diff(t.get(params[j]))).to_double();
        row_scale = std::max(row_scale, std::abs(expected[j]));
      }
      for (size_t j = 0; j < cols; ++j) {
        const double got = out[i * cols + j];
        EXPECT_LE(
            std::abs(got - expected[j]) / (std::abs(expected[j]) + 1e-13 * row_scale + 1e-300),
            1e-10)
            << "d out[" << i << "] / d " << params[j] << ": compiled " << got << ", GiNaC "
            << expected[j] << " (trial " << trial << ")" << hisnet::testing::seed_note(seed);
      }
    }
  }
}

}  // namespace
}  // namespace hisnet
