// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.2.0
// Spec hash: fnv1a64:6c3a30951325dc47
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_half_car_state_space_mechanical: 22 inputs, 248 outputs, 1118 operations
//   hisnet_half_car_state_space_mechanical_jacobian: 22 inputs, 1488 outputs (d of 248 outputs / d 6 inputs), 3443 operations
//   hisnet_half_car_state_space_mechanical_without_inertance: 22 inputs, 248 outputs, 394 operations
//   hisnet_half_car_state_space_mechanical_without_inertance_jacobian: 22 inputs, 1488 outputs (d of 248 outputs / d 6 inputs), 142 operations

#pragma once

#include <array>
#include <string_view>

namespace hisnet::generated::half_car_state_space {

inline constexpr std::string_view kSpecHash = "fnv1a64:6c3a30951325dc47";
inline constexpr int kAbiVersion = 1;

namespace mechanical {
inline constexpr std::array<std::string_view, 22> kInputNames = {"m_s", "I_r", "m_uL", "m_uR", "l_L", "l_R", "k_L", "k_R", "k_tL", "k_tR", "c_tL", "c_tR", "A_u", "A_l", "R_u", "R_l", "A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
inline constexpr std::array<std::string_view, 248> kOutputNames = {"A[0][0]", "A[0][1]", "A[0][2]", "A[0][3]", "A[0][4]", "A[0][5]", "A[0][6]", "A[0][7]", "A[1][0]", "A[1][1]", "A[1][2]", "A[1][3]", "A[1][4]", "A[1][5]", "A[1][6]", "A[1][7]", "A[2][0]", "A[2][1]", "A[2][2]", "A[2][3]", "A[2][4]", "A[2][5]", "A[2][6]", "A[2][7]", "A[3][0]", "A[3][1]", "A[3][2]", "A[3][3]", "A[3][4]", "A[3][5]", "A[3][6]", "A[3][7]", "A[4][0]", "A[4][1]", "A[4][2]", "A[4][3]", "A[4][4]", "A[4][5]", "A[4][6]", "A[4][7]", "A[5][0]", "A[5][1]", "A[5][2]", "A[5][3]", "A[5][4]", "A[5][5]", "A[5][6]", "A[5][7]", "A[6][0]", "A[6][1]", "A[6][2]", "A[6][3]", "A[6][4]", "A[6][5]", "A[6][6]", "A[6][7]", "A[7][0]", "A[7][1]", "A[7][2]", "A[7][3]", "A[7][4]", "A[7][5]", "A[7][6]", "A[7][7]", "B[0][0]", "B[0][1]", "B[0][2]", "B[1][0]", "B[1][1]", "B[1][2]", "B[2][0]", "B[2][1]", "B[2][2]", "B[3][0]", "B[3][1]", "B[3][2]", "B[4][0]", "B[4][1]", "B[4][2]", "B[5][0]", "B[5][1]", "B[5][2]", "B[6][0]", "B[6][1]", "B[6][2]", "B[7][0]", "B[7][1]", "B[7][2]", "C[0][0]", "C[0][1]", "C[0][2]", "C[0][3]", "C[0][4]", "C[0][5]", "C[0][6]", "C[0][7]", "C[1][0]", "C[1][1]", "C[1][2]", "C[1][3]", "C[1][4]", "C[1][5]", "C[1][6]", "C[1][7]", "C[2][0]", "C[2][1]", "C[2][2]", "C[2][3]", "C[2][4]", "C[2][5]", "C[2][6]", "C[2][7]", "C[3][0]", "C[3][1]", "C[3][2]", "C[3][3]", "C[3][4]", "C[3][5]", "C[3][6]", "C[3][7]", "C[4][0]", "C[4][1]", "C[4][2]", "C[4][3]", "C[4][4]", "C[4][5]", "C[4][6]", "C[4][7]", "C[5][0]", "C[5][1]", "C[5][2]", "C[5][3]", "C[5][4]", "C[5][5]", "C[5][6]", "C[5][7]", "C[6][0]", "C[6][1]", "C[6][2]", "C[6][3]", "C[6][4]", "C[6][5]", "C[6][6]", "C[6][7]", "C[7][0]", "C[7][1]", "C[7][2]", "C[7][3]", "C[7][4]", "C[7][5]", "C[7][6]", "C[7][7]", "C[8][0]", "C[8][1]", "C[8][2]", "C[8][3]", "C[8][4]", "C[8][5]", "C[8][6]", "C[8][7]", "D[0][0]", "D[0][1]", "D[0][2]", "D[1][0]", "D[1][1]", "D[1][2]", "D[2][0]", "D[2][1]", "D[2][2]", "D[3][0]", "D[3][1]", "D[3][2]", "D[4][0]", "D[4][1]", "D[4][2]", "D[5][0]", "D[5][1]", "D[5][2]", "D[6][0]", "D[6][1]", "D[6][2]", "D[7][0]", "D[7][1]", "D[7][2]", "D[8][0]", "D[8][1]", "D[8][2]", "D1[0][0]", "D1[0][1]", "D1[0][2]", "D1[1][0]", "D1[1][1]", "D1[1][2]", "D1[2][0]", "D1[2][1]", "D1[2][2]", "D1[3][0]", "D1[3][1]", "D1[3][2]", "D1[4][0]", "D1[4][1]", "D1[4][2]", "D1[5][0]", "D1[5][1]", "D1[5][2]", "D1[6][0]", "D1[6][1]", "D1[6][2]", "D1[7][0]", "D1[7][1]", "D1[7][2]", "D1[8][0]", "D1[8][1]", "D1[8][2]", "xi[0][0]", "xi[0][1]", "xi[0][2]", "xi[0][3]", "xi[1][0]", "xi[1][1]", "xi[1][2]", "xi[1][3]", "coupling[0][0]", "coupling[0][1]", "coupling[0][2]", "coupling[0][3]", "coupling[1][0]", "coupling[1][1]", "coupling[1][2]", "coupling[1][3]", "output[0][0]", "output[0][1]", "output[0][2]", "output[0][3]", "output[0][4]", "output[0][5]", "output[0][6]", "output[0][7]", "output[0][8]", "output[1][0]", "output[1][1]", "output[1][2]", "output[1][3]", "output[1][4]", "output[1][5]", "output[1][6]", "output[1][7]", "output[1][8]"};
inline constexpr std::array<std::string_view, 6> kJacobianInputNames = {"A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
inline constexpr std::array<int, 6> kJacobianInputIndices = {16, 17, 18, 19, 20, 21};
}  // namespace mechanical

namespace mechanical_without_inertance {
inline constexpr std::array<std::string_view, 22> kInputNames = {"m_s", "I_r", "m_uL", "m_uR", "l_L", "l_R", "k_L", "k_R", "k_tL", "k_tR", "c_tL", "c_tR", "A_u", "A_l", "R_u", "R_l", "A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
inline constexpr std::array<std::string_view, 248> kOutputNames = {"A[0][0]", "A[0][1]", "A[0][2]", "A[0][3]", "A[0][4]", "A[0][5]", "A[0][6]", "A[0][7]", "A[1][0]", "A[1][1]", "A[1][2]", "A[1][3]", "A[1][4]", "A[1][5]", "A[1][6]", "A[1][7]", "A[2][0]", "A[2][1]", "A[2][2]", "A[2][3]", "A[2][4]", "A[2][5]", "A[2][6]", "A[2][7]", "A[3][0]", "A[3][1]", "A[3][2]", "A[3][3]", "A[3][4]", "A[3][5]", "A[3][6]", "A[3][7]", "A[4][0]", "A[4][1]", "A[4][2]", "A[4][3]", "A[4][4]", "A[4][5]", "A[4][6]", "A[4][7]", "A[5][0]", "A[5][1]", "A[5][2]", "A[5][3]", "A[5][4]", "A[5][5]", "A[5][6]", "A[5][7]", "A[6][0]", "A[6][1]", "A[6][2]", "A[6][3]", "A[6][4]", "A[6][5]", "A[6][6]", "A[6][7]", "A[7][0]", "A[7][1]", "A[7][2]", "A[7][3]", "A[7][4]", "A[7][5]", "A[7][6]", "A[7][7]", "B[0][0]", "B[0][1]", "B[0][2]", "B[1][0]", "B[1][1]", "B[1][2]", "B[2][0]", "B[2][1]", "B[2][2]", "B[3][0]", "B[3][1]", "B[3][2]", "B[4][0]", "B[4][1]", "B[4][2]", "B[5][0]", "B[5][1]", "B[5][2]", "B[6][0]", "B[6][1]", "B[6][2]", "B[7][0]", "B[7][1]", "B[7][2]", "C[0][0]", "C[0][1]", "C[0][2]", "C[0][3]", "C[0][4]", "C[0][5]", "C[0][6]", "C[0][7]", "C[1][0]", "C[1][1]", "C[1][2]", "C[1][3]", "C[1][4]", "C[1][5]", "C[1][6]", "C[1][7]", "C[2][0]", "C[2][1]", "C[2][2]", "C[2][3]", "C[2][4]", "C[2][5]", "C[2][6]", "C[2][7]", "C[3][0]", "C[3][1]", "C[3][2]", "C[3][3]", "C[3][4]", "C[3][5]", "C[3][6]", "C[3][7]", "C[4][0]", "C[4][1]", "C[4][2]", "C[4][3]", "C[4][4]", "C[4][5]", "C[4][6]", "C[4][7]", "C[5][0]", "C[5][1]", "C[5][2]", "C[5][3]", "C[5][4]", "C[5][5]", "C[5][6]", "C[5][7]", "C[6][0]", "C[6][1]", "C[6][2]", "C[6][3]", "C[6][4]", "C[6][5]", "C[6][6]", "C[6][7]", "C[7][0]", "C[7][1]", "C[7][2]", "C[7][3]", "C[7][4]", "C[7][5]", "C[7][6]", "C[7][7]", "C[8][0]", "C[8][1]", "C[8][2]", "C[8][3]", "C[8][4]", "C[8][5]", "C[8][6]", "C[8][7]", "D[0][0]", "D[0][1]", "D[0][2]", "D[1][0]", "D[1][1]", "D[1][2]", "D[2][0]", "D[2][1]", "D[2][2]", "D[3][0]", "D[3][1]", "D[3][2]", "D[4][0]", "D[4][1]", "D[4][2]", "D[5][0]", "D[5][1]", "D[5][2]", "D[6][0]", "D[6][1]", "D[6][2]", "D[7][0]", "D[7][1]", "D[7][2]", "D[8][0]", "D[8][1]", "D[8][2]", "D1[0][0]", "D1[0][1]", "D1[0][2]", "D1[1][0]", "D1[1][1]", "D1[1][2]", "D1[2][0]", "D1[2][1]", "D1[2][2]", "D1[3][0]", "D1[3][1]", "D1[3][2]", "D1[4][0]", "D1[4][1]", "D1[4][2]", "D1[5][0]", "D1[5][1]", "D1[5][2]", "D1[6][0]", "D1[6][1]", "D1[6][2]", "D1[7][0]", "D1[7][1]", "D1[7][2]", "D1[8][0]", "D1[8][1]", "D1[8][2]", "xi[0][0]", "xi[0][1]", "xi[0][2]", "xi[0][3]", "xi[1][0]", "xi[1][1]", "xi[1][2]", "xi[1][3]", "coupling[0][0]", "coupling[0][1]", "coupling[0][2]", "coupling[0][3]", "coupling[1][0]", "coupling[1][1]", "coupling[1][2]", "coupling[1][3]", "output[0][0]", "output[0][1]", "output[0][2]", "output[0][3]", "output[0][4]", "output[0][5]", "output[0][6]", "output[0][7]", "output[0][8]", "output[1][0]", "output[1][1]", "output[1][2]", "output[1][3]", "output[1][4]", "output[1][5]", "output[1][6]", "output[1][7]", "output[1][8]"};
inline constexpr std::array<std::string_view, 6> kJacobianInputNames = {"A_g0", "A_g1", "A_g2", "B_g0", "B_g1", "B_g2"};
inline constexpr std::array<int, 6> kJacobianInputIndices = {16, 17, 18, 19, 20, 21};
}  // namespace mechanical_without_inertance

}  // namespace hisnet::generated::half_car_state_space

extern "C" {
int hisnet_half_car_state_space_abi_version() noexcept;
const char* hisnet_half_car_state_space_spec_hash() noexcept;
const char* hisnet_half_car_state_space_metadata() noexcept;
void hisnet_half_car_state_space_mechanical(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_jacobian(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_without_inertance(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_without_inertance_jacobian(const double* in, double* out) noexcept;
}  // extern "C"
