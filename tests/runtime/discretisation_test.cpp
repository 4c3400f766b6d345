#include "runtime/numerics/discretisation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/input_history.h"
#include "runtime/numerics/simulator.h"

namespace hisnet::runtime {
namespace {

StateSpace scalar_system(double a, double b) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Constant(1, 1, a);
  ss.B = Eigen::MatrixXd::Constant(1, 1, b);
  ss.C = Eigen::MatrixXd::Ones(1, 1);
  ss.D = ss.D1 = Eigen::MatrixXd::Zero(1, 1);
  ss.state_names = {"x"};
  ss.input_names = {"u"};
  ss.output_names = {"x"};
  return ss;
}

// x' = a x + u(t) from x(0) = 0 with u = t^3: polynomial particular solution plus homogeneous.
double cubic_input_solution(double a, double t) {
  const double c3 = -1.0 / a, c2 = 3.0 * c3 / a, c1 = 2.0 * c2 / a, c0 = c1 / a;
  return c3 * t * t * t + c2 * t * t + c1 * t + c0 - c0 * std::exp(a * t);
}

InputHistory sampled(double step, int samples, double (*u)(double), double (*du)(double)) {
  InputHistory h;
  h.step = step;
  h.u.resize(1, samples);
  h.du.resize(1, samples);
  for (int k = 0; k < samples; ++k) {
    h.u(0, k) = u(k * step);
    h.du(0, k) = du(k * step);
  }
  return h;
}

TEST(Discretisation, MatchesClosedFormForScalarSystem) {
  const double a = -3.0, b = 2.0, h = 0.01;
  const Discretisation first =
      discretise(scalar_system(a, b).A, scalar_system(a, b).B, h, HoldOrder::kFirstOrder);
  const double e = std::exp(a * h);
  EXPECT_NEAR(first.Phi(0, 0), e, 1e-15);
  EXPECT_NEAR(first.Gamma[0](0, 0), b * (e - 1.0) / a, 1e-15);
  // int_0^1 e^{a h (1 - tau)} h b tau dtau = b (e - 1 - a h) / (a^2 h).
  EXPECT_NEAR(first.Gamma[1](0, 0), b * (e - 1.0 - a * h) / (a * a * h), 1e-15);
  const Discretisation cubic =
      discretise(scalar_system(a, b).A, scalar_system(a, b).B, h, HoldOrder::kCubicHermite);
  EXPECT_EQ(cubic.Gamma.size(), 4u);
  EXPECT_NEAR(cubic.Gamma[0](0, 0), first.Gamma[0](0, 0), 1e-16);
}

TEST(Discretisation, CubicHoldIsExactForCubicInputs) {
  const double a = -2.0, h = 0.05;
  const InputHistory input = sampled(
      h, 41, [](double t) { return t * t * t; }, [](double t) { return 3.0 * t * t; });
  const SimulationResult r = simulate(scalar_system(a, 1.0), input, {h, HoldOrder::kCubicHermite});
  for (int k = 0; k < 41; k += 8) {
    EXPECT_NEAR(r.outputs(k, 0), cubic_input_solution(a, k * h),
                1e-12 * (1.0 + std::abs(cubic_input_solution(a, k * h))));
  }
}

TEST(Discretisation, FirstOrderHoldIsExactForRampInputs) {
  const double a = -2.0, h = 0.05;
  const InputHistory input = sampled(
      h, 41, [](double t) { return t; }, [](double) { return 1.0; });
  const SimulationResult r = simulate(scalar_system(a, 1.0), input, {h, HoldOrder::kFirstOrder});
  for (int k = 0; k < 41; k += 8) {
    const double t = k * h;
    const double exact = -t / a - 1.0 / (a * a) + std::exp(a * t) / (a * a);
    EXPECT_NEAR(r.outputs(k, 0), exact, 1e-13);
  }
}

double sine_error(HoldOrder hold, double h) {
  // x' = -x + sin(5 t): exact x = (sin 5t - 5 cos 5t)/26 + 5/26 e^-t.
  const int samples = static_cast<int>(std::round(2.0 / h)) + 1;
  const InputHistory input = sampled(
      h, samples, [](double t) { return std::sin(5.0 * t); },
      [](double t) { return 5.0 * std::cos(5.0 * t); });
  const SimulationResult r = simulate(scalar_system(-1.0, 1.0), input, {h, hold});
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * h;
    const double exact =
        (std::sin(5.0 * t) - 5.0 * std::cos(5.0 * t)) / 26.0 + 5.0 / 26.0 * std::exp(-t);
    worst = std::max(worst, std::abs(r.outputs(k, 0) - exact));
  }
  return worst;
}

TEST(Discretisation, CubicHoldConvergesFourthOrderAndFirstOrderHoldSecondOrder) {
  const double foh =
      sine_error(HoldOrder::kFirstOrder, 0.02) / sine_error(HoldOrder::kFirstOrder, 0.01);
  const double cubic =
      sine_error(HoldOrder::kCubicHermite, 0.02) / sine_error(HoldOrder::kCubicHermite, 0.01);
  EXPECT_NEAR(foh, 4.0, 0.2);
  EXPECT_NEAR(cubic, 16.0, 1.5);
}

TEST(Discretisation, TinyAndLargeInputColumnsKeepRelativeAccuracy) {
  // Two decoupled copies of the same system whose input columns differ by 1e12.
  Eigen::MatrixXd A = Eigen::Vector2d(-50.0, -50.0).asDiagonal();
  Eigen::MatrixXd B(2, 2);
  B << 1e6, 0.0, 0.0, 1e-6;
  const Discretisation d = discretise(A, B, 1e-3, HoldOrder::kCubicHermite);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(d.Gamma[j](1, 1) * 1e12, d.Gamma[j](0, 0), 1e-13 * std::abs(d.Gamma[j](0, 0)));
  }
}

TEST(Discretisation, NonPositiveStepIsRejected) {
  const StateSpace ss = scalar_system(-1.0, 1.0);
  try {
    discretise(ss.A, ss.B, 0.0, HoldOrder::kFirstOrder);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()), "simulation step h = 0 is out of range (0, 1] (s)");
  }
  EXPECT_THROW(discretise(ss.A, ss.B, std::nan(""), HoldOrder::kFirstOrder), OptionError);
}

}  // namespace
}  // namespace hisnet::runtime
