#include "runtime/vehicle/full_car_model.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include "generated/full_car_state_space.h"
#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/branch_realisation.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "runtime/vehicle/half_car_layout.h"
#include "runtime/vehicle/port_geometry.h"

namespace hisnet::runtime {
namespace {

namespace gen = hisnet::generated::full_car_state_space;

constexpr int kDof = 7;
constexpr int kStates = 2 * kDof;
constexpr int kInputs = 6;
constexpr int kOutputs = 16;

template <int R, int C>
using RowMajor = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

template <std::size_t N>
constexpr int index_of(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// Where each block sits in a generated evaluator's outputs, found from its names at compile
// time (a change of the generator's layout fails to compile, never shifts a block silently).
struct Layout {
  int pipelines, inputs, outputs;
  int A, B, C, D, D1, xi, coupling, output;
  void (*with_inertance)(const double*, double*) noexcept;
  void (*without_inertance)(const double*, double*) noexcept;
};

template <class Names>
constexpr Layout layout_of(int pipelines, void (*with)(const double*, double*) noexcept,
                           void (*without)(const double*, double*) noexcept) {
  return {pipelines,
          static_cast<int>(Names::kInputNames.size()),
          static_cast<int>(Names::kOutputNames.size()),
          index_of(Names::kOutputNames, "A[0][0]"),
          index_of(Names::kOutputNames, "B[0][0]"),
          index_of(Names::kOutputNames, "C[0][0]"),
          index_of(Names::kOutputNames, "D[0][0]"),
          index_of(Names::kOutputNames, "D1[0][0]"),
          index_of(Names::kOutputNames, "xi[0][0]"),
          index_of(Names::kOutputNames, "coupling[0][0]"),
          index_of(Names::kOutputNames, "output[0][0]"),
          with,
          without};
}

struct CrossAxleNames {
  static constexpr auto& kInputNames = gen::cross_axle::kInputNames;
  static constexpr auto& kOutputNames = gen::cross_axle::kOutputNames;
};
struct PerAxleNames {
  static constexpr auto& kInputNames = gen::per_axle::kInputNames;
  static constexpr auto& kOutputNames = gen::per_axle::kOutputNames;
};

constexpr Layout kCross =
    layout_of<CrossAxleNames>(2, hisnet_full_car_state_space_cross_axle,
                              hisnet_full_car_state_space_cross_axle_without_inertance);
constexpr Layout kPer =
    layout_of<PerAxleNames>(4, hisnet_full_car_state_space_per_axle,
                            hisnet_full_car_state_space_per_axle_without_inertance);

static_assert(kCross.A == 0 && kCross.B == 196 && kCross.C == 280 && kCross.D == 504 &&
                  kCross.D1 == 600 && kCross.xi == 696 && kCross.coupling == 710 &&
                  kCross.output == 724 && kCross.outputs == 756 && kCross.inputs == 25,
              "the generated cross-axle layout changed: check every block's shape");
static_assert(kPer.xi == 696 && kPer.coupling == 724 && kPer.output == 752 && kPer.outputs == 816 &&
                  kPer.inputs == 31,
              "the generated per-axle layout changed: check every block's shape");
static_assert(gen::cross_axle::kOutputNames[kCross.xi + 7] == "xi[1][0]" &&
              gen::per_axle::kOutputNames[kPer.output + 16] == "output[1][0]" &&
              gen::cross_axle::kInputNames[19] == "A_g0" &&
              gen::per_axle::kInputNames[30] == "D_g2" &&
              gen::cross_axle_without_inertance::kOutputNames == gen::cross_axle::kOutputNames &&
              gen::per_axle_without_inertance::kOutputNames == gen::per_axle::kOutputNames);

void check_valve(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw ParameterError(
        name, format_number(value) + " is out of range [0, inf) (Pa s/m^3: a valve's resistance)");
  }
}

}  // namespace

int star_pipeline_count(FullCarStarLayout layout) {
  return layout == FullCarStarLayout::kCrossAxle ? 2 : 4;
}

StateSpace full_car_state_space(const FullCarParameters& p, double R_u, double R_l,
                                FullCarStarLayout layout,
                                const std::vector<BranchOperator>& branches) {
  p.validate();
  check_valve("R_u", R_u);
  check_valve("R_l", R_l);
  const Layout& L = layout == FullCarStarLayout::kCrossAxle ? kCross : kPer;
  if (static_cast<int>(branches.size()) != L.pipelines) {
    throw ModelError("full car: " + std::to_string(branches.size()) + " branches for the " +
                     (layout == FullCarStarLayout::kCrossAxle ? "cross-axle" : "per-axle") +
                     " layout's " + std::to_string(L.pipelines) + " pipelines (one each)");
  }
  std::vector<BranchSplit> splits;
  for (std::size_t X = 0; X < branches.size(); ++X) {
    splits.push_back(split_branch(branches[X], "branch " + pipeline_label(X).substr(9)));
  }

  // Mechanical part in closed form (generated/full_car_state_space.cpp, docs/MODEL.md §3.10).
  std::vector<double> in{p.m_s,  p.I_x,          p.I_y,          p.a,   p.b,    p.l_f,  p.l_r,
                         p.m_uf, p.m_ur,         p.k_f,          p.k_r, p.k_tf, p.k_tr, p.c_tf,
                         p.c_tr, p.upper_area(), p.lower_area(), R_u,   R_l};
  bool inertance = false;
  for (const BranchSplit& s : splits) {
    in.insert(in.end(), {s.g0, s.g1, s.g2});
    inertance = inertance || s.g2 != 0.0;
  }
  bool negative = false;
  for (const BranchSplit& s : splits) negative = negative || s.g2 < 0.0;
  if (negative) {
    // An active branch (g2 < 0): the closed form's pivots need g2 >= 0 (docs/MODEL.md §3.10);
    // the numeric assembly inverts M by Cholesky and says when it is not positive definite.
    std::vector<FullCarPipeline> pipelines;
    for (std::size_t X = 0; X < branches.size(); ++X) {
      pipelines.push_back((layout == FullCarStarLayout::kCrossAxle
                               ? cross_axle_pipelines(R_u, R_l, branches[X])
                               : per_axle_pipelines(R_u, R_l, branches[X]))[X]);
    }
    return full_car_port_state_space(p, pipelines);
  }
  std::vector<double> mech(static_cast<std::size_t>(L.outputs));
  (inertance ? L.with_inertance : L.without_inertance)(in.data(), mech.data());
  for (const double x : mech) {
    if (!std::isfinite(x)) {
      throw ModelError(
          "full car: the closed-form state space is not finite at these parameters and "
          "branches (an overflow: check the branch coefficients' magnitudes)");
    }
  }

  // Branch remainders r/Q: minimal realisations; equal branches are realised once.
  std::vector<BranchRealisation> real(branches.size());
  Eigen::Index n = kStates;
  for (std::size_t X = 0; X < branches.size(); ++X) {
    const bool same = X > 0 && branches[X].P == branches[0].P && branches[X].Q == branches[0].Q;
    real[X] = same ? real[0] : realise_branch_remainder(splits[X]);
    n += real[X].A.rows();
  }

  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::MatrixXd::Zero(n, kInputs);
  ss.C = Eigen::MatrixXd::Zero(kOutputs, n);
  const double* m = mech.data();
  ss.A.topLeftCorner<kStates, kStates>() = Eigen::Map<const RowMajor<kStates, kStates>>(m + L.A);
  ss.B.topRows<kStates>() = Eigen::Map<const RowMajor<kStates, kInputs>>(m + L.B);
  ss.C.leftCols<kStates>() = Eigen::Map<const RowMajor<kOutputs, kStates>>(m + L.C);
  ss.D = Eigen::Map<const RowMajor<kOutputs, kInputs>>(m + L.D);
  ss.D1 = Eigen::Map<const RowMajor<kOutputs, kInputs>>(m + L.D1);
  Eigen::Index offset = kStates;
  for (std::size_t X = 0; X < branches.size(); ++X) {
    const Eigen::Index nb = real[X].A.rows();
    if (nb == 0) continue;
    const int k = static_cast<int>(X);
    const Eigen::Map<const Eigen::Matrix<double, kDof, 1>> xi(m + L.xi + kDof * k);
    const Eigen::Map<const Eigen::Matrix<double, kDof, 1>> coupling(m + L.coupling + kDof * k);
    const Eigen::Map<const Eigen::Matrix<double, kOutputs, 1>> output(m + L.output + kOutputs * k);
    const BranchRealisation& r = real[X];
    // eta = d eta~, d balancing the two coupling blocks of A (an exact power of two).
    const double d =
        half_car_layout::balancing_factor(coupling.norm() * r.C.norm(), r.B.norm() * xi.norm());
    ss.A.block(kDof, offset, kDof, nb).noalias() = (d * coupling) * r.C;
    ss.A.block(offset, 0, nb, kDof).noalias() = (r.B / d) * xi.transpose();
    ss.A.block(offset, offset, nb, nb) = r.A;
    ss.C.block(0, offset, kOutputs, nb).noalias() = (d * output) * r.C;
    offset += nb;
  }

  for (const auto name : full_car::kMechanicalStateNames) ss.state_names.emplace_back(name);
  for (std::size_t X = 0; X < branches.size(); ++X) {
    for (Eigen::Index i = 0; i < real[X].A.rows(); ++i) {
      ss.state_names.push_back("eta_" + pipeline_label(X).substr(9) + std::to_string(i + 1));
    }
  }
  ss.input_names.assign(full_car::kInputNames.begin(), full_car::kInputNames.end());
  ss.output_names.assign(full_car::kOutputNames.begin(), full_car::kOutputNames.end());
  validate_state_space(ss);
  return ss;
}

StateSpace full_car_state_space(const FullCarParameters& p, double R_u, double R_l,
                                FullCarStarLayout layout, const BranchOperator& G) {
  return full_car_state_space(
      p, R_u, R_l, layout,
      std::vector<BranchOperator>(static_cast<std::size_t>(star_pipeline_count(layout)), G));
}

}  // namespace hisnet::runtime
