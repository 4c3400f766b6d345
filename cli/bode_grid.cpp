#include "cli/bode_grid.h"

#include <cmath>

#include "cli/strict_numbers.h"
#include "network/errors.h"
#include "runtime/models/transfer_matrix.h"

namespace hisnet::cli {

namespace {

ValueError bad_grid(const std::string& what, const std::string& why) {
  return ValueError(what + ": " + why + "; expected FMIN:FMAX:N, e.g. 0.1:100:200");
}

}  // namespace

BodeGrid BodeGrid::parse(const std::string& text) {
  const std::string what = "--bode " + text;
  const auto a = text.find(':'), b = text.rfind(':');
  if (a == std::string::npos || a == b) throw bad_grid(what, "missing ':'");
  const auto fmin = parse_decimal(text.substr(0, a));
  const auto fmax = parse_decimal(text.substr(a + 1, b - a - 1));
  if (!fmin || !fmax) throw bad_grid(what, "FMIN and FMAX must be finite decimal numbers (Hz)");
  BodeGrid g{*fmin, *fmax, 2};
  g.validate(what);  // the frequencies first, then N
  const auto n = parse_signed(text.substr(b + 1));
  if (!n || *n < 2 || *n > 100000) {
    throw bad_grid(what, "N = '" + text.substr(b + 1) + "' must be an integer in [2, 100000]");
  }
  g.n = static_cast<int>(*n);
  return g;
}

void BodeGrid::validate(const std::string& what) const {
  if (!(fmin > 0) || !(fmax > fmin) || !std::isfinite(fmax)) {
    throw bad_grid(what, "need 0 < FMIN < FMAX (Hz)");
  }
  // Every pole the coupled element ranges allow (docs/MODEL.md §4.1) lies between
  // 1/(R_max C_max) = 1e-12 rad/s and R_max/I_min = 1e16 rad/s; two decades beyond, the response
  // is its static or high-frequency limit, and a frequency there is a typing slip.
  constexpr double lowest_hz = 1e-15, highest_hz = 1e18;
  if (fmin < lowest_hz || fmax > highest_hz) {
    throw bad_grid(what,
                   "frequencies must lie in [1e-15, 1e18] Hz, which brackets every pole the "
                   "element ranges of docs/MODEL.md 4.1 allow");
  }
  if (n < 2 || n > 100000) {
    throw bad_grid(what, "N = " + std::to_string(n) + " must be an integer in [2, 100000]");
  }
}

std::vector<double> BodeGrid::frequencies() const {
  return runtime::log_frequency_grid(fmin, fmax, n);
}

}  // namespace hisnet::cli
