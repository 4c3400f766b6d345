// Component laws of physical/components: each law, its inverse or derivative, and its
// linearisation (docs/MODEL.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physical/components/accumulator.h"
#include "physical/components/cylinder.h"
#include "physical/components/dual_spring_device.h"
#include "physical/components/orifice.h"
#include "physical/components/pipe.h"
#include "runtime/errors.h"

namespace hisnet::physical {
namespace {

const FluidProperties kOil{};

TEST(Orifice, PressureDropIsTheExactInverseOfTheFlowLaw) {
  const Orifice o({0.01, 0.7, 1000.0, 0.0}, kOil);
  for (double dp : {-3e6, -2e4, -50.0, -1.0, 0.0, 0.3, 435.0, 1e3, 5e5, 8e6}) {
    const double q = o.flow(dp);
    EXPECT_NEAR(o.pressure_drop(q), dp, 1e-9 * std::max(1.0, std::abs(dp))) << dp;
  }
}

TEST(Orifice, TurbulentAtLargeDropAndLaminarNearZero) {
  const Orifice o({0.01, 0.7, 1000.0, 0.0}, kOil);
  const double q = 2e-3;
  EXPECT_NEAR(o.pressure_drop(q), o.turbulent_pressure_drop(q),
              1e-3 * o.turbulent_pressure_drop(q));
  const double a = std::numbers::pi * 0.01 * 0.01 / 4.0;
  EXPECT_NEAR(o.tangent_resistance(q), kOil.density * q / (0.49 * a * a),
              1e-3 * o.tangent_resistance(q));
  // Laminar: R_tan(0) = sqrt(p_cr)/K and Δp ∝ Q for tiny flows.
  EXPECT_NEAR(o.tangent_resistance(0.0), std::sqrt(o.transition_pressure()) / o.flow_gain(),
              1e-9 * o.tangent_resistance(0.0));
  EXPECT_NEAR(o.pressure_drop(1e-9) / 1e-9, o.tangent_resistance(0.0),
              1e-6 * o.tangent_resistance(0.0));
}

TEST(Orifice, TransitionPressureFollowsTheCriticalFlowNumberWithAFloor) {
  const Orifice o({0.01, 0.7, 1000.0, 0.0}, kOil);
  EXPECT_NEAR(o.transition_pressure(), kOil.density / 8.0 * std::pow(1000.0 * 20e-6 / 0.01, 2),
              1e-9);
  const Orifice floored({0.03, 0.7, 1000.0, 1000.0}, kOil);
  EXPECT_DOUBLE_EQ(floored.transition_pressure(), 1000.0);
}

TEST(Orifice, LeastSquaresFitFormulaRoundTripsTheDiameter) {
  const double R = 1e8, Q = 2.7e-3;
  const double d = orifice_diameter_for_resistance(R, 0.7, kOil.density, Q);
  EXPECT_NEAR(equivalent_linear_resistance(d, 0.7, kOil.density, Q), R, 1e-6 * R);
  // The closed form is the least-squares slope of the turbulent law over [0, Q_max].
  const Orifice o({d, 0.7, 1000.0, 0.0}, kOil);
  double num = 0, den = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double q = Q * i / 2000.0;
    num += q * o.turbulent_pressure_drop(q);
    den += q * q;
  }
  EXPECT_NEAR(num / den, R, 2e-3 * R);
}

TEST(Orifice, ZeroDiameterIsRejectedWithItsName) {
  try {
    Orifice({0.0, 0.7, 1000.0, 0.0}, kOil, "d_a");
    FAIL() << "no error";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("d_a.diameter = 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
}

TEST(StraightPipe, LaminarFrictionIsHagenPoiseuilleAndInertanceRhoLOverA) {
  const StraightPipe p({0.012, 1.0, 0.0}, kOil);
  const double mu = kOil.dynamic_viscosity();
  EXPECT_NEAR(p.laminar_resistance(), 128 * mu / (std::numbers::pi * std::pow(0.012, 4)), 1.0);
  EXPECT_NEAR(p.inertance(), kOil.density / (std::numbers::pi * 0.012 * 0.012 / 4), 1.0);
  const double q = 1e-5;  // Re ~ 50
  EXPECT_LT(p.reynolds(q), 2000.0);
  EXPECT_NEAR(p.pressure_drop(q), p.laminar_resistance() * q, 1e-12 * p.laminar_resistance());
}

TEST(StraightPipe, TurbulentFrictionIsBlasiusAndTheDerivativeMatchesDifferences) {
  const StraightPipe p({0.012, 2.0, 0.0}, kOil);
  const double q = 2e-3;
  const double re = p.reynolds(q);
  ASSERT_GT(re, 4000.0);
  const double v = q / p.area();
  EXPECT_NEAR(p.pressure_drop(q),
              0.3164 * std::pow(re, -0.25) * 2.0 / 0.012 * kOil.density * v * v / 2,
              1e-9 * p.pressure_drop(q));
  for (double x : {1e-5, 3.2e-4, 4.5e-4, 6e-4, 2e-3, -7e-4}) {  // laminar, blend, turbulent
    const double h = 1e-7 * std::abs(x);
    const double fd = (p.pressure_drop(x + h) - p.pressure_drop(x - h)) / (2 * h);
    EXPECT_NEAR(p.pressure_drop_derivative(x), fd, 1e-5 * std::abs(fd)) << x;
  }
}

TEST(GasAccumulator, LinearComplianceIsGasVolumeOverNTimesP0) {
  const AccumulatorParameters a{1.4e-3, 1.5e6, 1.4, 1.0, 1e-5};
  const GasAccumulator acc(a, kOil, 2e6);
  EXPECT_NEAR(acc.static_gas_volume(), 1.4e-3 * 1.5 / 2.0, 1e-15);
  EXPECT_NEAR(acc.linear_compliance(), 1.05e-3 / (1.4 * 2e6), 1e-20);
  const double vl = acc.static_liquid_volume();
  EXPECT_NEAR(acc.pressure(vl), 2e6, 1e-6);
  EXPECT_NEAR(1.0 / acc.pressure_derivative(vl), acc.linear_compliance(), 1e-22);
}

TEST(GasAccumulator, StoredEnergyIsTheIntegralOfGaugePressure) {
  const GasAccumulator acc({1.4e-3, 1.5e6, 1.4, 1.0, 1e-5}, kOil, 2e6);
  const double vl0 = acc.static_liquid_volume();
  EXPECT_NEAR(acc.stored_energy(vl0), 0.0, 1e-12);
  for (double dv : {-3e-4, -1e-4, 1e-4, 5e-4, -vl0 - 1e-6}) {  // the last one below the stop
    const double v = vl0 + dv, h = 1e-9;
    const double de = (acc.stored_energy(v + h) - acc.stored_energy(v - h)) / (2 * h);
    EXPECT_NEAR(de, acc.pressure(v) - 2e6, 1e-4 * std::abs(acc.pressure(v) - 2e6)) << dv;
    EXPECT_GT(acc.stored_energy(v), 0.0);
  }
  EXPECT_TRUE(acc.bottomed(-1e-9));
}

TEST(GasAccumulator, PrechargeAboveSystemPressureIsAnError) {
  try {
    GasAccumulator({1.4e-3, 2.5e6, 1.4, 1.0, 1e-5}, kOil, 2e6, "accumulator");
    FAIL() << "no error";
  } catch (const runtime::ParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("accumulator.precharge_pressure = 2.5e6"), std::string::npos) << m;
    EXPECT_NE(m.find("p_pre < p_0"), std::string::npos) << m;
  }
}

TEST(DualSpringDevice, ComplianceIsAreaSquaredOverSpringSum) {
  DualSpringDeviceParameters p;
  p.piston_area = 2e-3;
  p.spring_rate_1 = 3e4;
  p.spring_rate_2 = 1e4;
  const DualSpringDevice d(p);
  EXPECT_NEAR(d.compliance(), 4e-6 / 4e4, 1e-20);
  // Static balance A_d Δp = k x.
  EXPECT_NEAR(d.acceleration(0.01, 0.0, 4e4 * 0.01 / 2e-3), 0.0, 1e-9);
  EXPECT_EQ(d.end_stop_force(0.9 * p.travel_limit), 0.0);
  EXPECT_LT(d.end_stop_force(1.1 * p.travel_limit), 0.0);
  EXPECT_FALSE(d.within_travel(1.1 * p.travel_limit));
}

TEST(Cylinder, ChamberVolumesFollowTheCompression) {
  const Cylinder c({0.05, 0.02, 0.2, 2e-5});
  EXPECT_NEAR(c.lower_area(), std::numbers::pi * 0.05 * 0.05 / 4, 1e-15);
  EXPECT_NEAR(c.upper_area(), std::numbers::pi * (0.05 * 0.05 - 0.02 * 0.02) / 4, 1e-15);
  EXPECT_NEAR(c.lower_volume(0.01) - c.lower_volume(0.0), -c.lower_area() * 0.01, 1e-15);
  EXPECT_NEAR(c.upper_volume(0.01) - c.upper_volume(0.0), c.upper_area() * 0.01, 1e-15);
  EXPECT_NEAR(c.force(1e5, 1e5), 1e5 * c.rod_area(), 1e-9);
}

TEST(Cylinder, RodNotBelowBoreIsAnError) {
  EXPECT_THROW(Cylinder({0.05, 0.05, 0.2, 2e-5}), runtime::ParameterError);
}

}  // namespace
}  // namespace hisnet::physical
