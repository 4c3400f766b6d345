#pragma once
/// \file
/// The log-spaced frequency grid of a Bode diagram: `tf --bode FMIN:FMAX:N` and the Python
/// module's Model.bode(fmin, fmax, n) check it by the same rules.

#include <string>
#include <vector>

namespace hisnet::cli {

struct BodeGrid {
  double fmin = 0.0, fmax = 0.0;  ///< Hz
  int n = 0;

  /// Parses "FMIN:FMAX:N" (e.g. 0.1:100:200) and checks it; ValueError "--bode TEXT: ...".
  static BodeGrid parse(const std::string& text);
  /// Checks 0 < fmin < fmax inside [1e-15, 1e18] Hz and N in [2, 100000]; ValueError
  /// "<what>: ..." (what: "--bode 0:1:5" or "bode(0, 1, 5)").
  void validate(const std::string& what) const;
  /// The n frequencies (Hz), log-spaced from fmin to fmax.
  std::vector<double> frequencies() const;
};

}  // namespace hisnet::cli
