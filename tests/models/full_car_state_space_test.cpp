// The full car's mechanical state space in closed form (issue 17, docs/MODEL.md §3.10): the
// generated evaluators (generated/full_car_state_space.cpp) equal GiNaC's closed form of the same
// derivation (symbolic/full_car_state_space.h), evaluated exactly at seeded random points; the
// state space the runtime assembles from them (runtime/vehicle/full_car_model.h) has the
// transfer functions of the numerically assembled port model (full_car_port_state_space) and of
// the direct Laplace-domain solve (full_car_port_frequency_response), with one branch in every
// pipeline and with a different branch in each.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "generated/full_car_state_space.h"
#include "runtime/errors.h"
#include "runtime/numerics/state_space.h"
#include "runtime/vehicle/full_car_model.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "symbolic/full_car_state_space.h"
#include "tests/models/exact_evaluation.h"
#include "tests/support/seeded_rng.h"

namespace hisnet {
namespace {

namespace gen = generated::full_car_state_space;
using cd = std::complex<double>;
using Evaluator = void (*)(const double*, double*) noexcept;

// Random host point around the default full car (every parameter ×[0.5, 2]) and branch parts
// over two decades, g2 >= 0 (passive) and sometimes exactly 0.
std::vector<double> random_inputs(std::mt19937_64& rng, std::size_t pipelines,
                                  bool with_inertance) {
  const double nominal[19] = {1100,  458, 1850, 1.182, 1.418, 0.75,   0.75, 40,  40, 25000,
                              20833, 2e5, 2e5,  100,   100,   1.6e-3, 2e-3, 1e8, 1e8};
  std::uniform_real_distribution<double> f(0.5, 2.0), decade(-1.0, 1.0);
  std::vector<double> in;
  for (const double x : nominal) in.push_back(x * f(rng));
  for (std::size_t X = 0; X < pipelines; ++X) {
    in.push_back(3e9 * std::pow(10.0, decade(rng)));  // g0 ~ 1/C_A
    in.push_back(1e8 * std::pow(10.0, decade(rng)));  // g1 ~ R
    const double g2 = 1e6 * std::pow(10.0, decade(rng));
    in.push_back(with_inertance && rng() % 4 != 0 ? g2 : 0.0);
  }
  return in;
}

template <std::size_t NI, std::size_t NO>
void expect_evaluator_equals_closed_form(Evaluator evaluator,
                                         const std::array<std::string_view, NI>& input_names,
                                         const std::array<std::string_view, NO>& output_names,
                                         bool per_axle, bool with_inertance) {
  const auto layout =
      per_axle ? symbolic::per_axle_star_layout() : symbolic::cross_axle_star_layout();
  symbolic::SymbolTable t;
  const auto closed = symbolic::derive_full_car_state_space(t, layout);
  std::vector<GiNaC::ex> entries;  // in the generated evaluator's output order
  for (const GiNaC::matrix* m : {&closed.A, &closed.B, &closed.C, &closed.D, &closed.D1, &closed.xi,
                                 &closed.coupling, &closed.output}) {
    for (unsigned i = 0; i < m->rows(); ++i) {
      for (unsigned j = 0; j < m->cols(); ++j) entries.push_back((*m)(i, j));
    }
  }
  ASSERT_EQ(entries.size(), NO);
  ASSERT_EQ(NI, 19 + 3 * layout.size());

  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 25; ++trial) {
    const std::vector<double> in = random_inputs(rng, layout.size(), with_inertance);
    std::vector<double> out(NO);
    evaluator(in.data(), out.data());
    GiNaC::exmap values;
    for (std::size_t k = 0; k < in.size(); ++k) {
      values[t.get(std::string(input_names[k]))] = hisnet::testing::exact(in[k]);
    }
    hisnet::testing::ExactEvaluator eval(values);
    std::vector<double> expected(entries.size());
    double scale = 0.0;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      expected[k] = eval(entries[k]).to_double();
      scale = std::max(scale, std::abs(expected[k]));
    }
    // Relative to each entry, with a floor of 1e-15 of the largest (sums that cancel to ~0
    // carry only absolute precision).
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const double err =
          std::abs(out[k] - expected[k]) / (std::abs(expected[k]) + 1e-15 * scale + 1e-300);
      EXPECT_LE(err, 1e-10) << output_names[k] << ": generated " << out[k] << ", GiNaC "
                            << expected[k] << " (trial " << trial << ", "
                            << hisnet::testing::seed_note(seed) << ")";
    }
  }
}

TEST(FullCarStateSpace, GeneratedCrossAxleEvaluatorEqualsGinacClosedForm) {
  expect_evaluator_equals_closed_form(&hisnet_full_car_state_space_cross_axle,
                                      gen::cross_axle::kInputNames, gen::cross_axle::kOutputNames,
                                      false, true);
}

TEST(FullCarStateSpace, GeneratedCrossAxleEvaluatorWithoutInertanceEqualsGinacAtZeroG2) {
  expect_evaluator_equals_closed_form(&hisnet_full_car_state_space_cross_axle_without_inertance,
                                      gen::cross_axle_without_inertance::kInputNames,
                                      gen::cross_axle_without_inertance::kOutputNames, false,
                                      false);
}

TEST(FullCarStateSpace, GeneratedPerAxleEvaluatorEqualsGinacClosedForm) {
  expect_evaluator_equals_closed_form(&hisnet_full_car_state_space_per_axle,
                                      gen::per_axle::kInputNames, gen::per_axle::kOutputNames, true,
                                      true);
}

TEST(FullCarStateSpace, GeneratedPerAxleEvaluatorWithoutInertanceEqualsGinacAtZeroG2) {
  expect_evaluator_equals_closed_form(&hisnet_full_car_state_space_per_axle_without_inertance,
                                      gen::per_axle_without_inertance::kInputNames,
                                      gen::per_axle_without_inertance::kOutputNames, true, false);
}

TEST(FullCarStateSpace, EvaluatorInputsAreTheHostParametersThenEachPipelinesBranchParts) {
  const auto& host = symbolic::full_car_host_parameters();
  const auto branch = symbolic::full_car_branch_inputs(4);
  for (std::size_t k = 0; k < host.size(); ++k) EXPECT_EQ(gen::per_axle::kInputNames[k], host[k]);
  for (std::size_t k = 0; k < branch.size(); ++k) {
    EXPECT_EQ(gen::per_axle::kInputNames[host.size() + k], branch[k]);
  }
  EXPECT_EQ(branch.front(), "A_g0");
  EXPECT_EQ(branch.back(), "D_g2");
}

// G = s Z + 1/C_A for Z = I s + R/(1 + R C s) (I + (R | C)): g2 = I, a first-order remainder.
runtime::BranchOperator inertance_branch(double I, double R, double C, double C_A) {
  return runtime::branch_from_network_impedance({R, I, I * R * C}, {1.0, R * C}, C_A);
}
// G = s Z + 1/C_A for Z = R/(1 + R C s) (R | C): no inertance.
runtime::BranchOperator damper_branch(double R, double C, double C_A) {
  return runtime::branch_from_network_impedance({R}, {1.0, R * C}, C_A);
}

void expect_responses_agree(const runtime::StateSpace& generated,
                            const runtime::StateSpace& numeric, const runtime::FullCarParameters& p,
                            const std::vector<runtime::FullCarPipeline>& pipelines,
                            const std::string& what) {
  ASSERT_EQ(generated.output_names, numeric.output_names);
  ASSERT_EQ(generated.input_names, numeric.input_names);
  ASSERT_EQ(generated.state_names, numeric.state_names) << what;
  EXPECT_EQ(generated.A.rows(), numeric.A.rows()) << what;
  for (const double w : {0.3, 2.0, 8.0, 25.0, 90.0}) {
    const cd s(0.05 * w, w);
    const Eigen::MatrixXcd H = runtime::frequency_response(generated, s);
    const Eigen::MatrixXcd Hn = runtime::frequency_response(numeric, s);
    const Eigen::MatrixXcd Hl = runtime::full_car_port_frequency_response(p, pipelines, s);
    for (Eigen::Index o = 0; o < H.rows(); ++o) {
      const double scale = Hl.row(o).cwiseAbs().maxCoeff() + 1e-300;
      for (Eigen::Index u = 0; u < H.cols(); ++u) {
        EXPECT_LE(std::abs(H(o, u) - Hl(o, u)), 1e-8 * scale)
            << what << ": " << generated.output_names[o] << "/" << generated.input_names[u]
            << " at s = " << s << ": generated " << H(o, u) << ", Laplace " << Hl(o, u);
        EXPECT_LE(std::abs(Hn(o, u) - Hl(o, u)), 1e-8 * scale)
            << what << ": numeric assembly " << generated.output_names[o];
      }
    }
  }
}

TEST(FullCarStateSpace, GeneratedPathHasTheTransferFunctionsOfThePortAssemblyAndTheLaplaceSolve) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> f(0.5, 2.0);
  for (int trial = 0; trial < 4; ++trial) {
    // Every field moved on its own, so that a front/rear or left/right swap cannot hide
    // behind equal defaults.
    runtime::FullCarParameters p;
    for (double* x : {&p.m_s, &p.I_x, &p.I_y, &p.a, &p.b, &p.l_f, &p.l_r, &p.m_uf, &p.m_ur, &p.k_f,
                      &p.k_r, &p.k_tf, &p.k_tr, &p.c_tf, &p.c_tr, &p.D_b}) {
      *x *= f(rng);
    }
    p.D_r = p.D_b * 0.2 * f(rng);
    const double R_u = 1e8 * f(rng), R_l = 1e8 * f(rng), C_A = 3e-10 * f(rng);
    const runtime::BranchOperator G =
        trial % 2 == 0 ? inertance_branch(1e6 * f(rng), 2e8 * f(rng), 1e-9 * f(rng), C_A)
                       : damper_branch(2e8 * f(rng), 1e-9 * f(rng), C_A);
    const std::string what =
        "trial " + std::to_string(trial) + ", " + hisnet::testing::seed_note(seed);
    const auto cross = runtime::cross_axle_pipelines(R_u, R_l, G);
    expect_responses_agree(
        runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kCrossAxle, G),
        runtime::full_car_port_state_space(p, cross), p, cross, "cross-axle, " + what);
    const auto per = runtime::per_axle_pipelines(R_u, R_l, G);
    expect_responses_agree(
        runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kPerAxle, G),
        runtime::full_car_port_state_space(p, per), p, per, "per-axle, " + what);
  }
}

TEST(FullCarStateSpace, EachPipelineMayCarryItsOwnBranch) {
  runtime::FullCarParameters p;
  const double R_u = 1.2e8, R_l = 0.8e8;
  const std::vector<runtime::BranchOperator> G{
      inertance_branch(2e6, 3e8, 1e-9, 3e-10), damper_branch(1e8, 2e-9, 4e-10),
      inertance_branch(5e5, 1e8, 5e-10, 2e-10), damper_branch(4e8, 1e-9, 3e-10)};
  const std::vector<runtime::BranchOperator> two(G.begin(), G.begin() + 2);
  auto cross = runtime::cross_axle_pipelines(R_u, R_l, G[0]);
  cross[1] = runtime::cross_axle_pipelines(R_u, R_l, G[1])[1];
  expect_responses_agree(
      runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kCrossAxle, two),
      runtime::full_car_port_state_space(p, cross), p, cross, "cross-axle, own branches");
  std::vector<runtime::FullCarPipeline> per;
  for (std::size_t X = 0; X < 4; ++X) per.push_back(runtime::per_axle_pipelines(R_u, R_l, G[X])[X]);
  expect_responses_agree(
      runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kPerAxle, G),
      runtime::full_car_port_state_space(p, per), p, per, "per-axle, own branches");
}

// An active branch (g2 < 0) leaves the closed form's pivot argument (docs/MODEL.md §3.10): it
// is assembled numerically, the same model when the mass matrix stays positive definite, and a
// clear error with the smallest eigenvalue when it does not.
TEST(FullCarStateSpace, ANegativeInertanceTermIsAssembledNumericallyOrRefusedClearly) {
  runtime::FullCarParameters p;
  const double R_u = 1e8, R_l = 1e8;
  runtime::BranchOperator mixed = damper_branch(2e8, 1e-9, 3e-10);
  mixed.P.resize(mixed.Q.size() + 2, 0.0);
  mixed.P.back() = -1e3 * mixed.Q.back();  // g2 = -1e3 (mass matrix still positive definite)
  const std::vector<runtime::BranchOperator> G{inertance_branch(1e6, 2e8, 1e-9, 3e-10), mixed};
  auto cross = runtime::cross_axle_pipelines(R_u, R_l, G[0]);
  cross[1] = runtime::cross_axle_pipelines(R_u, R_l, G[1])[1];
  expect_responses_agree(
      runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kCrossAxle, G),
      runtime::full_car_port_state_space(p, cross), p, cross, "cross-axle, g2 of mixed signs");
  const std::vector<runtime::BranchOperator> four{G[0], G[1], G[1], G[0]};
  std::vector<runtime::FullCarPipeline> per;
  for (std::size_t X = 0; X < 4; ++X) {
    per.push_back(runtime::per_axle_pipelines(R_u, R_l, four[X])[X]);
  }
  expect_responses_agree(
      runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kPerAxle, four),
      runtime::full_car_port_state_space(p, per), p, per, "per-axle, g2 of mixed signs");
  runtime::BranchOperator heavy = damper_branch(2e8, 1e-9, 3e-10);
  heavy.P.resize(heavy.Q.size() + 2, 0.0);
  heavy.P.back() = -1e9 * heavy.Q.back();  // g2 = -1e9: the wheels' mass turns negative
  try {
    (void)runtime::full_car_state_space(p, R_u, R_l, runtime::FullCarStarLayout::kCrossAxle, heavy);
    FAIL() << "a mass matrix that is not positive definite was accepted";
  } catch (const runtime::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite (smallest eigenvalue"),
              std::string::npos)
        << e.what();
  }
}

// The derivation's valve damping assumes every chamber is the port of exactly one pipeline.
TEST(FullCarStateSpace, ALayoutThatLeavesAChamberOutIsRefused) {
  symbolic::SymbolTable t;
  EXPECT_THROW((void)symbolic::derive_full_car_state_space(t, {{1, 2, 1, 2}}),
               std::invalid_argument);
  EXPECT_THROW((void)symbolic::derive_full_car_state_space(t, {{1, 2, 1, 2}, {2, 1, 2, 2}}),
               std::invalid_argument);
  EXPECT_NO_THROW((void)symbolic::derive_full_car_state_space(t, symbolic::per_axle_star_layout()));
}

TEST(FullCarStateSpace, BadInputIsAClearError) {
  runtime::FullCarParameters p;
  const runtime::BranchOperator G = damper_branch(1e8, 1e-9, 3e-10);
  try {
    (void)runtime::full_car_state_space(p, -1.0, 1e8, runtime::FullCarStarLayout::kCrossAxle, G);
    FAIL() << "a negative valve was accepted";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("R_u = -1"), std::string::npos) << e.what();
  }
  try {
    (void)runtime::full_car_state_space(p, 1e8, 1e8, runtime::FullCarStarLayout::kPerAxle,
                                        std::vector<runtime::BranchOperator>{G, G});
    FAIL() << "two branches for four pipelines were accepted";
  } catch (const runtime::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("2 branches for the per-axle layout's 4 pipelines"),
              std::string::npos)
        << e.what();
  }
  p.m_s = 0.0;
  EXPECT_THROW(
      (void)runtime::full_car_state_space(p, 1e8, 1e8, runtime::FullCarStarLayout::kCrossAxle, G),
      runtime::ParameterError);
  runtime::FullCarParameters q;
  const runtime::BranchOperator bad{{1.0, 2.0}, {0.0}};  // Q's leading coefficient is zero
  try {
    (void)runtime::full_car_state_space(q, 1e8, 1e8, runtime::FullCarStarLayout::kCrossAxle,
                                        std::vector<runtime::BranchOperator>{G, bad});
    FAIL() << "an invalid branch was accepted";
  } catch (const runtime::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("branch B"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hisnet
