// The Lyapunov solver and the stationary variance of a model on filtered-white-noise road tracks
// (docs/MODEL.md §5.6), checked against closed forms, an independent frequency-domain quadrature
// of the half-car's direct Laplace solve, central differences, and the ISO 8608 line spectrum.
#include "runtime/numerics/stationary_variance.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/numerics/lyapunov.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/test_networks.h"
#include "tests/support/seeded_rng.h"

namespace hisnet::runtime {
namespace {

Eigen::MatrixXd random_matrix(std::mt19937_64& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return g(rng); });
}

// Stable with oscillatory modes: -3 I + skew + a little asymmetric noise.
Eigen::MatrixXd random_stable(std::mt19937_64& rng, int n) {
  const Eigen::MatrixXd S = random_matrix(rng, n, n);
  return -3.0 * Eigen::MatrixXd::Identity(n, n) + 10.0 * (S - S.transpose()) / std::sqrt(n) +
         0.3 * S;
}

StateSpace random_system(std::mt19937_64& rng, int n, int inputs) {
  StateSpace ss;
  ss.A = random_stable(rng, n);
  ss.B = random_matrix(rng, n, inputs);
  ss.C = random_matrix(rng, 2, n);
  ss.D = random_matrix(rng, 2, inputs);
  ss.D1 = 0.01 * random_matrix(rng, 2, inputs);
  for (int i = 0; i < n; ++i) ss.state_names.push_back("x" + std::to_string(i));
  for (int i = 0; i < inputs; ++i) ss.input_names.push_back("u" + std::to_string(i));
  ss.output_names = {"y0", "y1"};
  return ss;
}

// A static model y = D u + D1 u' with no states of its own but one (never driven) state.
StateSpace feedthrough_only(double d, double d1) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  ss.B = Eigen::MatrixXd::Zero(1, 1);
  ss.C = Eigen::MatrixXd::Zero(1, 1);
  ss.D = Eigen::MatrixXd::Constant(1, 1, d);
  ss.D1 = Eigen::MatrixXd::Constant(1, 1, d1);
  ss.state_names = {"x"};
  ss.input_names = {"u"};
  ss.output_names = {"y"};
  return ss;
}

TEST(Lyapunov, SolvesRandomStableEquationsToRounding) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  for (const int n : {1, 2, 5, 12, 24}) {
    const Eigen::MatrixXd A = random_stable(rng, n);
    const Eigen::MatrixXd M = random_matrix(rng, n, n);
    const Eigen::MatrixXd Q = M * M.transpose();
    const Eigen::MatrixXd P = solve_lyapunov(A, Q);
    const double residual = (A * P + P * A.transpose() + Q).norm();
    EXPECT_LT(residual, 1e-11 * (A.norm() * P.norm() + Q.norm()))
        << "n = " << n << hisnet::testing::seed_note(seed);
    // Q >= 0 and A stable: P is the Gramian, positive semidefinite.
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(),
              -1e-12 * P.norm())
        << hisnet::testing::seed_note(seed);
  }
}

TEST(Lyapunov, RefusesAnEquationWithoutAUniqueSolution) {
  // Eigenvalues +-2i: lambda_1 + conj(lambda_1) = 0.
  Eigen::MatrixXd A(2, 2);
  A << 0, 2, -2, 0;
  try {
    (void)solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2));
    FAIL() << "a lossless oscillator has no stationary variance";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not stable"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)solve_lyapunov(Eigen::MatrixXd::Identity(2, 3), Eigen::MatrixXd::Zero(2, 2)),
               ModelError);
}

TEST(StationaryVariance, TrackDisplacementAndRateMatchTheirClosedForms) {
  const TrackFilter f{1.5, 300.0, 2e-3};
  const double a = f.low_corner, b = f.high_corner, W = f.intensity;
  const std::array<Eigen::Index, 1> track{0};
  // Var z = W/(2 pi) int b^2 / ((w^2 + a^2)(w^2 + b^2)) dw = W b / (2 a (a + b)).
  const double z = stationary_variance(feedthrough_only(1.0, 0.0), 0, track, f);
  EXPECT_NEAR(z, W * b / (2 * a * (a + b)), 1e-12 * z);
  // Var z' = W/(2 pi) int b^2 w^2 / (...) dw = W b^2 / (2 (a + b)).
  const double rate = stationary_variance(feedthrough_only(0.0, 1.0), 0, track, f);
  EXPECT_NEAR(rate, W * b * b / (2 * (a + b)), 1e-12 * rate);
  // Two independent tracks add their variances.
  StateSpace two = feedthrough_only(1.0, 0.0);
  two.B = Eigen::MatrixXd::Zero(1, 2);
  two.D = Eigen::MatrixXd::Constant(1, 2, 1.0);
  two.D1 = Eigen::MatrixXd::Zero(1, 2);
  two.input_names = {"u0", "u1"};
  const std::array<Eigen::Index, 2> both{0, 1};
  EXPECT_NEAR(stationary_variance(two, 0, both, f), 2 * z, 1e-12 * z);
}

TEST(StationaryVariance, BadArgumentsAreRefusedWithTheirValues) {
  const StateSpace ss = feedthrough_only(1.0, 0.0);
  const std::array<Eigen::Index, 1> track{0}, bad_track{3};
  EXPECT_THROW((void)stationary_variance(ss, 1, track, TrackFilter{}), ModelError);
  EXPECT_THROW((void)stationary_variance(ss, 0, bad_track, TrackFilter{}), ModelError);
  try {
    (void)stationary_variance(ss, 0, track, TrackFilter{5.0, 2.0, 1e-3});
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("a = 5, b = 2"), std::string::npos) << e.what();
  }
}

// Var y = (W / pi) int_0^inf sum_tracks |H_y,track(jw)|^2 |F(jw)|^2 dw, F = b / ((s + a)(s + b)):
// the trapezoid rule on a fine logarithmic grid of the half-car's direct Laplace-domain solve
// (runtime/vehicle/half_car_frequency_response.h), which shares no code with the state space.
// The grid must resolve the sharpest resonance: N12's hydraulic mode (I || C behind R) has a
// damping ratio of 2.3e-4 at 317 rad/s, and 60 000 points over 12 decades miss its peak by
// 1.5e-4 of the variance (the reason J on the road is a Lyapunov solve, not a frequency sum).
Eigen::VectorXd quadrature_variances(const VehicleParameters& p, const BranchOperator& g,
                                     const std::vector<int>& outputs, const TrackFilter& f) {
  const double lo = std::log(1e-2), hi = std::log(1e7);
  const int points = 400000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(outputs.size()));
  for (int k = 0; k <= points; ++k) {
    const double w = std::exp(lo + (hi - lo) * k / points);
    const std::complex<double> s(0.0, w);
    const Eigen::MatrixXcd H = half_car_frequency_response(p, g, g, s);
    const double shape = std::norm(f.high_corner / ((s + f.low_corner) * (s + f.high_corner)));
    const double weight = (k == 0 || k == points ? 0.5 : 1.0) * shape * w;  // dw = w d(ln w)
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      sum(static_cast<Eigen::Index>(i)) += weight * (std::norm(H(outputs[i], half_car::kZrL)) +
                                                     std::norm(H(outputs[i], half_car::kZrR)));
    }
  }
  return f.intensity / std::numbers::pi * (hi - lo) / points * sum;
}

TEST(StationaryVariance, HalfCarOutputsMatchAFrequencyDomainQuadratureOfTheLaplaceSolve) {
  const auto p = VehicleParameters::defaults();
  const TrackFilter f = track_filter(RoughRoadOptions{});
  const std::array<Eigen::Index, 2> tracks{half_car::kZrL, half_car::kZrR};
  const std::vector<int> outputs{half_car::kZddS, half_car::kFtR, half_car::kDeltaR, half_car::kFR};
  for (const auto& [name, g] : {std::pair{"N17", testing::n17_branch(p.C_A)},
                                std::pair{"N12", testing::n12_branch(p.C_A)}}) {
    const StateSpace ss = half_car_state_space(p, g, g);
    const Eigen::VectorXd quadrature = quadrature_variances(p, g, outputs, f);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const double want = quadrature(static_cast<Eigen::Index>(i));
      EXPECT_NEAR(stationary_variance(ss, outputs[i], tracks, f), want, 1e-6 * want)
          << name << " " << half_car::kOutputNames[outputs[i]];
    }
  }
}

TEST(StationaryVariance, GradientMatchesCentralDifferences) {
  const auto seed = hisnet::testing::test_seed();
  std::mt19937_64 rng(seed);
  const TrackFilter f{1.0, 200.0, 1e-2};
  const std::array<Eigen::Index, 2> tracks{0, 1};
  for (const int n : {2, 6, 10}) {
    const StateSpace ss = random_system(rng, n, 3);
    std::vector<StateSpaceDerivative> d(4);
    for (auto& di : d) {
      di.A = random_matrix(rng, n, n);
      di.B = random_matrix(rng, n, 3);
      di.C = random_matrix(rng, 2, n);
      di.D = random_matrix(rng, 2, 3);
      di.D1 = 0.01 * random_matrix(rng, 2, 3);
    }
    d[2].A.setZero();  // moves only the output row and feedthroughs
    d[2].B.setZero();
    for (const int out : {0, 1}) {
      Eigen::VectorXd gradient;
      const double v = stationary_variance(ss, d, out, tracks, f, gradient);
      EXPECT_DOUBLE_EQ(v, stationary_variance(ss, out, tracks, f));
      ASSERT_EQ(gradient.size(), 4);
      for (int k = 0; k < 4; ++k) {
        const double h = 1e-6;
        const auto moved = [&](double t) {
          StateSpace m = ss;
          m.A += t * d[k].A;
          m.B += t * d[k].B;
          m.C += t * d[k].C;
          m.D += t * d[k].D;
          m.D1 += t * d[k].D1;
          return stationary_variance(m, out, tracks, f);
        };
        const double fd = (moved(h) - moved(-h)) / (2 * h);
        EXPECT_NEAR(gradient(k), fd, 1e-6 * (std::abs(fd) + v))
            << "n " << n << " output " << out << " parameter " << k
            << hisnet::testing::seed_note(seed);
      }
    }
  }
}

TEST(StationaryVariance, BodyAccelerationAgreesWithTheIsoLineSpectrumOfTheRoad) {
  // The rough road of simulate --scenario road is a sum of cosines (RoughRoad): its expected
  // mean square over the random phases is sum_k A_k^2/2 (|H_L(jw_k)|^2 + |H_R(jw_k)|^2). The
  // filtered-white-noise model has first-order band edges where the line spectrum has sharp
  // ones, and lines 0.1 Hz apart; for the body's acceleration (1-15 Hz) the two agree closely.
  const auto p = VehicleParameters::defaults();
  const auto g = testing::n17_branch(p.C_A);
  const StateSpace ss = half_car_state_space(p, g, g);
  const RoughRoadOptions o;
  const RoughRoad road(o);
  double lines = 0.0;
  for (const auto& c : road.components()) {
    const std::complex<double> s(0.0, 2 * std::numbers::pi * c.n * o.speed);
    const Eigen::MatrixXcd H = frequency_response(ss, s);
    lines += 0.5 * c.amplitude * c.amplitude *
             (std::norm(H(half_car::kZddS, half_car::kZrL)) +
              std::norm(H(half_car::kZddS, half_car::kZrR)));
  }
  const std::array<Eigen::Index, 2> tracks{half_car::kZrL, half_car::kZrR};
  const double filtered = stationary_variance(ss, half_car::kZddS, tracks, track_filter(o));
  EXPECT_NEAR(std::sqrt(filtered), std::sqrt(lines), 0.03 * std::sqrt(lines));
}

}  // namespace
}  // namespace hisnet::runtime
