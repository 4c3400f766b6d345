#include "runtime/numerics/sensitivity_discretisation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "runtime/errors.h"

namespace hisnet::runtime {

namespace {

Eigen::MatrixXd columns_of(const Eigen::MatrixXd& B, const std::vector<Eigen::Index>& columns) {
  if (columns.empty()) return B;
  Eigen::MatrixXd out(B.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const Eigen::Index col = columns[j];
    if (col < 0 || col >= B.cols()) throw ModelError("discretise: input column out of range");
    out.col(static_cast<Eigen::Index>(j)) = B.col(col);
  }
  return out;
}

// A power of two s with |s dA| <= ~|A| and |s dB| <= ~|B| (1 when the nominal block is zero).
double derivative_scale(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& dA, const Eigen::MatrixXd& dB) {
  double ratio = HUGE_VAL;
  const double nA = A.lpNorm<Eigen::Infinity>(), ndA = dA.lpNorm<Eigen::Infinity>();
  const double nB = B.lpNorm<Eigen::Infinity>(), ndB = dB.lpNorm<Eigen::Infinity>();
  if (ndA > 0.0 && nA > 0.0) ratio = std::min(ratio, nA / ndA);
  if (ndB > 0.0 && nB > 0.0) ratio = std::min(ratio, nB / ndB);
  return std::isfinite(ratio) ? std::exp2(std::round(std::log2(ratio))) : 1.0;
}

}  // namespace

SensitivityDiscretisation discretise_with_sensitivities(
    const StateSpace& ss, const std::vector<StateSpaceDerivative>& derivatives, double step,
    HoldOrder hold, const std::vector<Eigen::Index>& input_columns, SensitivityBlocks blocks) {
  validate_state_space_derivatives(ss, derivatives);
  const Eigen::Index n = ss.num_states();
  const Eigen::MatrixXd B = columns_of(ss.B, input_columns);
  const Eigen::Index m = B.cols();
  const int p = hold_coefficient_count(hold);
  const std::size_t np = derivatives.size();

  SensitivityDiscretisation out;
  out.nominal = discretise(ss.A, B, step, hold);
  out.dPhi.assign(np, Eigen::MatrixXd::Zero(n, n));
  out.dGamma.assign(
      np, std::vector<Eigen::MatrixXd>(static_cast<std::size_t>(p), Eigen::MatrixXd::Zero(n, m)));
  std::vector<std::size_t> moving;  // parameters that move the state (dA or dB nonzero)
  std::vector<double> scale(np, 1.0);
  std::vector<Eigen::MatrixXd> dB(np);
  for (std::size_t i = 0; i < np; ++i) {
    dB[i] = columns_of(derivatives[i].B, input_columns);
    if (derivatives[i].A.isZero(0.0) && dB[i].isZero(0.0)) continue;
    moving.push_back(i);
    scale[i] = derivative_scale(ss.A, B, derivatives[i].A, dB[i]);
  }
  // Reads block `r` (0-based among the state blocks) of a discretisation of an augmented system.
  auto take = [&](const Discretisation& aug, Eigen::Index r, std::size_t i) {
    const double s = 1.0 / scale[i];
    out.dPhi[i] = s * aug.Phi.block(r * n, 0, n, n);
    for (int j = 0; j < p; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      out.dGamma[i][jj] = s * aug.Gamma[jj].middleRows(r * n, n);
    }
  };
  if (blocks == SensitivityBlocks::kPerParameter) {
    Eigen::MatrixXd Aaug = Eigen::MatrixXd::Zero(2 * n, 2 * n), Baug(2 * n, m);
    Aaug.topLeftCorner(n, n) = ss.A;
    Aaug.bottomRightCorner(n, n) = ss.A;
    Baug.topRows(n) = B;
    for (const std::size_t i : moving) {
      Aaug.bottomLeftCorner(n, n) = scale[i] * derivatives[i].A;
      Baug.bottomRows(n) = scale[i] * dB[i];
      take(discretise(Aaug, Baug, step, hold), 1, i);
    }
  } else if (!moving.empty()) {
    const auto blocks_count = static_cast<Eigen::Index>(moving.size()) + 1;
    Eigen::MatrixXd Abig = Eigen::MatrixXd::Zero(blocks_count * n, blocks_count * n);
    Eigen::MatrixXd Bbig(blocks_count * n, m);
    Abig.topLeftCorner(n, n) = ss.A;
    Bbig.topRows(n) = B;
    for (Eigen::Index r = 1; r < blocks_count; ++r) {
      const std::size_t i = moving[static_cast<std::size_t>(r - 1)];
      Abig.block(r * n, 0, n, n) = scale[i] * derivatives[i].A;
      Abig.block(r * n, r * n, n, n) = ss.A;
      Bbig.middleRows(r * n, n) = scale[i] * dB[i];
    }
    const Discretisation big = discretise(Abig, Bbig, step, hold);
    for (Eigen::Index r = 1; r < blocks_count; ++r) {
      take(big, r, moving[static_cast<std::size_t>(r - 1)]);
    }
  }
  return out;
}

}  // namespace hisnet::runtime
