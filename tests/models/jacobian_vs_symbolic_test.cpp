// The generated Jacobians equal GiNaC's exact derivatives of the closed forms they come from,
// evaluated exactly at seeded random positive points (relative error <= 1e-10 per entry):
// every checked-in branch evaluator (generated/branches_r1i1c1.cpp, d P_k, Q_k / d each element
// value and C_A) and both mechanical state-space evaluators (generated/half_car_state_space.cpp,
// d every entry / d A_g0 .. B_g2).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "generated/branches_r1i1c1.h"
#include "generated/catalogue.h"
#include "generated/half_car_state_space.h"
#include "network/sp_network.h"
#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "symbolic/half_car.h"
#include "symbolic/half_car_state_space.h"
#include "symbolic/sp_impedance.h"
#include "tests/models/exact_evaluation.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

using testing::exact;
using testing::ExactEvaluator;

// Element values over two decades around the typical magnitudes (all positive).
double element_value(std::mt19937_64& rng, const std::string& name) {
  std::uniform_real_distribution<double> e(-1.0, 1.0);
  const double scale = name == "C_A"    ? 3.7e-10
                       : name[0] == 'R' ? 1e8
                       : name[0] == 'I' ? 1e6
                                        : 1e-10;
  return scale * std::pow(10.0, e(rng));
}

// |got - expected| relative to expected, with a floor of 1e-13 of the largest entry of the same
// row (entries that cancel to ~0 carry only absolute precision).
double relative_error(double got, double expected, double row_scale) {
  return std::abs(got - expected) / (std::abs(expected) + 1e-13 * row_scale + 1e-300);
}

TEST(GeneratedBranchJacobian, EveryCandidateEqualsGinacDerivativeAtRandomPoints) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  const runtime::HostModel host = runtime::NetworkModel::builtin_host();
  const int rows = host.deg_p + host.deg_q + 2;
  ASSERT_FALSE(generated::branches().empty());
  for (const auto& entry : generated::branches()) {
    ASSERT_NE(entry.jacobian, nullptr) << entry.id;
    symbolic::SymbolTable t;
    const auto g =
        symbolic::candidate_branch(symbolic::sp_impedance(parse_sp_network(entry.expr), t), t);
    std::vector<GiNaC::ex> coefficients;  // the branch evaluator's outputs
    for (int k = 0; k <= host.deg_p; ++k) coefficients.push_back(g.P.coefficient(k));
    for (int k = 0; k <= host.deg_q; ++k) coefficients.push_back(g.Q.coefficient(k));
    const size_t cols = entry.parameters.size();
    std::vector<GiNaC::ex> derivatives;  // row-major, as the generated Jacobian
    for (const GiNaC::ex& c : coefficients) {
      for (const auto& p : entry.parameters) derivatives.push_back(c.diff(t.get(p)));
    }
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> in;
      GiNaC::exmap values;
      for (const auto& p : entry.parameters) {
        in.push_back(element_value(rng, p));
        values[t.get(p)] = exact(in.back());
      }
      std::vector<double> out(static_cast<size_t>(rows) * cols);
      entry.jacobian(in.data(), out.data());
      ExactEvaluator eval(values);
      std::vector<double> expected(out.size());
      for (size_t k = 0; k < out.size(); ++k) expected[k] = eval(derivatives[k]).to_double();
      for (size_t i = 0; i < static_cast<size_t>(rows); ++i) {
        double row_scale = 0.0;
        for (size_t j = 0; j < cols; ++j) {
          row_scale = std::max(row_scale, std::abs(expected[i * cols + j]));
        }
        for (size_t j = 0; j < cols; ++j) {
          const size_t k = i * cols + j;
          EXPECT_LE(relative_error(out[k], expected[k], row_scale), 1e-10)
              << entry.id << " (" << entry.expr << "): d out[" << i << "] / d "
              << entry.parameters[j] << ": generated " << out[k] << ", GiNaC " << expected[k]
              << " (trial " << trial << ")" << hisnet::testing::seed_note(seed);
        }
      }
    }
  }
}

TEST(GeneratedBranchJacobian, NetworkModelExposesTheCatalogueJacobian) {
  const runtime::NetworkModel model = runtime::NetworkModel::find_builtin("N12");
  ASSERT_TRUE(model.has_branch_jacobian());
  const std::vector<double> bound = {1e8, 1e6, 1e-10, 3.7e-10};  // R, I, C, C_A
  std::vector<double> out;
  model.branch_jacobian(bound, out);
  ASSERT_EQ(out.size(), static_cast<size_t>(model.branch_coefficient_count()) * bound.size());
  std::vector<double> direct(out.size());
  hisnet_branches_r1i1c1_N12_jacobian(bound.data(), direct.data());
  EXPECT_EQ(out, direct);
  EXPECT_EQ(model.branch_jacobian_function(), &hisnet_branches_r1i1c1_N12_jacobian);
  EXPECT_THROW(model.branch_jacobian({1.0}, out), runtime::ModelError);
  // A model built without one says so.
  const runtime::NetworkModel without("x", model.expr(), model.parameters(),
                                      &hisnet_branches_r1i1c1_N12, model.builtin_host());
  EXPECT_FALSE(without.has_branch_jacobian());
  EXPECT_EQ(without.branch_jacobian_function(), nullptr);
  EXPECT_THROW(without.branch_jacobian(bound, out), runtime::ModelError);
}

namespace ss = generated::half_car_state_space;

// Random host point around the default vehicle (x[0.5, 2]) and branch parts over two decades,
// g2 > 0 with inertance, 0 without (as in state_space_vs_symbolic_test.cpp).
std::vector<double> random_state_space_inputs(std::mt19937_64& rng, bool with_inertance) {
  const double nominal[16] = {600,    250,    40,  40,  0.75,   0.75, 25000, 25000,
                              250000, 250000, 100, 100, 1.6e-3, 2e-3, 1e8,   1e8};
  std::uniform_real_distribution<double> f(0.5, 2.0), decade(-1.0, 1.0);
  std::vector<double> in;
  for (const double x : nominal) in.push_back(x * f(rng));
  for (int X = 0; X < 2; ++X) {
    in.push_back(3e9 * std::pow(10.0, decade(rng)));
    in.push_back(1e8 * std::pow(10.0, decade(rng)));
    in.push_back(with_inertance ? 1e6 * std::pow(10.0, decade(rng)) : 0.0);
  }
  return in;
}

using Evaluator = void (*)(const double*, double*) noexcept;

void expect_state_space_jacobian_equals_ginac(Evaluator jacobian, bool with_inertance) {
  ASSERT_EQ(ss::mechanical::kJacobianInputNames.size(), 6u);
  ASSERT_EQ(ss::mechanical_without_inertance::kJacobianInputIndices,
            ss::mechanical::kJacobianInputIndices);
  symbolic::SymbolTable t;
  const auto closed = symbolic::derive_half_car_state_space(t);
  std::vector<GiNaC::ex> entries;  // in the evaluator's output order
  for (const GiNaC::matrix* m : {&closed.A, &closed.B, &closed.C, &closed.D, &closed.D1, &closed.xi,
                                 &closed.coupling, &closed.output}) {
    for (unsigned i = 0; i < m->rows(); ++i) {
      for (unsigned j = 0; j < m->cols(); ++j) entries.push_back((*m)(i, j));
    }
  }
  ASSERT_EQ(entries.size(), ss::mechanical::kOutputNames.size());
  const size_t cols = ss::mechanical::kJacobianInputNames.size();
  std::vector<GiNaC::symbol> wrt;
  for (size_t j = 0; j < cols; ++j) {
    const int index = ss::mechanical::kJacobianInputIndices[j];
    ASSERT_EQ(ss::mechanical::kInputNames[static_cast<size_t>(index)],
              ss::mechanical::kJacobianInputNames[j]);
    wrt.push_back(t.get(std::string(ss::mechanical::kJacobianInputNames[j])));
  }
  std::vector<GiNaC::ex> derivatives;  // row-major, as the generated Jacobian
  for (const GiNaC::ex& e : entries) {
    for (const GiNaC::symbol& x : wrt) derivatives.push_back(e.diff(x));
  }

  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> in = random_state_space_inputs(rng, with_inertance);
    std::vector<double> out(derivatives.size());
    jacobian(in.data(), out.data());
    std::vector<double> x(cols);  // the differentiated inputs' values (g2 = 0: scale 1)
    for (size_t j = 0; j < cols; ++j) {
      const double v = in[static_cast<size_t>(ss::mechanical::kJacobianInputIndices[j])];
      x[j] = v != 0.0 ? v : 1.0;
    }
    GiNaC::exmap values;
    for (size_t k = 0; k < in.size(); ++k) {
      values[t.get(std::string(ss::mechanical::kInputNames[k]))] = exact(in[k]);
    }
    ExactEvaluator eval(values);
    for (size_t i = 0; i < entries.size(); ++i) {
      // Compared as first-order changes x_j d y_i / d x_j (one unit for the whole row), relative
      // to themselves with a floor of 1e-5 of the row's largest change (or of |y_i|), i.e. to
      // ~10 ulps of the row for entries 1e5 times smaller than it: those come out of a
      // cancellation of terms of the row's size (some g2 columns, e.g. d D[6][1] / d B_g2, are
      // 1e-7 of their row and exact to 1 ulp of it).
      std::vector<double> expected(cols);
      double row_scale = std::abs(eval(entries[i]).to_double());
      for (size_t j = 0; j < cols; ++j) {
        const bool g2 = ss::mechanical::kJacobianInputNames[j].substr(2) == "g2";
        // Without inertance the evaluator does not read g2: its g2 columns are exactly 0.
        expected[j] = !with_inertance && g2 ? 0.0 : eval(derivatives[i * cols + j]).to_double();
        row_scale = std::max(row_scale, std::abs(expected[j] * x[j]));
      }
      for (size_t j = 0; j < cols; ++j) {
        const double got = out[i * cols + j];
        const double err = std::abs(got - expected[j]) * std::abs(x[j]) /
                           std::max({std::abs(expected[j] * x[j]), 1e-5 * row_scale, 1e-300});
        worst = std::max(worst, err);
        EXPECT_LE(err, 1e-10) << "d " << ss::mechanical::kOutputNames[i] << " / d "
                              << ss::mechanical::kJacobianInputNames[j] << ": generated " << got
                              << ", GiNaC " << expected[j] << " (trial " << trial << ")"
                              << hisnet::testing::seed_note(seed);
      }
    }
  }
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(GeneratedStateSpaceJacobian, EqualsGinacDerivativeOfTheClosedFormAtRandomPoints) {
  expect_state_space_jacobian_equals_ginac(&hisnet_half_car_state_space_mechanical_jacobian, true);
}

TEST(GeneratedStateSpaceJacobian, WithoutInertanceEqualsGinacDerivativeAtZeroG2) {
  expect_state_space_jacobian_equals_ginac(
      &hisnet_half_car_state_space_mechanical_without_inertance_jacobian, false);
}

}  // namespace
}  // namespace hisnet
