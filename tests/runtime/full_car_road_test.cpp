// The four-wheel ISO 8608 road (docs/MODEL.md §5.7): the rear wheels meet each track a
// wheelbase after the front ones, the delay carried exactly by the lagged covariance
// e^{A tau} Sigma. Checked against a frequency-domain integral with e^{-j w tau} (an
// independent second method), against one track driving both inputs at zero delay, against
// independent tracks at a long delay, and for the car's mirror symmetry.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

#include "runtime/errors.h"
#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/numerics/stationary_variance.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/full_car_port_model.h"

namespace hisnet::runtime {
namespace {

namespace fc = full_car;

StateSpace benchmark_car(const FullCarParameters& p) {
  const auto v = VehicleParameters::defaults();
  return full_car_port_state_space(p, cross_axle_pipelines(v.R_u, v.R_l, benchmark_branch(v)));
}

// (W/pi) int_0^inf sum_tracks |F(jw) (H_front(jw) + H_rear(jw) e^{-jw tau})|^2 dw for every
// output, F = b/((s + a)(s + b)): Simpson's rule in ln w over [1e-4, 1e6] rad/s.
Eigen::VectorXd integrated_variances(const StateSpace& ss,
                                     const std::array<DelayedTrack, 2>& tracks,
                                     const TrackFilter& f, double tau) {
  const Eigen::Index n = ss.num_states();
  // From 1e-7 rad/s (the missed low tail of roll, ~ 2e-7 / (pi a), is < 1e-7 relative) to
  // 1e6 (the missed D1 tail, ~ 2 b / (pi 1e6) of a D1-only variance, is < 3e-4 of it and far
  // less of any output here); ln-step 1.2e-4 resolves the delay's period 2 pi / tau below
  // 1e4 rad/s with over 4000 points.
  const double lo = std::log(1e-7), hi = std::log(1e6);
  const int steps = 250000;  // even
  const double du = (hi - lo) / steps;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(ss.num_outputs());
  const Eigen::MatrixXcd A = ss.A.cast<std::complex<double>>();
  Eigen::MatrixXcd Bc(n, 4);
  for (int t = 0; t < 2; ++t) {
    Bc.col(2 * t) = ss.B.col(tracks[t].front).cast<std::complex<double>>();
    Bc.col(2 * t + 1) = ss.B.col(tracks[t].rear).cast<std::complex<double>>();
  }
  for (int k = 0; k <= steps; ++k) {
    const double w = std::exp(lo + k * du);
    const std::complex<double> s(0.0, w);
    const Eigen::MatrixXcd X = (s * Eigen::MatrixXcd::Identity(n, n) - A).partialPivLu().solve(Bc);
    const std::complex<double> F = f.high_corner / ((s + f.low_corner) * (s + f.high_corner));
    const std::complex<double> delay = std::exp(-s * tau);
    Eigen::VectorXd value = Eigen::VectorXd::Zero(ss.num_outputs());
    for (int t = 0; t < 2; ++t) {
      const Eigen::Index fi = tracks[t].front, ri = tracks[t].rear;
      const Eigen::VectorXcd Hf = ss.C.cast<std::complex<double>>() * X.col(2 * t) +
                                  ss.D.col(fi).cast<std::complex<double>>() +
                                  s * ss.D1.col(fi).cast<std::complex<double>>();
      const Eigen::VectorXcd Hr = ss.C.cast<std::complex<double>>() * X.col(2 * t + 1) +
                                  ss.D.col(ri).cast<std::complex<double>>() +
                                  s * ss.D1.col(ri).cast<std::complex<double>>();
      value += (F * (Hf + Hr * delay)).cwiseAbs2();
    }
    const double weight = (k == 0 || k == steps) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += weight * w * value;  // dw = w du
  }
  return (f.intensity / M_PI) * (du / 3.0) * sum;
}

TEST(FullCarRoad, TheDelayedRoadMatchesAnIntegralWithTheExactDelay) {
  const FullCarParameters p = FullCarParameters::with_front_axle(VehicleParameters::defaults());
  const StateSpace ss = benchmark_car(p);
  const RoughRoadOptions road;  // class C at 20 m/s
  const TrackFilter f = track_filter(road);
  const double tau = p.wheelbase() / road.speed;
  const std::array<DelayedTrack, 2> tracks{DelayedTrack{fc::kZrFL, fc::kZrRL},
                                           DelayedTrack{fc::kZrFR, fc::kZrRR}};
  const Eigen::VectorXd lyapunov = stationary_variances(ss, tracks, f, tau);
  const Eigen::VectorXd integral = integrated_variances(ss, tracks, f, tau);
  for (const int out :
       {fc::kZddS, fc::kTheta, fc::kPhi, fc::kFFR, fc::kFRL, fc::kFtFL, fc::kDeltaRR}) {
    EXPECT_NEAR(lyapunov(out), integral(out), 1e-4 * integral(out)) << fc::kOutputNames[out];
  }
  // The delay matters: the same road without it is another answer, and so is the rear leading
  // the front (a swapped lag, e^{A^T tau} for e^{A tau}, would give that one).
  const Eigen::VectorXd undelayed = stationary_variances(ss, tracks, f, 0.0);
  EXPECT_GT(std::abs(undelayed(fc::kPhi) - lyapunov(fc::kPhi)), 0.05 * lyapunov(fc::kPhi));
  const std::array<DelayedTrack, 2> swapped{DelayedTrack{fc::kZrRL, fc::kZrFL},
                                            DelayedTrack{fc::kZrRR, fc::kZrFR}};
  const Eigen::VectorXd reversed = stationary_variances(ss, swapped, f, tau);
  for (const int out : {fc::kZddS, fc::kPhi, fc::kFFR}) {
    EXPECT_GT(std::abs(reversed(out) - lyapunov(out)), 1e-2 * lyapunov(out))
        << fc::kOutputNames[out];
  }
  // The load case pairs each front wheel with the rear one on its side, a wheelbase later.
  const Eigen::VectorXd rms = full_car_road_rms(ss, p, road);
  for (Eigen::Index out = 0; out < ss.num_outputs(); ++out) {
    EXPECT_NEAR(rms(out) * rms(out), lyapunov(out), 1e-12 * lyapunov(out)) << out;
  }
}

TEST(FullCarRoad, AtALongDelayTheFrontAndRearInputsAreIndependentTracks) {
  const FullCarParameters p = FullCarParameters::with_front_axle(VehicleParameters::defaults());
  const StateSpace ss = benchmark_car(p);
  const TrackFilter f = track_filter(RoughRoadOptions{});
  const std::array<DelayedTrack, 2> tracks{DelayedTrack{fc::kZrFL, fc::kZrRL},
                                           DelayedTrack{fc::kZrFR, fc::kZrRR}};
  // 100 s: the slowest correlation (the filter's 1.38 rad/s corner) has decayed by e^-138.
  const Eigen::VectorXd v = stationary_variances(ss, tracks, f, 100.0);
  const std::array<Eigen::Index, 4> four{fc::kZrFL, fc::kZrRL, fc::kZrFR, fc::kZrRR};
  for (Eigen::Index out = 0; out < ss.num_outputs(); ++out) {
    const double independent = stationary_variance(ss, out, four, f);
    EXPECT_NEAR(v(out), independent, 1e-9 * independent)
        << fc::kOutputNames[static_cast<std::size_t>(out)];
  }
}

TEST(FullCarRoad, AtZeroDelayOneTrackDrivesBothInputsAsOneSummedInput) {
  const FullCarParameters p = FullCarParameters::with_front_axle(VehicleParameters::defaults());
  const StateSpace ss = benchmark_car(p);
  StateSpace merged = ss;  // the rear columns added into the front ones
  for (const auto& [front, rear] :
       {std::pair{fc::kZrFL, fc::kZrRL}, std::pair{fc::kZrFR, fc::kZrRR}}) {
    merged.B.col(front) += ss.B.col(rear);
    merged.D.col(front) += ss.D.col(rear);
    merged.D1.col(front) += ss.D1.col(rear);
  }
  const TrackFilter f = track_filter(RoughRoadOptions{});
  const std::array<DelayedTrack, 2> tracks{DelayedTrack{fc::kZrFL, fc::kZrRL},
                                           DelayedTrack{fc::kZrFR, fc::kZrRR}};
  const Eigen::VectorXd v = stationary_variances(ss, tracks, f, 0.0);
  const std::array<Eigen::Index, 2> fronts{fc::kZrFL, fc::kZrFR};
  for (Eigen::Index out = 0; out < ss.num_outputs(); ++out) {
    const double one = stationary_variance(merged, out, fronts, f);
    EXPECT_NEAR(v(out), one, 1e-9 * std::abs(one))
        << fc::kOutputNames[static_cast<std::size_t>(out)];
  }
}

TEST(FullCarRoad, MirrorCornersHaveEqualRmsAndBadDelaysAreRefused) {
  const FullCarParameters p = FullCarParameters::with_front_axle(VehicleParameters::defaults());
  const StateSpace ss = benchmark_car(p);
  const Eigen::VectorXd rms = full_car_road_rms(ss, p, RoughRoadOptions{});
  EXPECT_NEAR(rms(fc::kFFL), rms(fc::kFFR), 1e-9 * rms(fc::kFFR));
  EXPECT_NEAR(rms(fc::kFtRL), rms(fc::kFtRR), 1e-9 * rms(fc::kFtRR));
  EXPECT_GT(rms(fc::kZddS), 0.1);  // m/s^2 on a class C road at 20 m/s
  EXPECT_LT(rms(fc::kZddS), 5.0);
  const TrackFilter f = track_filter(RoughRoadOptions{});
  const std::array<DelayedTrack, 1> twice{DelayedTrack{fc::kZrFL, fc::kZrFL}};
  EXPECT_THROW((void)stationary_variances(ss, twice, f, 0.1), ModelError);
  const std::array<DelayedTrack, 1> one{DelayedTrack{fc::kZrFL, fc::kZrRL}};
  EXPECT_THROW((void)stationary_variances(ss, one, f, -0.1), ModelError);
  EXPECT_THROW((void)stationary_variances(ss, one, f, NAN), ModelError);
  RoughRoadOptions slow;
  slow.speed = -1;
  EXPECT_THROW((void)full_car_road_rms(ss, p, slow), OptionError);
  // An unstable model has no stationary state, although its Lyapunov equation may have a
  // solution: refused, not answered.
  StateSpace unstable = ss;
  unstable.A(0, 0) += 50.0;
  std::string why;
  ASSERT_FALSE(is_stable(unstable, &why));
  EXPECT_THROW((void)stationary_variances(unstable, one, f, 0.1), ModelError);
}

}  // namespace
}  // namespace hisnet::runtime
