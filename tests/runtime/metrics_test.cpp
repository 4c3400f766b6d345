#include "runtime/numerics/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/errors.h"
#include "runtime/load_cases/rough_road.h"
#include "runtime/vehicle/half_car_model.h"

namespace hisnet::runtime {
namespace {

TEST(Metrics, PeakAndRmsOfAWholeNumberOfSinePeriods) {
  Eigen::VectorXd y(1000);
  for (int k = 0; k < 1000; ++k) y(k) = -3.0 * std::sin(2.0 * std::numbers::pi * 5.0 * k / 1000.0);
  EXPECT_NEAR(peak_abs(y), 3.0, 1e-12);
  EXPECT_NEAR(rms(y), 3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(peak_abs(Eigen::VectorXd()), 0.0);
}

TEST(Metrics, RoughRoadReportsBodyAccelerationAndTyreForceRms) {
  const auto p = VehicleParameters::defaults();
  const StateSpace ss = half_car_state_space(p, benchmark_branch(p), benchmark_branch(p));
  const SimulationResult r = simulate(ss, RoughRoad().input_history());
  ASSERT_TRUE(r.ok()) << r.message;
  const OutputMetrics m = output_metrics(r);
  EXPECT_EQ(m.names.size(), 9u);
  // Class C at 20 m/s on a passenger car: body acceleration of order 1 m/s^2, tyre force of
  // order 1 kN (sanity bounds, not reference values).
  EXPECT_GT(m.rms_of("zdd_s"), 0.2);
  EXPECT_LT(m.rms_of("zdd_s"), 5.0);
  EXPECT_GT(m.rms_of("F_tR"), 200.0);
  EXPECT_LT(m.rms_of("F_tR"), 5000.0);
  EXPECT_GE(m.peak_of("F_tR"), m.rms_of("F_tR"));
  EXPECT_THROW(m.rms_of("nope"), ModelError);
}

}  // namespace
}  // namespace hisnet::runtime
