// The full car's load cases (docs/MODEL.md §5.7): where each input lands, the rear wheel's
// delay, the fishhook's moment against the half-car's, and braking's held pitch against the
// static pitch stiffness of the direct Laplace solve (a time simulation checked by s = 0).
#include "runtime/load_cases/full_car_load_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "runtime/errors.h"
#include "runtime/numerics/simulator.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

namespace fc = full_car;

TEST(FullCarLoadCases, ABumpAcrossTheLaneReachesTheRearWheelAWheelbaseLater) {
  const FullCarParameters p = FullCarParameters::defaults();
  const BumpOptions o;  // 25 mm, 1 m, 10 m/s from 0.5 s
  const double h = 2e-3;
  const InputHistory single = full_car_bump(o, fc::kFR, false, p, h);
  EXPECT_GT(single.u.row(fc::kZrFR).maxCoeff(), 0.0249);
  for (const int row : {fc::kZrFL, fc::kZrRL, fc::kZrRR, fc::kMx, fc::kMy}) {
    EXPECT_EQ(single.u.row(row).cwiseAbs().maxCoeff(), 0.0) << row;
  }
  BumpOptions short_window = o;
  short_window.duration = 1.0;  // holds the front's bump (0.5 to 0.6 s), not the rear's
  const InputHistory across = full_car_bump(short_window, fc::kFR, true, p, h);
  const auto delay = static_cast<Eigen::Index>(std::lround(p.wheelbase() / o.speed / h));
  // The window grew to hold the rear's bump (0.76 to 0.86 s) and 1 s after.
  EXPECT_NEAR(static_cast<double>(across.u.cols() - 1) * h, 0.5 + 0.26 + 0.1 + 1.0, 1e-9);
  for (Eigen::Index k = 0; k + delay < across.u.cols(); ++k) {
    EXPECT_NEAR(across.u(fc::kZrRR, k + delay), across.u(fc::kZrFR, k), 1e-12) << k;
  }
  EXPECT_GT(across.u.row(fc::kZrRR).maxCoeff(), 0.0249);
  EXPECT_EQ(across.u.row(fc::kZrRL).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FullCarLoadCases, TheFishhookMomentIsTheHalfCarsScaledByTheMass) {
  const FullCarParameters p = FullCarParameters::defaults();
  const VehicleParameters v = VehicleParameters::defaults();
  const InputHistory full = full_car_fishhook(FishhookOptions{}, p, 2e-3);
  const InputHistory half = Fishhook().input_history(v, 2e-3);
  ASSERT_EQ(full.u.cols(), half.u.cols());
  const double ratio = p.m_s * p.h_r / (v.m_s * v.h_r);
  const double scale = half.u.row(half_car::kMx).cwiseAbs().maxCoeff();
  EXPECT_LT((full.u.row(fc::kMx) - ratio * half.u.row(half_car::kMx)).cwiseAbs().maxCoeff(),
            1e-9 * scale * ratio);
  EXPECT_EQ(full.u.row(fc::kMy).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FullCarLoadCases, HeldBrakingPitchesTheBodyByTheStaticPitchCompliance) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters p = FullCarParameters::with_front_axle(v);
  const auto pipelines = cross_axle_pipelines(v.R_u, v.R_l, benchmark_branch(v));
  BrakingOptions o;
  o.start_time = 0.5013;  // corners between samples: the step means carry them
  o.duration = 8.0;
  const double h = 2e-3;
  const InputHistory braking = full_car_braking(o, p, h);
  EXPECT_NEAR(braking.u(fc::kMy, braking.u.cols() - 1),
              -p.m_s * p.h_cg * o.deceleration_g * o.gravity, 1e-9);
  ASSERT_GT(braking.mean.size(), 0);
  const SimulationResult r =
      simulate(full_car_port_state_space(p, pipelines), braking, SimulationOptions{h, {}});
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::MatrixXcd H0 = full_car_port_frequency_response(p, pipelines, 0.0);
  const double settled = H0(fc::kPhi, fc::kMy).real() * braking.u(fc::kMy, braking.u.cols() - 1);
  EXPECT_LT(settled, 0.0);  // nose down
  const Eigen::Index end = r.outputs.rows() - 1;
  EXPECT_NEAR(r.outputs(end, fc::kPhi), settled, 1e-4 * std::abs(settled));
  // phi > 0 raises the front (docs/MODEL.md §2.1): nose down compresses the front struts and
  // extends the rear ones.
  EXPECT_LT(r.outputs(end, fc::kPhi), 0.0);
  EXPECT_GT(r.outputs(end, fc::kDeltaFL), 0.0);
  EXPECT_LT(r.outputs(end, fc::kDeltaRL), 0.0);
  // Heave and pitch only: no roll, the left and right struts alike.
  EXPECT_LT(r.outputs.col(fc::kTheta).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.outputs.col(fc::kDeltaFL) - r.outputs.col(fc::kDeltaFR)).cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(FullCarLoadCases, HeldRoadWarpLoadsTheTyresByTheStaticWarpStiffness) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters p = FullCarParameters::with_front_axle(v);
  WarpOptions o;
  o.start_time = 0.3007;  // corners between samples
  o.duration = 10.0;
  const double h = 2e-3;
  const InputHistory warp = full_car_warp(o, h);
  const Eigen::Index last = warp.u.cols() - 1;
  EXPECT_DOUBLE_EQ(warp.u(fc::kZrFL, last), o.amplitude);
  EXPECT_DOUBLE_EQ(warp.u(fc::kZrFR, last), -o.amplitude);
  EXPECT_DOUBLE_EQ(warp.u(fc::kZrRL, last), -o.amplitude);
  EXPECT_DOUBLE_EQ(warp.u(fc::kZrRR, last), o.amplitude);
  for (const bool cross : {true, false}) {
    const auto pipelines = cross ? cross_axle_pipelines(v.R_u, v.R_l, benchmark_branch(v))
                                 : per_axle_pipelines(v.R_u, v.R_l, benchmark_branch(v));
    const SimulationResult r =
        simulate(full_car_port_state_space(p, pipelines), warp, SimulationOptions{h, {}});
    ASSERT_TRUE(r.ok()) << r.message;
    const Eigen::MatrixXcd H0 = full_car_port_frequency_response(p, pipelines, 0.0);
    const double settled = o.amplitude * (H0(fc::kFtFL, fc::kZrFL) - H0(fc::kFtFL, fc::kZrFR) -
                                          H0(fc::kFtFL, fc::kZrRL) + H0(fc::kFtFL, fc::kZrRR))
                                             .real();
    EXPECT_NEAR(r.outputs(last, fc::kFtFL), settled, 1e-4 * std::abs(settled)) << cross;
  }
}

TEST(FullCarLoadCases, BadBrakingOptionsAreNamed) {
  BrakingOptions o;
  o.duration = 0.7;  // before the ramp ends
  try {
    (void)full_car_braking(o, FullCarParameters::defaults(), 2e-3);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("braking.duration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hisnet::runtime
