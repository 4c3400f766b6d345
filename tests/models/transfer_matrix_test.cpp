// TransferMatrix frequency responses over a grid and the log-spaced grid helper
// (runtime/models/transfer_matrix.h): grid endpoints and spacing, agreement with evaluate() at
// each point, and every rejected grid naming the parameter, its value and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/models/network_model.h"
#include "runtime/models/transfer_matrix.h"

namespace hisnet {
namespace {

using runtime::log_frequency_grid;
using runtime::OptionError;

TEST(LogFrequencyGrid, EndpointsAndConstantRatio) {
  const std::vector<double> f = log_frequency_grid(0.1, 100.0, 31);
  ASSERT_EQ(f.size(), 31u);
  EXPECT_EQ(f.front(), 0.1);  // exact: (fmax/fmin)^0 = 1
  EXPECT_NEAR(f.back(), 100.0, 4 * std::numeric_limits<double>::epsilon() * 100.0);
  const double step = std::pow(1000.0, 1.0 / 30.0);  // three decades in 30 steps
  for (size_t k = 1; k < f.size(); ++k) {
    EXPECT_GT(f[k], f[k - 1]) << k;
    EXPECT_NEAR(f[k] / f[k - 1], step, 1e-13) << k;
  }
}

TEST(LogFrequencyGrid, DecadesAndTheSmallestGrid) {
  const std::vector<double> decades = log_frequency_grid(1.0, 1000.0, 4);
  ASSERT_EQ(decades.size(), 4u);
  for (size_t k = 0; k < decades.size(); ++k) {
    EXPECT_NEAR(decades[k], std::pow(10.0, static_cast<double>(k)), 1e-13 * decades[k]) << k;
  }
  const std::vector<double> two = log_frequency_grid(0.5, 20.0, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], 0.5);
  EXPECT_NEAR(two[1], 20.0, 1e-14 * 20.0);
}

// The formula `hisnet tf --bode` has always used, so its output stays byte-identical.
TEST(LogFrequencyGrid, IsTheBodeFormulaBitForBit) {
  const double fmin = 0.5, fmax = 20.0;
  const int n = 50;
  const std::vector<double> f = log_frequency_grid(fmin, fmax, n);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(f[static_cast<size_t>(k)], fmin * std::pow(fmax / fmin, k / double(n - 1))) << k;
  }
}

void expect_option_error(const std::function<void()>& call,
                         const std::vector<std::string>& fragments) {
  try {
    call();
    ADD_FAILURE() << "no OptionError; expected one mentioning '" << fragments.front() << "'";
  } catch (const OptionError& e) {
    const std::string what = e.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(what.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << what;
    }
  }
}

TEST(LogFrequencyGridErrors, FminNotPositive) {
  expect_option_error([] { log_frequency_grid(0.0, 10.0, 5); },
                      {"fmin_hz = 0 is out of range (0, inf) (Hz)"});
  expect_option_error([] { log_frequency_grid(-1.0, 10.0, 5); },
                      {"fmin_hz = -1 is out of range (0, inf) (Hz)"});
}

TEST(LogFrequencyGridErrors, FmaxNotAboveFmin) {
  expect_option_error([] { log_frequency_grid(2.0, 2.0, 5); },
                      {"fmax_hz = 2 is out of range (2, inf) (Hz)"});
  expect_option_error([] { log_frequency_grid(2.0, 0.5, 5); },
                      {"fmax_hz = 0.5 is out of range (2, inf) (Hz)"});
}

TEST(LogFrequencyGridErrors, NonFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_option_error([&] { log_frequency_grid(nan, 10.0, 5); },
                      {"fmin_hz = nan is not a finite number; allowed range (0, inf) (Hz)"});
  expect_option_error([&] { log_frequency_grid(inf, 10.0, 5); }, {"fmin_hz = inf", "(0, inf)"});
  expect_option_error([&] { log_frequency_grid(1.0, nan, 5); },
                      {"fmax_hz = nan is not a finite number; allowed range (1, inf) (Hz)"});
  expect_option_error([&] { log_frequency_grid(1.0, inf, 5); }, {"fmax_hz = inf", "(1, inf)"});
  // Both finite but the ratio overflows (a subnormal fmin).
  expect_option_error([] { log_frequency_grid(1e-310, 1e10, 5); },
                      {"fmax_hz / fmin_hz", "overflows"});
}

TEST(LogFrequencyGridErrors, TooFewPoints) {
  expect_option_error([] { log_frequency_grid(1.0, 10.0, 1); },
                      {"n = 1 is out of range [2, inf) (points)"});
  expect_option_error([] { log_frequency_grid(1.0, 10.0, 0); }, {"n = 0 is out of range [2, inf)"});
  expect_option_error([] { log_frequency_grid(1.0, 10.0, -3); },
                      {"n = -3 is out of range [2, inf)"});
}

runtime::TransferMatrix n17_transfer_matrix() {
  const auto model = runtime::NetworkModel::find_builtin("N17");
  const auto v = runtime::VehicleParameters::defaults();
  return model.transfer_matrix(v, model.bind(v, {{"R", 1e8}, {"I", 1e6}, {"C", 1e-10}}));
}

TEST(TransferMatrixFrequencyResponse, EqualsEvaluateAtEachPoint) {
  const runtime::TransferMatrix tm = n17_transfer_matrix();
  const std::vector<double> f = log_frequency_grid(0.05, 200.0, 41);  // |s| < 1 and > 1 both
  for (int out = 0; out < 9; ++out) {
    for (int in = 0; in < 3; ++in) {
      const std::vector<std::complex<double>> h = tm.frequency_response(out, in, f);
      ASSERT_EQ(h.size(), f.size());
      for (size_t k = 0; k < f.size(); ++k) {
        const std::complex<double> s(0.0, 2 * M_PI * f[k]);
        EXPECT_EQ(h[k], tm.evaluate(out, in, s)) << out << "/" << in << " at " << f[k] << " Hz";
        const std::complex<double> all = tm.evaluate(s)(out, in);
        EXPECT_LE(std::abs(h[k] - all), 1e-14 * std::abs(all)) << out << "/" << in;
      }
    }
  }
}

TEST(TransferMatrixFrequencyResponse, AnyFrequenciesInTheirOrder) {
  const runtime::TransferMatrix tm = n17_transfer_matrix();
  EXPECT_TRUE(tm.frequency_response(6, 1, {}).empty());
  const std::vector<double> f{10.0, 0.0, 1.5};  // not a log grid; 0 Hz is s = 0
  const auto h = tm.frequency_response(6, 1, f);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], tm.evaluate(6, 1, {0.0, 2 * M_PI * 10.0}));
  EXPECT_EQ(h[1], tm.evaluate(6, 1, 0.0));
  EXPECT_EQ(h[2], tm.evaluate(6, 1, {0.0, 2 * M_PI * 1.5}));
}

}  // namespace
}  // namespace hisnet
