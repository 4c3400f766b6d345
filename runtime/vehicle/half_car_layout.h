#pragma once
/// \file
/// The inputs of the generated mechanical evaluator and where each block of the half-car state
/// space sits in its outputs
/// (generated/half_car_state_space.h), found from the generated names at compile time: a change
/// of the generator's layout changes these offsets or fails to compile, never silently shifts a
/// block. Internal to runtime/ (half_car_model.cpp, half_car_sensitivity.cpp).

#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>

#include "generated/half_car_state_space.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::runtime::half_car_layout {

namespace gen = hisnet::generated::half_car_state_space::mechanical;

template <std::size_t N>
constexpr int index_of(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

/// Row-major blocks: A (8x8), B (8x3), C (9x8), D (9x3), D1 (9x3), then per pipeline X the
/// volume map xi_X (4), the velocity coupling of its remainder (4) and its output row (9).
inline constexpr int kOffA = index_of(gen::kOutputNames, "A[0][0]");
inline constexpr int kOffB = index_of(gen::kOutputNames, "B[0][0]");
inline constexpr int kOffC = index_of(gen::kOutputNames, "C[0][0]");
inline constexpr int kOffD = index_of(gen::kOutputNames, "D[0][0]");
inline constexpr int kOffD1 = index_of(gen::kOutputNames, "D1[0][0]");
inline constexpr int kOffXi = index_of(gen::kOutputNames, "xi[0][0]");
inline constexpr int kOffCoupling = index_of(gen::kOutputNames, "coupling[0][0]");
inline constexpr int kOffOutput = index_of(gen::kOutputNames, "output[0][0]");
inline constexpr int kOutputs = static_cast<int>(gen::kOutputNames.size());
/// Inputs: 16 host parameters, then g0, g1, g2 of pipeline A and of pipeline B.
inline constexpr int kInputs = static_cast<int>(gen::kInputNames.size());
inline constexpr int kInBranch = index_of(gen::kInputNames, "A_g0");

static_assert(kOffA == 0 && kOffB == 64 && kOffC == 88 && kOffD == 160 && kOffD1 == 187 &&
                  kOffXi == 214 && kOffCoupling == 222 && kOffOutput == 230 && kOutputs == 248,
              "the generated half-car layout changed: check every block's shape");
static_assert(gen::kOutputNames[kOffXi + 4] == "xi[1][0]" &&
              gen::kOutputNames[kOffCoupling + 4] == "coupling[1][0]" &&
              gen::kOutputNames[kOffOutput + 9] == "output[1][0]");
static_assert(hisnet::generated::half_car_state_space::mechanical_without_inertance::kOutputNames ==
              gen::kOutputNames);
static_assert(kInputs == 22 && index_of(gen::kInputNames, "A_u") == 12 && kInBranch == 16 &&
              index_of(gen::kInputNames, "B_g2") == 21);

/// The generated evaluator's inputs: the host parameters, then g0, g1, g2 of each pipeline.
inline std::array<double, kInputs> mechanical_inputs(const VehicleParameters& p,
                                                     const BranchSplit (&splits)[2]) {
  return {p.m_s,          p.I_r,          p.m_uL,       p.m_uR,      p.l_L,        p.l_R,
          p.k_L,          p.k_R,          p.k_tL,       p.k_tR,      p.c_tL,       p.c_tR,
          p.upper_area(), p.lower_area(), p.R_u,        p.R_l,       splits[0].g0, splits[0].g1,
          splits[0].g2,   splits[1].g0,   splits[1].g1, splits[1].g2};
}

/// The balancing factor d of one pipeline's remainder states (eta = d eta~, docs/MODEL.md §3.4):
/// the power of two closest to sqrt(from_position / to_velocity), where to_velocity =
/// |coupling| |C_b| and from_position = |B_b| |xi| are the norms of the two coupling blocks of A;
/// 1 when either vanishes.
inline double balancing_factor(double to_velocity, double from_position) {
  if (!(to_velocity > 0.0 && from_position > 0.0)) return 1.0;
  return std::exp2(std::round(std::log2(std::sqrt(from_position / to_velocity))));
}

}  // namespace hisnet::runtime::half_car_layout
