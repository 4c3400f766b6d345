#include "runtime/vehicle/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/numerics/number_format.h"

namespace hisnet::runtime {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "(no ParameterError)";
}

TEST(Parameters, DefaultsMatchModelMdTables) {
  const auto p = VehicleParameters::defaults();
  EXPECT_EQ(p.m_s, 600.0);
  EXPECT_EQ(p.I_r, 250.0);
  EXPECT_EQ(p.k_L, 25000.0);
  EXPECT_EQ(p.k_tR, 200000.0);
  EXPECT_EQ(p.h_r, 0.45);
  EXPECT_EQ(p.R_a, 1.0e8);
  EXPECT_EQ(p.C_A, 3.7e-10);
  EXPECT_NO_THROW(p.validate());
}

TEST(Parameters, EverySpecNamesAStructFieldInFileOrder) {
  const auto names = VehicleParameters::names();
  ASSERT_EQ(names.size(), 19u);
  EXPECT_EQ(names.front(), "m_s");
  EXPECT_EQ(names.back(), "C_A");
  auto p = VehicleParameters::defaults();
  for (const auto& name : names) {
    const auto& spec = VehicleParameters::spec(name);
    EXPECT_EQ(p.get(name), spec.default_value) << name;
    const double value = 0.5 * (spec.min + spec.max);
    p.set(name, value);
    EXPECT_EQ(p.get(name), value) << name;
  }
}

TEST(Parameters, DefaultConstructedHoldsNanAndFailsValidation) {
  const VehicleParameters p;
  EXPECT_TRUE(std::isnan(p.m_s));
  EXPECT_THROW(p.validate(), ParameterError);
}

TEST(Parameters, JsonOverridesOnlyTheNamedEntries) {
  const auto p = VehicleParameters::from_json(
      nlohmann::json{{"k_L", 30000.0}, {"m_s", 650}, {"comment", "a note"}}, "user.json");
  EXPECT_EQ(p.k_L, 30000.0);
  EXPECT_EQ(p.m_s, 650.0);
  EXPECT_EQ(p.k_R, 25000.0);
  EXPECT_EQ(p.C_A, 3.7e-10);
}

TEST(Parameters, UnknownNameErrorListsAllowedNames) {
  const std::string msg = error_of([] {
    VehicleParameters::from_json(nlohmann::json{{"k_X", 1.0}}, "user.json");
  });
  EXPECT_NE(msg.find("user.json: unknown parameter 'k_X'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed: m_s, I_r, m_uL"), std::string::npos) << msg;
  EXPECT_NE(msg.find("C_A"), std::string::npos) << msg;
}

TEST(Parameters, OutOfRangeErrorNamesValueRangeAndUnit) {
  const std::string msg = error_of([] {
    VehicleParameters::from_json(nlohmann::json{{"k_L", -5}}, "user.json");
  });
  EXPECT_EQ(msg, "user.json: parameter k_L = -5 is out of range [0, 1e8] (N/m)");
  auto p = VehicleParameters::defaults();
  EXPECT_EQ(error_of([&] { p.set("C_A", 1e-3); }),
            "parameter C_A = 0.001 is out of range [1e-14, 1e-6] (m^3/Pa)");
}

TEST(Parameters, NonFiniteValueIsRejected) {
  auto p = VehicleParameters::defaults();
  const std::string msg = error_of([&] { p.set("m_s", std::numeric_limits<double>::quiet_NaN()); });
  EXPECT_NE(msg.find("parameter m_s = nan is not a finite number"), std::string::npos) << msg;
  EXPECT_EQ(p.m_s, 600.0);  // unchanged
}

TEST(Parameters, NonNumericJsonValueIsRejected) {
  const std::string msg = error_of([] {
    VehicleParameters::from_json(nlohmann::json{{"k_L", "stiff"}}, "car.json");
  });
  EXPECT_EQ(msg, "car.json: parameter k_L must be a number, got string");
  EXPECT_NE(error_of([] {
              VehicleParameters::from_json(nlohmann::json::array(), "x");
            }).find("expected a JSON object"),
            std::string::npos);
}

TEST(Parameters, RodNotThinnerThanBoreIsRejected) {
  const std::string msg = error_of([] {
    VehicleParameters::from_json(nlohmann::json{{"D_b", 0.03}, {"D_r", 0.03}}, "his.json");
  });
  EXPECT_NE(msg.find("his.json: parameter D_r = 0.03 must be below D_b = 0.03"), std::string::npos)
      << msg;
}

TEST(Parameters, ChamberAreasFollowBoreAndRod) {
  const auto p = VehicleParameters::defaults();
  EXPECT_NEAR(p.lower_area(), 1.9635e-3, 1e-7);  // docs/MODEL.md §6.2
  EXPECT_NEAR(p.upper_area(), 1.6493e-3, 1e-7);
  EXPECT_DOUBLE_EQ(p.lower_area() - p.upper_area(), std::numbers::pi * p.D_r * p.D_r / 4.0);
}

TEST(Parameters, UnitAndDescriptionLookup) {
  EXPECT_EQ(VehicleParameters::unit("R_u"), "Pa s/m^3");
  EXPECT_NE(VehicleParameters::description("h_r").find("roll axis"), std::string::npos);
  EXPECT_THROW(VehicleParameters::unit("nope"), ParameterError);
  EXPECT_THROW(VehicleParameters::defaults().get("nope"), ParameterError);
}

TEST(Parameters, JsonRoundTripPreservesValues) {
  auto p = VehicleParameters::defaults();
  p.set("R_u", 3.3e8);
  const auto q = VehicleParameters::from_json(p.to_json(), "roundtrip");
  for (const auto& name : VehicleParameters::names()) EXPECT_EQ(q.get(name), p.get(name)) << name;
}

TEST(NumberFormat, ShortestRoundTripWithCompactExponent) {
  EXPECT_EQ(format_number(-5.0), "-5");
  EXPECT_EQ(format_number(1e8), "1e8");
  EXPECT_EQ(format_number(3.7e-10), "3.7e-10");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.5e8), "2.5e8");
  EXPECT_EQ(format_number(100.0), "100");
  EXPECT_EQ(format_number(25000.0), "25000");
  EXPECT_EQ(format_number(1e6), "1e6");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace hisnet::runtime
