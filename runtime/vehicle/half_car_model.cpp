#include "runtime/vehicle/half_car_model.h"

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "generated/half_car_state_space.h"
#include "runtime/errors.h"
#include "runtime/numerics/number_format.h"
#include "runtime/vehicle/branch_realisation.h"
#include "runtime/vehicle/half_car_layout.h"
#include "runtime/vehicle/his_geometry.h"

namespace hisnet::runtime {
namespace {

using namespace half_car_layout;  // NOLINT: the generated layout's offsets

template <int R, int C>
using RowMajor = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

// The mass matrix M0 + sum g2 u u^T is positive definite whenever both g2 >= 0 (passive
// networks); a negative g2 is checked explicitly, with the message of a failed Cholesky.
void check_mass_matrix(const VehicleParameters& p, const BranchSplit splits[2],
                       const double* mech) {
  if (splits[0].g2 >= 0.0 && splits[1].g2 >= 0.0) return;
  Eigen::Matrix4d M = Eigen::Vector4d(p.m_s, p.I_r, p.m_uL, p.m_uR).asDiagonal();
  for (int X = 0; X < 2; ++X) {
    const Eigen::Map<const Eigen::Vector4d> u(mech + kOffXi + 4 * X);
    M += splits[X].g2 * u * u.transpose();
  }
  if (Eigen::LLT<Eigen::Matrix4d>(M).info() != Eigen::Success) {
    throw ModelError("half-car: the s^2 terms of the branch operators (g2_A = " +
                     format_number(splits[0].g2) + ", g2_B = " + format_number(splits[1].g2) +
                     " Pa s^2/m^3) make the mass matrix not positive definite");
  }
}

// "eta_A1".."eta_A16" and "eta_B1".., built once.
const std::string& branch_state_name(int pipeline, Eigen::Index k) {
  static const auto names = [] {
    std::array<std::array<std::string, kMaxBranchOrder>, 2> out;
    for (int X = 0; X < 2; ++X) {
      for (int i = 0; i < kMaxBranchOrder; ++i) {
        out[static_cast<size_t>(X)][static_cast<size_t>(i)] =
            std::string(X == 0 ? "eta_A" : "eta_B") + std::to_string(i + 1);
      }
    }
    return out;
  }();
  return names[static_cast<size_t>(pipeline)][static_cast<size_t>(k)];
}

// Names are rebuilt only when the layout changes (no allocation otherwise).
void set_names(StateSpace& ss, Eigen::Index nb_A, Eigen::Index nb_B) {
  const auto n = static_cast<std::size_t>(8 + nb_A + nb_B);
  bool same =
      ss.state_names.size() == n && ss.input_names.size() == 3 && ss.output_names.size() == 9;
  // Branch state names encode the split between the pipelines: eta_A<k> then eta_B<k>.
  same = same && (nb_A == 0 || ss.state_names[static_cast<std::size_t>(7 + nb_A)] ==
                                   branch_state_name(0, nb_A - 1));
  same = same && (nb_B == 0 || ss.state_names.back() == branch_state_name(1, nb_B - 1));
  if (same) return;
  ss.state_names.clear();
  for (const auto name : half_car::kMechanicalStateNames) ss.state_names.emplace_back(name);
  for (Eigen::Index i = 0; i < nb_A; ++i) ss.state_names.push_back(branch_state_name(0, i));
  for (Eigen::Index i = 0; i < nb_B; ++i) ss.state_names.push_back(branch_state_name(1, i));
  ss.input_names.assign(half_car::kInputNames.begin(), half_car::kInputNames.end());
  ss.output_names.assign(half_car::kOutputNames.begin(), half_car::kOutputNames.end());
}

}  // namespace

void half_car_state_space(const VehicleParameters& p, const BranchOperator& branch_A,
                          const BranchOperator& branch_B, StateSpace& ss) {
  p.validate();
  for (const double mass : {p.m_s, p.I_r, p.m_uL, p.m_uR}) {
    if (!(mass > 0.0)) throw ModelError("half-car: masses and inertia must be positive");
  }
  const BranchSplit splits[2] = {split_branch(branch_A, "branch A"),
                                 split_branch(branch_B, "branch B")};

  // Mechanical part in closed form (generated/half_car_state_space.cpp, docs/MODEL.md §2, §3.4).
  const std::array<double, kInputs> inputs = mechanical_inputs(p, splits);
  const double* in = inputs.data();
  double mech[kOutputs];
  if (splits[0].g2 == 0.0 && splits[1].g2 == 0.0) {
    hisnet_half_car_state_space_mechanical_without_inertance(in, mech);  // diagonal mass matrix
  } else {
    hisnet_half_car_state_space_mechanical(in, mech);
  }
  check_mass_matrix(p, splits, mech);

  // Branch remainders G_sp = r/Q: minimal, frequency-scaled realisations (at most deg Q states).
  // Equal pipelines (the usual case: one network in both) are realised once.
  const bool same = branch_A.P == branch_B.P && branch_A.Q == branch_B.Q;
  BranchRealisation real[2];
  real[0] = realise_branch_remainder(splits[0]);
  real[1] = same ? real[0] : realise_branch_remainder(splits[1]);
  const Eigen::Index nb[2] = {real[0].A.rows(), real[1].A.rows()};
  const Eigen::Index n = 8 + nb[0] + nb[1];

  ss.A.setZero(n, n);
  ss.B.resize(n, 3);
  ss.C.setZero(9, n);
  ss.D.resize(9, 3);
  ss.D1.resize(9, 3);
  ss.A.topLeftCorner<8, 8>() = Eigen::Map<const RowMajor<8, 8>>(mech + kOffA);
  ss.B.topRows<8>() = Eigen::Map<const RowMajor<8, 3>>(mech + kOffB);
  ss.C.leftCols<8>() = Eigen::Map<const RowMajor<9, 8>>(mech + kOffC);
  ss.D = Eigen::Map<const RowMajor<9, 3>>(mech + kOffD);
  ss.D1 = Eigen::Map<const RowMajor<9, 3>>(mech + kOffD1);
  ss.B.bottomRows(n - 8).setZero();

  Eigen::Index offset = 8;
  for (int X = 0; X < 2; ++X) {
    if (nb[X] == 0) continue;
    const Eigen::Map<const Eigen::Vector4d> xi(mech + kOffXi + 4 * X);
    const Eigen::Map<const Eigen::Vector4d> coupling(mech + kOffCoupling + 4 * X);
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> output(mech + kOffOutput + 9 * X);
    const auto& r = real[X];
    // eta = d eta~ with d balancing the two coupling blocks of A (exact power of two):
    // |coupling C_b| and |B_b xi^T| are products of vector norms.
    const double d = balancing_factor(coupling.norm() * r.C.norm(), r.B.norm() * xi.norm());
    ss.A.block(4, offset, 4, nb[X]).noalias() = (d * coupling) * r.C;
    ss.A.block(offset, 0, nb[X], 4).noalias() = (r.B / d) * xi.transpose();
    ss.A.block(offset, offset, nb[X], nb[X]) = r.A;
    ss.C.block(0, offset, 9, nb[X]).noalias() = (d * output) * r.C;
    offset += nb[X];
  }
  set_names(ss, nb[0], nb[1]);
  validate_state_space(ss);
}

StateSpace half_car_state_space(const VehicleParameters& p, const BranchOperator& branch_A,
                                const BranchOperator& branch_B) {
  StateSpace ss;
  half_car_state_space(p, branch_A, branch_B, ss);
  return ss;
}

}  // namespace hisnet::runtime
