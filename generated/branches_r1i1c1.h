// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.2.0
// Spec hash: fnv1a64:6c3a30951325dc47
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_branches_r1i1c1_N1: 2 inputs, 7 outputs, 1 operations
//   hisnet_branches_r1i1c1_N1_jacobian: 2 inputs, 14 outputs (d of 7 outputs / d 2 inputs), 0 operations
//   hisnet_branches_r1i1c1_N2: 2 inputs, 7 outputs, 1 operations
//   hisnet_branches_r1i1c1_N2_jacobian: 2 inputs, 14 outputs (d of 7 outputs / d 2 inputs), 0 operations
//   hisnet_branches_r1i1c1_N3: 2 inputs, 7 outputs, 2 operations
//   hisnet_branches_r1i1c1_N3_jacobian: 2 inputs, 14 outputs (d of 7 outputs / d 2 inputs), 0 operations
//   hisnet_branches_r1i1c1_N4: 3 inputs, 7 outputs, 2 operations
//   hisnet_branches_r1i1c1_N4_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 0 operations
//   hisnet_branches_r1i1c1_N5: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N5_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 3 operations
//   hisnet_branches_r1i1c1_N6: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N6_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 3 operations
//   hisnet_branches_r1i1c1_N7: 3 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N7_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 4 operations
//   hisnet_branches_r1i1c1_N8: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N8_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 3 operations
//   hisnet_branches_r1i1c1_N9: 3 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N9_jacobian: 3 inputs, 21 outputs (d of 7 outputs / d 3 inputs), 4 operations
//   hisnet_branches_r1i1c1_N10: 4 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N10_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 5 operations
//   hisnet_branches_r1i1c1_N11: 4 inputs, 7 outputs, 8 operations
//   hisnet_branches_r1i1c1_N11_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 11 operations
//   hisnet_branches_r1i1c1_N12: 4 inputs, 7 outputs, 6 operations
//   hisnet_branches_r1i1c1_N12_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 8 operations
//   hisnet_branches_r1i1c1_N13: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N13_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 10 operations
//   hisnet_branches_r1i1c1_N14: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N14_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 10 operations
//   hisnet_branches_r1i1c1_N15: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N15_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 10 operations
//   hisnet_branches_r1i1c1_N16: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N16_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 10 operations
//   hisnet_branches_r1i1c1_N17: 4 inputs, 7 outputs, 6 operations
//   hisnet_branches_r1i1c1_N17_jacobian: 4 inputs, 28 outputs (d of 7 outputs / d 4 inputs), 6 operations

#pragma once

#include <array>
#include <string_view>

namespace hisnet::generated::branches_r1i1c1 {

inline constexpr std::string_view kSpecHash = "fnv1a64:6c3a30951325dc47";
inline constexpr int kAbiVersion = 1;

namespace N1 {
inline constexpr std::array<std::string_view, 2> kInputNames = {"R", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 2> kJacobianInputNames = {"R", "C_A"};
inline constexpr std::array<int, 2> kJacobianInputIndices = {0, 1};
}  // namespace N1

namespace N2 {
inline constexpr std::array<std::string_view, 2> kInputNames = {"I", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 2> kJacobianInputNames = {"I", "C_A"};
inline constexpr std::array<int, 2> kJacobianInputIndices = {0, 1};
}  // namespace N2

namespace N3 {
inline constexpr std::array<std::string_view, 2> kInputNames = {"C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 2> kJacobianInputNames = {"C", "C_A"};
inline constexpr std::array<int, 2> kJacobianInputIndices = {0, 1};
}  // namespace N3

namespace N4 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"R", "I", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"R", "I", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N4

namespace N5 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"R", "I", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"R", "I", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N5

namespace N6 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"R", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"R", "C", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N6

namespace N7 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"R", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"R", "C", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N7

namespace N8 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"I", "C", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N8

namespace N9 {
inline constexpr std::array<std::string_view, 3> kInputNames = {"I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 3> kJacobianInputNames = {"I", "C", "C_A"};
inline constexpr std::array<int, 3> kJacobianInputIndices = {0, 1, 2};
}  // namespace N9

namespace N10 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N10

namespace N11 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N11

namespace N12 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N12

namespace N13 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N13

namespace N14 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N14

namespace N15 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N15

namespace N16 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N16

namespace N17 {
inline constexpr std::array<std::string_view, 4> kInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<std::string_view, 7> kOutputNames = {"P0", "P1", "P2", "P3", "Q0", "Q1", "Q2"};
inline constexpr std::array<std::string_view, 4> kJacobianInputNames = {"R", "I", "C", "C_A"};
inline constexpr std::array<int, 4> kJacobianInputIndices = {0, 1, 2, 3};
}  // namespace N17

}  // namespace hisnet::generated::branches_r1i1c1

extern "C" {
int hisnet_branches_r1i1c1_abi_version() noexcept;
const char* hisnet_branches_r1i1c1_spec_hash() noexcept;
const char* hisnet_branches_r1i1c1_metadata() noexcept;
void hisnet_branches_r1i1c1_N1(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N1_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N2(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N2_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N3(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N3_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N4(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N4_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N5(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N5_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N6(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N6_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N7(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N7_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N8(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N8_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N9(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N9_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N10(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N10_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N11(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N11_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N12(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N12_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N13(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N13_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N14(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N14_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N15(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N15_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N16(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N16_jacobian(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N17(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N17_jacobian(const double* in, double* out) noexcept;
}  // extern "C"
