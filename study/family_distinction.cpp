// Support and dimension of a network's branch operator (family_distinction.h).
#include "study/family_distinction.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/SVD>

#include "study/design_options.h"

namespace hisnet::study {
namespace {

constexpr int kPoints = 3;            // random points; a coefficient nonzero at any is nonzero
constexpr double kKeptGap = 1e-4;     // sigma_r / sigma_1 above this: a real direction
constexpr double kDroppedGap = 1e-8;  // sigma_{r+1} / sigma_1 below this: rounding

// [P; Q] padded to fixed lengths (trailing zero coefficients are trimmed by the model).
Eigen::VectorXd coefficients(const runtime::NetworkModel& m, const std::vector<double>& v,
                             std::size_t np, std::size_t nq) {
  const runtime::BranchOperator g = m.branch(v);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(np + nq));
  for (std::size_t i = 0; i < g.P.size() && i < np; ++i) c(static_cast<Eigen::Index>(i)) = g.P[i];
  for (std::size_t i = 0; i < g.Q.size() && i < nq; ++i) {
    c(static_cast<Eigen::Index>(np + i)) = g.Q[i];
  }
  return c;
}

// Rank of [d c_i / d log v_j / c_i | 1] minus one (the common scale of P and Q), by
// Richardson-extrapolated central differences over the nonzero coefficients; -1 when unclear.
int dimension_at(const runtime::NetworkModel& m, const std::vector<double>& v, std::size_t np,
                 std::size_t nq, const std::vector<Eigen::Index>& nonzero) {
  const Eigen::VectorXd c0 = coefficients(m, v, np, nq);
  const auto n = static_cast<Eigen::Index>(v.size());
  Eigen::MatrixXd J(static_cast<Eigen::Index>(nonzero.size()), n + 1);
  auto shifted = [&](Eigen::Index j, double h) {
    std::vector<double> w = v;
    w[static_cast<std::size_t>(j)] *= std::exp(h);
    return coefficients(m, w, np, nq);
  };
  const double h = 1e-3;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd d1 = (shifted(j, h) - shifted(j, -h)) / (2 * h);
    const Eigen::VectorXd d2 = (shifted(j, 2 * h) - shifted(j, -2 * h)) / (4 * h);
    const Eigen::VectorXd d = (4.0 * d1 - d2) / 3.0;
    for (std::size_t r = 0; r < nonzero.size(); ++r) {
      J(static_cast<Eigen::Index>(r), j) = d(nonzero[r]) / c0(nonzero[r]);
    }
  }
  J.col(n).setOnes();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  int rank = 0;
  while (rank < s.size() && s(rank) > kKeptGap * s(0)) ++rank;
  if (rank < s.size() && s(rank) > kDroppedGap * s(0)) return -1;
  return rank - 1;
}

}  // namespace

BranchStructure branch_structure(const runtime::NetworkModel& model, std::uint64_t seed) {
  const DesignBounds bounds;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> spread(-1.0, 1.0);
  std::vector<std::vector<double>> points;
  for (int k = 0; k < kPoints; ++k) {
    std::vector<double> v;
    for (const auto& p : model.parameters()) {
      const ValueBounds b = bounds.for_parameter(p);
      v.push_back(std::sqrt(b.lower * b.upper) * std::exp(spread(rng)));
    }
    points.push_back(std::move(v));
  }
  std::size_t np = 0, nq = 0;
  for (const auto& v : points) {
    const runtime::BranchOperator g = model.branch(v);
    np = std::max(np, g.P.size());
    nq = std::max(nq, g.Q.size());
  }
  BranchStructure s;
  std::vector<char> nonzero(np + nq, 0);
  for (const auto& v : points) {
    const Eigen::VectorXd c = coefficients(model, v, np, nq);
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      if (c(i) != 0.0) nonzero[static_cast<std::size_t>(i)] = 1;
    }
  }
  std::vector<Eigen::Index> rows;
  for (std::size_t i = 0; i < nonzero.size(); ++i) {
    if (!nonzero[i]) continue;
    rows.push_back(static_cast<Eigen::Index>(i));
    if (i < np) {
      s.support_P.push_back(static_cast<int>(i));
    } else {
      s.support_Q.push_back(static_cast<int>(i - np));
    }
  }
  // The rank is generic: the largest seen (a random point on a lower-rank set is improbable);
  // unclear when any point's gap is unclear.
  for (const auto& v : points) {
    const int d = dimension_at(model, v, np, nq, rows);
    if (d < 0) {
      s.dimension = -1;
      break;
    }
    s.dimension = std::max(s.dimension, d);
  }
  return s;
}

const char* to_string(FamilyDistinction d) {
  switch (d) {
    case FamilyDistinction::kDifferentSupport:
      return "different support";
    case FamilyDistinction::kDifferentDimension:
      return "different dimension";
    case FamilyDistinction::kUndecided:
      return "undecided";
  }
  return "?";
}

FamilyDistinction distinguish(const BranchStructure& a, const BranchStructure& b) {
  if (a.support_P != b.support_P || a.support_Q != b.support_Q) {
    return FamilyDistinction::kDifferentSupport;
  }
  if (a.dimension >= 0 && b.dimension >= 0 && a.dimension != b.dimension) {
    return FamilyDistinction::kDifferentDimension;
  }
  return FamilyDistinction::kUndecided;
}

FamilySeparation separate_families(const std::vector<const runtime::NetworkModel*>& models,
                                   const std::vector<std::string>& ids) {
  FamilySeparation out;
  out.families = ids;
  std::vector<BranchStructure> s;
  for (const auto* m : models) s.push_back(branch_structure(*m));
  for (std::size_t a = 0; a < s.size(); ++a) {
    for (std::size_t b = a + 1; b < s.size(); ++b) {
      switch (distinguish(s[a], s[b])) {
        case FamilyDistinction::kDifferentSupport:
          ++out.different_support;
          break;
        case FamilyDistinction::kDifferentDimension:
          ++out.different_dimension;
          break;
        case FamilyDistinction::kUndecided:
          out.undecided.emplace_back(ids[a], ids[b]);
          break;
      }
    }
  }
  return out;
}

}  // namespace hisnet::study
