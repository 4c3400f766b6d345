#include "runtime/numerics/metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runtime/errors.h"

namespace hisnet::runtime {
namespace {

std::size_t find(const std::vector<std::string>& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw ModelError("metrics: no output '" + std::string(name) + "'; outputs: " + list);
}

}  // namespace

double peak_abs(const Eigen::Ref<const Eigen::VectorXd>& y) {
  return y.size() == 0 ? 0.0 : y.cwiseAbs().maxCoeff();
}

double rms(const Eigen::Ref<const Eigen::VectorXd>& y) {
  return y.size() == 0 ? 0.0 : std::sqrt(y.squaredNorm() / static_cast<double>(y.size()));
}

double OutputMetrics::peak_of(std::string_view name) const { return peak_abs[find(names, name)]; }

double OutputMetrics::rms_of(std::string_view name) const { return rms[find(names, name)]; }

OutputMetrics output_metrics(const SimulationResult& result) {
  OutputMetrics m;
  m.names = result.output_names;
  const bool continuous =
      result.max.size() == result.outputs.cols() && result.min.size() == result.outputs.cols();
  for (Eigen::Index j = 0; j < result.outputs.cols(); ++j) {
    // The continuous-time peak when simulate() recorded it (docs/MODEL.md §5.4).
    m.peak_abs.push_back(continuous ? std::max(result.max(j), -result.min(j))
                                    : peak_abs(result.outputs.col(j)));
    m.rms.push_back(rms(result.outputs.col(j)));
  }
  return m;
}

}  // namespace hisnet::runtime
