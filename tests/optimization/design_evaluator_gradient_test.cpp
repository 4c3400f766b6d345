// DesignEvaluator::evaluate_with_gradient (docs/MODEL.md §10.1) on the real half-car: its
// values are evaluate()'s, and its gradients of force_max, force_min, roll_max, roll_min (and
// J) equal central differences of evaluate()'s values. The state-space derivatives are
// themselves central differences of half_car_state_space (a test-only stand-in for the
// generated derivatives); that needs a realisation that is a smooth function of the
// parameters, which each case checks first (two difference steps agree).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "runtime/numerics/state_space_derivative.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_model.h"
#include "runtime/vehicle/parameters.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::optimization {
namespace {

using runtime::StateSpace;
using runtime::StateSpaceDerivative;
using Build = std::function<StateSpace(const Eigen::VectorXd&)>;

// The benchmark branch G = R_a s + 1/C_A (no branch states): p = (R_a, C_A).
StateSpace benchmark_model(const Eigen::VectorXd& p) {
  runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  v.R_a = p(0);
  v.C_A = p(1);
  const runtime::BranchOperator g = runtime::benchmark_branch(v);
  return runtime::half_car_state_space(v, g, g);
}

// An R | C network, Z = R/(1 + R C s), one remainder state per pipeline: p = (R, C, C_A). Its
// one-state realisation (A = -w0 alpha_0, B = w0 |beta|, C = sign beta_0; branch_realisation.h)
// is smooth in the parameters; the Arnoldi basis of larger branches need not be (and only the
// outputs' gradients are realisation-independent).
StateSpace parallel_rc_model(const Eigen::VectorXd& p) {
  runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  v.C_A = p(2);
  const runtime::BranchOperator g =
      runtime::branch_from_network_impedance({p(0)}, {1.0, p(0) * p(1)}, p(2));
  return runtime::half_car_state_space(v, g, g);
}

// dM/dp_i by Richardson-extrapolated central differences (relative step delta, error
// O(delta^4)); *smooth_error is the relative disagreement of the extrapolations from delta and
// delta/2 (O(1) when the realisation jumps inside the stencil, e.g. a power-of-two balancing
// factor of half_car_state_space changing).
StateSpaceDerivative matrix_derivative(const Build& build, const Eigen::VectorXd& p, int i,
                                       double* smooth_error) {
  auto central = [&](double delta) {
    Eigen::VectorXd hi = p, lo = p;
    hi(i) += delta;
    lo(i) -= delta;
    const StateSpace a = build(hi), b = build(lo);
    const double s = 1.0 / (2.0 * delta);
    return StateSpaceDerivative{s * (a.A - b.A), s * (a.B - b.B), s * (a.C - b.C), s * (a.D - b.D),
                                s * (a.D1 - b.D1)};
  };
  auto richardson = [](const StateSpaceDerivative& coarse, const StateSpaceDerivative& fine) {
    auto r = [](const Eigen::MatrixXd& c, const Eigen::MatrixXd& f) -> Eigen::MatrixXd {
      return (4.0 * f - c) / 3.0;
    };
    return StateSpaceDerivative{r(coarse.A, fine.A), r(coarse.B, fine.B), r(coarse.C, fine.C),
                                r(coarse.D, fine.D), r(coarse.D1, fine.D1)};
  };
  const double delta = 1e-3 * std::abs(p(i));
  const StateSpaceDerivative d1 = central(delta), d2 = central(delta / 2), d4 = central(delta / 4);
  const StateSpaceDerivative r1 = richardson(d1, d2), r2 = richardson(d2, d4);
  // Relative to |dM|, or to 1e-8 |M|/|p_i| for blocks that do not depend on p_i, whose
  // differences are rounding noise (~1e-12 |M|/|p_i|).
  const StateSpace m = build(p);
  auto rel = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& mm) {
    return (a - b).norm() / std::max(b.norm(), 1e-8 * mm.norm() / std::abs(p(i)));
  };
  *smooth_error = std::max({rel(r1.A, r2.A, m.A), rel(r1.B, r2.B, m.B), rel(r1.C, r2.C, m.C),
                            rel(r1.D, r2.D, m.D), rel(r1.D1, r2.D1, m.D1)});
  return r2;
}

// The four extremes and J as one vector, for differencing.
Eigen::VectorXd extremes(const DesignCost& c) {
  Eigen::VectorXd v(5);
  v << c.force_max, c.force_min, c.roll_max, c.roll_min, c.J;
  return v;
}
Eigen::VectorXd gradient_row(const DesignCostGradient& g, int i) {
  Eigen::VectorXd v(5);
  v << g.d_force_max(i), g.d_force_min(i), g.d_roll_max(i), g.d_roll_min(i), g.d_J(i);
  return v;
}
const char* const kNames[] = {"force_max", "force_min", "roll_max", "roll_min", "J"};

// |g - fd| relative to |fd|, or to 1e-3 |value|/|p_i| when the log-sensitivity is below
// 1e-3 |value| (a near-zero component is compared absolutely, at 1e-9 |value| per unit log p).
double relative_error(double g, double fd, double value, double p) {
  return std::abs(g - fd) / std::max(std::abs(fd), 1e-3 * std::abs(value) / std::abs(p));
}

// At seeded random points around p0 (each parameter times e^U(-spread, spread)): the
// gradients against Richardson central differences of evaluate()'s values, and the values
// against evaluate()'s. Sets *worst to the worst relative gradient error.
void check_model(const Build& build, const Eigen::VectorXd& p0, double spread, int points,
                 const runtime::CostOptions& options, double* worst) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> f(-spread, spread);
  const runtime::VehicleParameters vehicle = runtime::VehicleParameters::defaults();
  const DesignEvaluator evaluator(vehicle, options);
  runtime::ChannelWorkspace cw;
  runtime::SensitivityWorkspace sw;
  auto values = [&](const Eigen::VectorXd& p) {
    const DesignCost c = evaluator.evaluate(build(p), cw);
    EXPECT_TRUE(c.ok) << c.message;
    return extremes(c);
  };
  *worst = 0.0;
  for (int point = 0; point < points; ++point) {
    Eigen::VectorXd p = p0;
    for (Eigen::Index i = 0; i < p.size(); ++i) p(i) *= std::exp(f(rng));
    std::string where = "point " + std::to_string(point) + " p = (";
    for (Eigen::Index i = 0; i < p.size(); ++i) where += (i ? ", " : "") + std::to_string(p(i));
    where += ")" + hisnet::testing::seed_note(seed);
    const StateSpace ss = build(p);
    std::vector<StateSpaceDerivative> d;
    for (int i = 0; i < p.size(); ++i) {
      double smooth_error = 0.0;
      d.push_back(matrix_derivative(build, p, i, &smooth_error));
      ASSERT_LT(smooth_error, 1e-3) << "the state space is not smooth in p" << i << ", " << where;
    }
    const DesignCostGradient g = evaluator.evaluate_with_gradient(ss, d, sw);
    ASSERT_TRUE(g.cost.ok) << g.cost.message;
    // (c) The values are evaluate()'s.
    const DesignCost c = evaluator.evaluate(ss, cw);
    const Eigen::VectorXd v = extremes(c), vg = extremes(g.cost);
    for (int k = 0; k < 5; ++k) {
      EXPECT_LE(std::abs(vg(k) - v(k)), 1e-12 * std::abs(v(k))) << kNames[k] << ", " << where;
    }
    // (b) The gradients are the values' derivatives.
    for (int i = 0; i < p.size(); ++i) {
      auto diff = [&](double delta) {
        Eigen::VectorXd hi = p, lo = p;
        hi(i) += delta;
        lo(i) -= delta;
        return Eigen::VectorXd((values(hi) - values(lo)) / (2.0 * delta));
      };
      // Richardson on steps 3e-3 and 1.5e-3 relative: the values carry ~1e-13 relative
      // rounding noise (it dominates the differences below 1e-4: 1e-6 errors at 1e-4, 1e-5 at
      // 1e-5), while the O(delta^4) truncation is ~1e-8 here.
      const double delta = 3e-3 * std::abs(p(i));
      const Eigen::VectorXd fd = (4.0 * diff(delta / 2) - diff(delta)) / 3.0;
      const Eigen::VectorXd gi = gradient_row(g, i);
      for (int k = 0; k < 5; ++k) {
        const double e = relative_error(gi(k), fd(k), v(k), p(i));
        EXPECT_LT(e, 1e-6) << "d " << kNames[k] << "/dp" << i << " = " << gi(k) << ", differences "
                           << fd(k) << ", " << where;
        *worst = std::max(*worst, e);
      }
    }
    // The peak roll's gradient is the branch that attains it.
    const Eigen::VectorXd dpr = g.d_peak_roll();
    const Eigen::VectorXd expected =
        c.roll_max > -c.roll_min ? g.d_roll_max : Eigen::VectorXd(-g.d_roll_min);
    EXPECT_EQ(dpr, expected) << where;
  }
}

TEST(DesignEvaluatorGradient, BenchmarkBranchGradientsEqualCentralDifferences) {
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  const Eigen::Vector2d p0(v.R_a, v.C_A);
  double worst = 0.0;
  check_model(benchmark_model, p0, 0.7, 4, {}, &worst);
  std::printf("benchmark branch (R_a, C_A): worst relative error %.2e\n", worst);
}

TEST(DesignEvaluatorGradient, BranchWithRemainderStatesGradientsEqualCentralDifferences) {
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  // R | C with R C = 10 ms (a corner at 16 Hz, inside the bump's band).
  const Eigen::Vector3d p0(1e8, 1e-10, v.C_A);
  ASSERT_EQ(parallel_rc_model(p0).num_states(), 10);
  double worst = 0.0;
  check_model(parallel_rc_model, p0, 0.7, 4, {}, &worst);
  std::printf("R | C branch (R, C, C_A): worst relative error %.2e\n", worst);
}

TEST(DesignEvaluatorGradient, RmsNormGradientEqualsCentralDifferences) {
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  runtime::CostOptions options;
  options.norm = runtime::CostNorm::kRms;
  double worst = 0.0;
  check_model(benchmark_model, Eigen::Vector2d(v.R_a, v.C_A), 0.7, 2, options, &worst);
  std::printf("RMS norm: worst relative error %.2e\n", worst);
}

TEST(DesignEvaluatorGradient, AdjointAndForwardSensitivitiesAgreeOnTheHalfCar) {
  // The default (adjoint) against forward sensitivities, R | C branch, seeded points.
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> f(-0.7, 0.7);
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  DesignEvaluator adjoint(v, {}), forward(v, {});
  EXPECT_EQ(adjoint.gradient_method(), GradientMethod::kAdjoint);
  forward.set_gradient_method(GradientMethod::kForward);
  runtime::SensitivityWorkspace sw;
  for (int point = 0; point < 3; ++point) {
    Eigen::Vector3d p(1e8, 1e-10, v.C_A);
    for (Eigen::Index i = 0; i < p.size(); ++i) p(i) *= std::exp(f(rng));
    std::vector<StateSpaceDerivative> d;
    for (int i = 0; i < p.size(); ++i) {
      double smooth_error = 0.0;
      d.push_back(matrix_derivative(parallel_rc_model, p, i, &smooth_error));
    }
    const StateSpace ss = parallel_rc_model(p);
    const DesignCostGradient a = adjoint.evaluate_with_gradient(ss, d, sw);
    const DesignCostGradient b = forward.evaluate_with_gradient(ss, d, sw);
    ASSERT_TRUE(a.cost.ok && b.cost.ok) << hisnet::testing::seed_note(seed);
    EXPECT_EQ(extremes(a.cost), extremes(b.cost)) << hisnet::testing::seed_note(seed);
    for (int i = 0; i < p.size(); ++i) {
      const Eigen::VectorXd ga = gradient_row(a, i), gb = gradient_row(b, i);
      for (int k = 0; k < 5; ++k) {
        EXPECT_NEAR(ga(k), gb(k), 1e-10 * std::abs(gb(k)))
            << "d " << kNames[k] << "/dp" << i << ", point " << point
            << hisnet::testing::seed_note(seed);
      }
    }
  }
}

TEST(DesignEvaluatorGradient, NoParametersGiveTheValuesAlone) {
  const runtime::VehicleParameters v = runtime::VehicleParameters::defaults();
  const DesignEvaluator evaluator(v, {});
  const StateSpace ss = benchmark_model(Eigen::Vector2d(v.R_a, v.C_A));
  runtime::ChannelWorkspace cw;
  runtime::SensitivityWorkspace sw;
  const DesignCostGradient g = evaluator.evaluate_with_gradient(ss, {}, sw);
  ASSERT_TRUE(g.cost.ok);
  EXPECT_EQ(g.d_J.size(), 0);
  EXPECT_EQ(g.cost.J, evaluator.evaluate(ss, cw).J);
}

}  // namespace
}  // namespace hisnet::optimization
