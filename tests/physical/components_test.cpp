// Component laws of physical/components: each law, its inverse or derivative, and its
// linearisation (docs/MODEL.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "physical/components/accumulator.h"
#include "physical/components/cylinder.h"
#include "physical/components/dual_spring_device.h"
#include "physical/components/fluid_volume.h"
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

TEST(Pipe, LaminarFrictionIsHagenPoiseuilleAndInertanceRhoLOverA) {
  const Pipe p({0.012, 1.0, 0.0}, kOil);
  const double mu = kOil.dynamic_viscosity();
  EXPECT_NEAR(p.laminar_resistance(), 128 * mu / (std::numbers::pi * std::pow(0.012, 4)), 1.0);
  EXPECT_NEAR(p.inertance(), kOil.density / (std::numbers::pi * 0.012 * 0.012 / 4), 1.0);
  const double q = 1e-5;  // Re ~ 50
  EXPECT_LT(p.reynolds(q), 2000.0);
  EXPECT_NEAR(p.pressure_drop(q), p.laminar_resistance() * q, 1e-12 * p.laminar_resistance());
}

TEST(Pipe, TurbulentFrictionIsBlasiusAndTheDerivativeMatchesDifferences) {
  const Pipe p({0.012, 2.0, 0.0}, kOil);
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

TEST(Pipe, SlowFlowInACoilHasTheStraightPipesFriction) {
  // Below the Dean number 11.6 the secondary flow is negligible (White 1929).
  const Pipe straight({0.01, 5.0, 0.0}, kOil);
  const Pipe coil({0.01, 5.0, 0.0, 0.12}, kOil);
  EXPECT_EQ(coil.inertance(), straight.inertance());
  const double q = 2e-6;  // Re ≈ 13, De ≈ 3.7
  ASSERT_LT(coil.reynolds(q) * std::sqrt(0.01 / 0.12), 11.6);
  EXPECT_DOUBLE_EQ(coil.pressure_drop(q), straight.pressure_drop(q));
}

TEST(Pipe, LaminarCoilFrictionFollowsWhitesCorrelation) {
  const double d = 0.01, D = 0.12;
  const Pipe straight({d, 5.0, 0.0}, kOil);
  const Pipe coil({d, 5.0, 0.0, D}, kOil);
  const double q = 1e-4;  // Re ≈ 640, De ≈ 184
  const double re = coil.reynolds(q), de = re * std::sqrt(d / D);
  ASSERT_LT(re, 2000.0);
  const double white = 1.0 / (1.0 - std::pow(1.0 - std::pow(11.6 / de, 0.45), 1.0 / 0.45));
  EXPECT_NEAR(coil.pressure_drop(q) / straight.pressure_drop(q), white, 1e-12 * white);
  EXPECT_GT(white, 1.5);  // the coil matters at this flow
}

TEST(Pipe, TurbulentCoilFrictionFollowsItosPowerLaw) {
  const double d = 0.01, D = 0.05;
  const Pipe straight({d, 5.0, 0.0}, kOil);
  const Pipe coil({d, 5.0, 0.0, D}, kOil);
  const double q = 4e-3;  // Re ≈ 25 500, above the coil's transition (13 400 to 15 400)
  const double re = coil.reynolds(q);
  ASSERT_GT(re, 2100.0 * (1.0 + 12.0 * std::sqrt(d / D)) + 2000.0);
  const double ito = std::pow(re * (d / D) * (d / D), 0.05);
  EXPECT_NEAR(coil.pressure_drop(q) / straight.pressure_drop(q), ito, 1e-12 * ito);
}

TEST(Pipe, CoilPressureDropDerivativeMatchesDifferences) {
  const Pipe coil({0.01, 5.0, 0.0, 0.06}, kOil);
  // The coil stays laminar to Re_c = 2100 (1 + 12 √(1/6)) ≈ 12 390 and blends to ≈ 14 390.
  const double re_c = 2100.0 * (1.0 + 12.0 * std::sqrt(0.01 / 0.06));
  const double per_re = 1.0 / coil.reynolds(1.0);  // Q for Re = 1
  // Dean onset, laminar (also above the straight pipe's 2000–4000), the blend (its start,
  // middle and end), turbulent, reversed flow in the blend.
  for (double re : {13.0, 40.0, 640.0, 3000.0, 9000.0, re_c + 50.0, re_c + 1000.0, re_c + 1950.0,
                    re_c + 4000.0, -(re_c + 700.0)}) {
    const double x = re * per_re;
    const double h = 1e-7 * std::abs(x);
    const double fd = (coil.pressure_drop(x + h) - coil.pressure_drop(x - h)) / (2 * h);
    EXPECT_NEAR(coil.pressure_drop_derivative(x), fd, 1e-5 * std::abs(fd)) << "Re " << re;
  }
}

TEST(Pipe, ACoilStaysLaminarAboveTheStraightPipesTransition) {
  const double d = 0.01, D = 0.06;
  const Pipe coil({d, 5.0, 0.0, D}, kOil);
  const Pipe straight({d, 5.0, 0.0}, kOil);
  const double q = 6000.0 / coil.reynolds(1.0);  // Re 6000: turbulent straight, laminar coiled
  const double de = 6000.0 * std::sqrt(d / D);
  const double white = 1.0 / (1.0 - std::pow(1.0 - std::pow(11.6 / de, 0.45), 1.0 / 0.45));
  EXPECT_NEAR(coil.pressure_drop(q), white * straight.laminar_resistance() * q,
              1e-12 * coil.pressure_drop(q));
  // Friction never falls with flow, through the coil's blend and beyond.
  double last = 0.0;
  for (double re = 100.0; re < 40000.0; re *= 1.05) {
    const double dp = coil.pressure_drop(re / coil.reynolds(1.0));
    EXPECT_GT(dp, last) << "Re " << re;
    last = dp;
  }
}

TEST(Pipe, CoilSizeIsTurnsTimesPitch) {
  const Pipe coil({0.01, 30.0, 0.0, 0.12}, kOil);
  const double turns = 30.0 / (std::numbers::pi * 0.12);
  EXPECT_NEAR(coil.coil_length(), turns * (0.01 + 2 * Pipe::kCoilWallThickness), 1e-12);
  EXPECT_NEAR(coil.coil_outer_diameter(), 0.12 + 0.01 + 2 * Pipe::kCoilWallThickness, 1e-15);
  const Pipe straight({0.01, 30.0, 0.0}, kOil);
  EXPECT_EQ(straight.coil_length(), 30.0);
}

TEST(Pipe, CoilTighterThanThreeBoresIsAnErrorNamingTheParameter) {
  try {
    const Pipe coil({0.02, 1.0, 0.0, 0.05}, kOil, "I");
    FAIL() << "accepted a 50 mm coil of a 20 mm bore";
  } catch (const runtime::ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("I.coil_diameter"), std::string::npos) << what;
    EXPECT_NE(what.find("0.05"), std::string::npos) << what;
    EXPECT_NE(what.find("0 for a straight pipe"), std::string::npos) << what;
  }
}

TEST(FluidVolumeLaw, WithoutAirItIsTheLinearDensityLaw) {
  const double beta = 1.2e9, V = 2e-5;
  const FluidVolumeLaw law(beta, 0.0, 2e6);
  for (double dp : {-1.5e6, 0.0, 3e6}) {
    EXPECT_DOUBLE_EQ(law.reference_volume(V, dp), V * (1 + dp / beta));
    EXPECT_DOUBLE_EQ(law.pressure_rate(V, 1e-4, dp, 3e-4),
                     beta / V * (3e-4 - (1 + dp / beta) * 1e-4));
    EXPECT_DOUBLE_EQ(law.elastic_energy(V, dp), V * dp * dp / (2 * beta));
  }
}

TEST(FluidVolumeLaw, DensityRatioDerivativeMatchesDifferences) {
  const FluidVolumeLaw law(1.2e9, 0.005, 2e6);
  for (double dp : {-1.99e6, -1.9e6, -1e6, 0.0, 4e6}) {
    const double h = 1e-6 * (2e6 + dp);
    const double fd = (law.density_ratio(dp + h) - law.density_ratio(dp - h)) / (2 * h);
    EXPECT_NEAR(law.density_ratio_derivative(dp), fd, 1e-6 * fd) << dp;
  }
  // At the static point: the liquid's 1/β plus the air's α p_atm/p0² (φ(0) ≈ 1).
  const double expected = 1.0 / 1.2e9 + 0.005 * 101325.0 / (2e6 * 2e6);
  EXPECT_NEAR(law.compressibility(), expected, 1e-3 * expected);
}

TEST(FluidVolumeLaw, PressureRateConservesTheReferenceVolume) {
  // dW/dt = V φ' dδp/dt + φ dV/dt must equal the inflow.
  const FluidVolumeLaw law(1.2e9, 0.005, 2e6);
  const double V = 3e-5, dV = -2e-4, inflow = 5e-5;
  for (double dp : {-1.95e6, -5e5, 1e6}) {
    const double rate = law.pressure_rate(V, dV, dp, inflow);
    const double dW = V * law.density_ratio_derivative(dp) * rate + law.density_ratio(dp) * dV;
    EXPECT_NEAR(dW, inflow, 1e-12) << dp;
  }
}

TEST(FluidVolumeLaw, ElasticEnergyIsTheIntegralOfPressureOverTheVolumeTaken) {
  const FluidVolumeLaw law(1.2e9, 0.005, 2e6);
  const double V = 2e-5;
  for (double dp : {-1.9e6, -1e6, 2e6}) {
    // Trapezoid rule on 20000 intervals as the reference.
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double x = dp * i / n;
      sum += (i == 0 || i == n ? 0.5 : 1.0) * x * law.density_ratio_derivative(x);
    }
    const double reference = V * sum * dp / n;
    EXPECT_NEAR(law.elastic_energy(V, dp), reference, 1e-6 * reference) << dp;
  }
}

TEST(FluidVolumeLaw, AirMakesTheOilSoftNearZeroAbsolutePressure) {
  const FluidVolumeLaw law(1.2e9, 0.005, 2e6);
  const double at_static = law.compressibility();
  // At 10 kPa absolute the mixture is hundreds of times softer: a volume losing liquid
  // approaches zero absolute pressure instead of passing through it.
  EXPECT_GT(law.density_ratio_derivative(1e4 - 2e6), 300.0 * at_static);
  EXPECT_TRUE(std::isnan(law.density_ratio(-2e6)));  // p = 0: outside the model
  EXPECT_TRUE(std::isnan(law.pressure_rate(1e-5, 0.0, -2.1e6, 0.0)));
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
