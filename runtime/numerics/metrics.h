#pragma once
/// \file
/// Scalar summaries of simulated responses (docs/MODEL.md §5): peak |y| and RMS per output.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "runtime/numerics/simulator.h"

namespace hisnet::runtime {

/// max_k |y_k| (0 for an empty signal).
double peak_abs(const Eigen::Ref<const Eigen::VectorXd>& y);
/// sqrt(mean_k y_k^2) (0 for an empty signal).
double rms(const Eigen::Ref<const Eigen::VectorXd>& y);

/// Peak and RMS of every output of a simulation: the peak of the continuous-time response
/// (SimulationResult::max/min, docs/MODEL.md §5.4) when recorded, else of the samples; the RMS
/// over all samples.
struct OutputMetrics {
  std::vector<std::string> names;
  std::vector<double> peak_abs;
  std::vector<double> rms;

  /// Throws ModelError listing the names when absent.
  double peak_of(std::string_view name) const;
  double rms_of(std::string_view name) const;
};
OutputMetrics output_metrics(const SimulationResult& result);

/// Which norm of the bump's F_R history is the cost J (docs/MODEL.md §5.1).
enum class CostNorm { kPeak, kRms };

}  // namespace hisnet::runtime
