// The generated mechanical state space (generated/half_car_state_space.cpp) equals GiNaC's
// closed form of the same derivation (symbolic/half_car_state_space.h), evaluated exactly, at
// seeded random parameter points (relative error <= 1e-10 per entry).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "generated/half_car_state_space.h"
#include "symbolic/half_car.h"
#include "symbolic/half_car_state_space.h"
#include "symbolic/half_car_state_space_derivation.h"
#include "tests/models/exact_evaluation.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

namespace gen = generated::half_car_state_space::mechanical;

// Random host point around the default vehicle (masses, lengths, stiffnesses, areas, valve
// resistances ×[0.5, 2]) and branch polynomial parts over several decades, g2 >= 0 (passive).
std::vector<double> random_inputs(std::mt19937_64& rng, bool with_inertance) {
  const double nominal[16] = {600,    250,    40,  40,  0.75,   0.75, 25000, 25000,
                              250000, 250000, 100, 100, 1.6e-3, 2e-3, 1e8,   1e8};
  std::uniform_real_distribution<double> f(0.5, 2.0), decade(-1.0, 1.0);
  std::vector<double> in;
  for (const double x : nominal) in.push_back(x * f(rng));
  for (int X = 0; X < 2; ++X) {
    in.push_back(3e9 * std::pow(10.0, decade(rng)));      // g0 ~ 1/C_A
    in.push_back(1e8 * std::pow(10.0, decade(rng)));      // g1 ~ R
    const double g2 = 1e6 * std::pow(10.0, decade(rng));  // g2 ~ I
    in.push_back(with_inertance && rng() % 4 != 0 ? g2 : 0.0);
  }
  return in;
}

using Evaluator = void (*)(const double*, double*) noexcept;

void expect_evaluator_equals_closed_form(Evaluator evaluator, bool with_inertance) {
  symbolic::SymbolTable t;
  const auto closed = symbolic::derive_half_car_state_space(t);
  std::vector<GiNaC::ex> entries;  // in the generated evaluator's output order
  for (const GiNaC::matrix* m : {&closed.A, &closed.B, &closed.C, &closed.D, &closed.D1, &closed.xi,
                                 &closed.coupling, &closed.output}) {
    for (unsigned i = 0; i < m->rows(); ++i) {
      for (unsigned j = 0; j < m->cols(); ++j) entries.push_back((*m)(i, j));
    }
  }
  ASSERT_EQ(entries.size(), gen::kOutputNames.size());
  ASSERT_EQ(gen::kInputNames.size(), 22u);

  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::vector<double> in = random_inputs(rng, with_inertance);
    std::vector<double> out(gen::kOutputNames.size());
    evaluator(in.data(), out.data());
    GiNaC::exmap values;
    for (size_t k = 0; k < in.size(); ++k) {
      values[t.get(std::string(gen::kInputNames[k]))] = hisnet::testing::exact(in[k]);
    }
    hisnet::testing::ExactEvaluator eval(values);
    std::vector<double> expected(entries.size());
    for (size_t k = 0; k < entries.size(); ++k) expected[k] = eval(entries[k]).to_double();
    // Entries are compared relative to themselves, with a floor of 1e-13 of the largest entry
    // of their block row (sums that cancel to ~0 carry only absolute precision).
    for (size_t k = 0; k < entries.size(); ++k) {
      const std::string name(gen::kOutputNames[k]);
      const std::string row = name.substr(0, name.rfind('['));
      double row_scale = 0.0;
      for (size_t j = 0; j < entries.size(); ++j) {
        const std::string other(gen::kOutputNames[j]);
        if (other.compare(0, row.size() + 1, row + "[") == 0 &&
            other.find('[', row.size() + 1) == std::string::npos) {
          row_scale = std::max(row_scale, std::abs(expected[j]));
        }
      }
      const double err =
          std::abs(out[k] - expected[k]) / (std::abs(expected[k]) + 1e-13 * row_scale + 1e-300);
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-10) << name << ": generated " << out[k] << ", GiNaC " << expected[k]
                            << " (trial " << trial << ", " << hisnet::testing::seed_note(seed)
                            << ")";
    }
  }
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(StateSpaceVsSymbolic, GeneratedEvaluatorEqualsGinacClosedFormAtRandomPoints) {
  expect_evaluator_equals_closed_form(&hisnet_half_car_state_space_mechanical, true);
}

// The shorter evaluator the runtime uses when both g2 are 0 (diagonal mass matrix).
TEST(StateSpaceVsSymbolic, EvaluatorWithoutInertanceEqualsGinacClosedFormAtZeroG2) {
  expect_evaluator_equals_closed_form(&hisnet_half_car_state_space_mechanical_without_inertance,
                                      false);
}

TEST(StateSpaceVsSymbolic, EvaluatorInputsAreTheHostParametersThenTheBranchParts) {
  const auto& host = symbolic::half_car_host_parameters();
  for (size_t k = 0; k < host.size(); ++k) EXPECT_EQ(gen::kInputNames[k], host[k]);
  const auto& branch = symbolic::mechanical_state_space_branch_inputs();
  for (size_t k = 0; k < branch.size(); ++k)
    EXPECT_EQ(gen::kInputNames[host.size() + k], branch[k]);
}

}  // namespace
}  // namespace hisnet
