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

namespace hisnet::generated::branches_r1i1c1 {
namespace {

constexpr char kSpecHash[] = "fnv1a64:6c3a30951325dc47";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.2.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:6c3a30951325dc47\",\"symbol_prefix\":\"hisnet_branches_r1i1c1_\",\"functions\":["
    "{\"name\":\"N1\",\"symbol\":\"hisnet_branches_r1i1c1_N1\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":1,\"inputs\":[\"R\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N1_jacobian\",\"num_outputs\":14,\"operations\":0,\"inputs\":[\"R\",\"C_A\"]}}"
    ",{\"name\":\"N2\",\"symbol\":\"hisnet_branches_r1i1c1_N2\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":1,\"inputs\":[\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N2_jacobian\",\"num_outputs\":14,\"operations\":0,\"inputs\":[\"I\",\"C_A\"]}}"
    ",{\"name\":\"N3\",\"symbol\":\"hisnet_branches_r1i1c1_N3\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":2,\"inputs\":[\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N3_jacobian\",\"num_outputs\":14,\"operations\":0,\"inputs\":[\"C\",\"C_A\"]}}"
    ",{\"name\":\"N4\",\"symbol\":\"hisnet_branches_r1i1c1_N4\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":2,\"inputs\":[\"R\",\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N4_jacobian\",\"num_outputs\":21,\"operations\":0,\"inputs\":[\"R\",\"I\",\"C_A\"]}}"
    ",{\"name\":\"N5\",\"symbol\":\"hisnet_branches_r1i1c1_N5\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"R\",\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N5_jacobian\",\"num_outputs\":21,\"operations\":3,\"inputs\":[\"R\",\"I\",\"C_A\"]}}"
    ",{\"name\":\"N6\",\"symbol\":\"hisnet_branches_r1i1c1_N6\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"R\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N6_jacobian\",\"num_outputs\":21,\"operations\":3,\"inputs\":[\"R\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N7\",\"symbol\":\"hisnet_branches_r1i1c1_N7\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"R\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N7_jacobian\",\"num_outputs\":21,\"operations\":4,\"inputs\":[\"R\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N8\",\"symbol\":\"hisnet_branches_r1i1c1_N8\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N8_jacobian\",\"num_outputs\":21,\"operations\":3,\"inputs\":[\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N9\",\"symbol\":\"hisnet_branches_r1i1c1_N9\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N9_jacobian\",\"num_outputs\":21,\"operations\":4,\"inputs\":[\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N10\",\"symbol\":\"hisnet_branches_r1i1c1_N10\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N10_jacobian\",\"num_outputs\":28,\"operations\":5,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N11\",\"symbol\":\"hisnet_branches_r1i1c1_N11\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":8,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N11_jacobian\",\"num_outputs\":28,\"operations\":11,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N12\",\"symbol\":\"hisnet_branches_r1i1c1_N12\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":6,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N12_jacobian\",\"num_outputs\":28,\"operations\":8,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N13\",\"symbol\":\"hisnet_branches_r1i1c1_N13\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N13_jacobian\",\"num_outputs\":28,\"operations\":10,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N14\",\"symbol\":\"hisnet_branches_r1i1c1_N14\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N14_jacobian\",\"num_outputs\":28,\"operations\":10,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N15\",\"symbol\":\"hisnet_branches_r1i1c1_N15\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N15_jacobian\",\"num_outputs\":28,\"operations\":10,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N16\",\"symbol\":\"hisnet_branches_r1i1c1_N16\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N16_jacobian\",\"num_outputs\":28,\"operations\":10,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    ",{\"name\":\"N17\",\"symbol\":\"hisnet_branches_r1i1c1_N17\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":6,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"],\"jacobian\":{\"symbol\":\"hisnet_branches_r1i1c1_N17_jacobian\",\"num_outputs\":28,\"operations\":6,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"]}}"
    "]}";

}  // namespace
}  // namespace hisnet::generated::branches_r1i1c1

extern "C" int hisnet_branches_r1i1c1_abi_version() noexcept { return 1; }
extern "C" const char* hisnet_branches_r1i1c1_spec_hash() noexcept { return hisnet::generated::branches_r1i1c1::kSpecHash; }
extern "C" const char* hisnet_branches_r1i1c1_metadata() noexcept { return hisnet::generated::branches_r1i1c1::kMetadata; }

// in[0] = R
// in[1] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N1(const double* in, double* out) noexcept {
  out[0] = 1.0;
  out[1] = in[1] * in[0];
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = in[1];
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N1: out[i * 2 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N1
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = C_A
// 11 of the 14 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N1_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 14; ++k) out[k] = 0.0;
  out[2] = in[1];
  out[3] = in[0];
  out[9] = 1.0;
}

// in[0] = I
// in[1] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N2(const double* in, double* out) noexcept {
  out[0] = 1.0;
  out[1] = 0.0;
  out[2] = in[1] * in[0];
  out[3] = 0.0;
  out[4] = in[1];
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N2: out[i * 2 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N2
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = I
//   j = 1: in[1] = C_A
// 11 of the 14 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N2_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 14; ++k) out[k] = 0.0;
  out[4] = in[1];
  out[5] = in[0];
  out[9] = 1.0;
}

// in[0] = C
// in[1] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N3(const double* in, double* out) noexcept {
  out[0] = in[0] + in[1];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = in[0] * in[1];
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N3: out[i * 2 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N3
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = C
//   j = 1: in[1] = C_A
// 10 of the 14 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N3_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 14; ++k) out[k] = 0.0;
  out[0] = 1.0;
  out[1] = 1.0;
  out[8] = in[1];
  out[9] = in[0];
}

// in[0] = R
// in[1] = I
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N4(const double* in, double* out) noexcept {
  out[0] = 1.0;
  out[1] = in[2] * in[0];
  out[2] = in[2] * in[1];
  out[3] = 0.0;
  out[4] = in[2];
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N4: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N4
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C_A
// 16 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N4_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[3] = in[2];
  out[5] = in[0];
  out[7] = in[2];
  out[8] = in[1];
  out[14] = 1.0;
}

// in[0] = R
// in[1] = I
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N5(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[1];
  out[0] = in[0];
  out[1] = in[1];
  out[2] = t0 * in[0];
  out[3] = 0.0;
  out[4] = in[2] * in[0];
  out[5] = t0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N5: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N5
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C_A
// 12 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N5_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[0] = 1.0;
  out[4] = 1.0;
  out[6] = in[2] * in[1];
  out[7] = in[2] * in[0];
  out[8] = in[1] * in[0];
  out[12] = in[2];
  out[14] = in[0];
  out[16] = in[2];
  out[17] = in[1];
}

// in[0] = R
// in[1] = C
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N6(const double* in, double* out) noexcept {
  const double t0 = in[1] * in[2];
  out[0] = in[1] + in[2];
  out[1] = t0 * in[0];
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = t0;
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N6: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N6
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = C
//   j = 2: in[2] = C_A
// 14 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N6_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[1] = 1.0;
  out[2] = 1.0;
  out[3] = in[1] * in[2];
  out[4] = in[2] * in[0];
  out[5] = in[1] * in[0];
  out[13] = in[2];
  out[14] = in[1];
}

// in[0] = R
// in[1] = C
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N7(const double* in, double* out) noexcept {
  out[0] = 1.0;
  out[1] = in[0] * (in[1] + in[2]);
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = in[2];
  out[5] = in[1] * in[2] * in[0];
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N7: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N7
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = C
//   j = 2: in[2] = C_A
// 14 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N7_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[3] = in[1] + in[2];
  out[4] = in[0];
  out[5] = in[0];
  out[14] = 1.0;
  out[15] = in[1] * in[2];
  out[16] = in[2] * in[0];
  out[17] = in[1] * in[0];
}

// in[0] = I
// in[1] = C
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N8(const double* in, double* out) noexcept {
  const double t0 = in[1] * in[2];
  out[0] = in[1] + in[2];
  out[1] = 0.0;
  out[2] = t0 * in[0];
  out[3] = 0.0;
  out[4] = t0;
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N8: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N8
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = I
//   j = 1: in[1] = C
//   j = 2: in[2] = C_A
// 14 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N8_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[1] = 1.0;
  out[2] = 1.0;
  out[6] = in[1] * in[2];
  out[7] = in[2] * in[0];
  out[8] = in[1] * in[0];
  out[13] = in[2];
  out[14] = in[1];
}

// in[0] = I
// in[1] = C
// in[2] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N9(const double* in, double* out) noexcept {
  out[0] = 1.0;
  out[1] = 0.0;
  out[2] = in[0] * (in[1] + in[2]);
  out[3] = 0.0;
  out[4] = in[2];
  out[5] = 0.0;
  out[6] = in[1] * in[2] * in[0];
}

// Jacobian of hisnet_branches_r1i1c1_N9: out[i * 3 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N9
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = I
//   j = 1: in[1] = C
//   j = 2: in[2] = C_A
// 14 of the 21 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N9_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 21; ++k) out[k] = 0.0;
  out[6] = in[1] + in[2];
  out[7] = in[0];
  out[8] = in[0];
  out[14] = 1.0;
  out[18] = in[1] * in[2];
  out[19] = in[2] * in[0];
  out[20] = in[1] * in[0];
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N10(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[3];
  out[0] = in[2] + in[3];
  out[1] = t0 * in[0];
  out[2] = t0 * in[1];
  out[3] = 0.0;
  out[4] = t0;
  out[5] = 0.0;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N10: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N10
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 18 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N10_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] * in[3];
  out[2] = 1.0;
  out[3] = 1.0;
  out[4] = t0;
  out[6] = in[3] * in[0];
  out[7] = in[2] * in[0];
  out[9] = t0;
  out[10] = in[3] * in[1];
  out[11] = in[2] * in[1];
  out[18] = in[3];
  out[19] = in[2];
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N11(const double* in, double* out) noexcept {
  out[0] = in[0];
  out[1] = in[1];
  out[2] = in[1] * in[0] * (in[2] + in[3]);
  out[3] = 0.0;
  out[4] = in[3] * in[0];
  out[5] = in[3] * in[1];
  out[6] = in[2] * in[3] * in[1] * in[0];
}

// Jacobian of hisnet_branches_r1i1c1_N11: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N11
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 14 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N11_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] + in[3];
  const double t1 = in[1] * in[0];
  const double t2 = in[2] * in[3];
  out[0] = 1.0;
  out[5] = 1.0;
  out[8] = in[1] * t0;
  out[9] = in[0] * t0;
  out[10] = t1;
  out[11] = t1;
  out[16] = in[3];
  out[19] = in[0];
  out[21] = in[3];
  out[23] = in[1];
  out[24] = t2 * in[1];
  out[25] = t2 * in[0];
  out[26] = in[3] * in[1] * in[0];
  out[27] = in[2] * in[1] * in[0];
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N12(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[3] * in[1];
  out[0] = 1.0;
  out[1] = in[3] * in[0];
  out[2] = in[1] * (in[2] + in[3]);
  out[3] = t0 * in[0];
  out[4] = in[3];
  out[5] = 0.0;
  out[6] = t0;
}

// Jacobian of hisnet_branches_r1i1c1_N12: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N12
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 15 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N12_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] * in[3];
  const double t1 = in[3] * in[1];
  const double t2 = in[2] * in[1];
  out[4] = in[3];
  out[7] = in[0];
  out[9] = in[2] + in[3];
  out[10] = in[1];
  out[11] = in[1];
  out[12] = t0 * in[1];
  out[13] = t0 * in[0];
  out[14] = t1 * in[0];
  out[15] = t2 * in[0];
  out[19] = 1.0;
  out[25] = t0;
  out[26] = t1;
  out[27] = t2;
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N13(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[3];
  out[0] = 1.0;
  out[1] = in[0] * (in[2] + in[3]);
  out[2] = in[3] * in[1];
  out[3] = t0 * in[1] * in[0];
  out[4] = in[3];
  out[5] = t0 * in[0];
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N13: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N13
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 15 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N13_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] * in[3];
  out[4] = in[2] + in[3];
  out[6] = in[0];
  out[7] = in[0];
  out[9] = in[3];
  out[11] = in[1];
  out[12] = t0 * in[1];
  out[13] = t0 * in[0];
  out[14] = in[3] * in[1] * in[0];
  out[15] = in[2] * in[1] * in[0];
  out[19] = 1.0;
  out[20] = t0;
  out[22] = in[3] * in[0];
  out[23] = in[2] * in[0];
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N14(const double* in, double* out) noexcept {
  const double t0 = in[2] + in[3];
  const double t1 = in[2] * in[3];
  const double t2 = t1 * in[1];
  out[0] = in[0] * t0;
  out[1] = in[1] * t0;
  out[2] = t2 * in[0];
  out[3] = 0.0;
  out[4] = t1 * in[0];
  out[5] = t2;
  out[6] = 0.0;
}

// Jacobian of hisnet_branches_r1i1c1_N14: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N14
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 12 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N14_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] + in[3];
  const double t1 = in[2] * in[3];
  const double t2 = in[3] * in[1];
  const double t3 = in[2] * in[1];
  out[0] = t0;
  out[2] = in[0];
  out[3] = in[0];
  out[5] = t0;
  out[6] = in[1];
  out[7] = in[1];
  out[8] = t1 * in[1];
  out[9] = t1 * in[0];
  out[10] = t2 * in[0];
  out[11] = t3 * in[0];
  out[16] = t1;
  out[18] = in[3] * in[0];
  out[19] = in[2] * in[0];
  out[21] = t1;
  out[22] = t2;
  out[23] = t3;
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N15(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[3];
  const double t1 = t0 * in[1];
  out[0] = 1.0;
  out[1] = in[0] * (in[2] + in[3]);
  out[2] = in[2] * in[1];
  out[3] = t1 * in[0];
  out[4] = in[3];
  out[5] = t0 * in[0];
  out[6] = t1;
}

// Jacobian of hisnet_branches_r1i1c1_N15: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N15
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 12 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N15_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] * in[3];
  const double t1 = in[3] * in[1];
  const double t2 = in[2] * in[1];
  out[4] = in[2] + in[3];
  out[6] = in[0];
  out[7] = in[0];
  out[9] = in[2];
  out[10] = in[1];
  out[12] = t0 * in[1];
  out[13] = t0 * in[0];
  out[14] = t1 * in[0];
  out[15] = t2 * in[0];
  out[19] = 1.0;
  out[20] = t0;
  out[22] = in[3] * in[0];
  out[23] = in[2] * in[0];
  out[25] = t0;
  out[26] = t1;
  out[27] = t2;
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N16(const double* in, double* out) noexcept {
  const double t0 = in[2] * in[3];
  const double t1 = t0 * in[1];
  out[0] = 1.0;
  out[1] = in[2] * in[0];
  out[2] = in[1] * (in[2] + in[3]);
  out[3] = t1 * in[0];
  out[4] = in[3];
  out[5] = t0 * in[0];
  out[6] = t1;
}

// Jacobian of hisnet_branches_r1i1c1_N16: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N16
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 12 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N16_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] * in[3];
  const double t1 = in[3] * in[1];
  const double t2 = in[2] * in[1];
  out[4] = in[2];
  out[6] = in[0];
  out[9] = in[2] + in[3];
  out[10] = in[1];
  out[11] = in[1];
  out[12] = t0 * in[1];
  out[13] = t0 * in[0];
  out[14] = t1 * in[0];
  out[15] = t2 * in[0];
  out[19] = 1.0;
  out[20] = t0;
  out[22] = in[3] * in[0];
  out[23] = in[2] * in[0];
  out[25] = t0;
  out[26] = t1;
  out[27] = t2;
}

// in[0] = R
// in[1] = I
// in[2] = C
// in[3] = C_A
// out[0] = P0
// out[1] = P1
// out[2] = P2
// out[3] = P3
// out[4] = Q0
// out[5] = Q1
// out[6] = Q2
extern "C" void hisnet_branches_r1i1c1_N17(const double* in, double* out) noexcept {
  const double t0 = in[2] + in[3];
  const double t1 = in[2] * in[3];
  out[0] = 1.0;
  out[1] = in[0] * t0;
  out[2] = in[1] * t0;
  out[3] = 0.0;
  out[4] = in[3];
  out[5] = t1 * in[0];
  out[6] = t1 * in[1];
}

// Jacobian of hisnet_branches_r1i1c1_N17: out[i * 4 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_branches_r1i1c1_N17
// (i < 7); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[0] = R
//   j = 1: in[1] = I
//   j = 2: in[2] = C
//   j = 3: in[3] = C_A
// 15 of the 28 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_branches_r1i1c1_N17_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 28; ++k) out[k] = 0.0;
  const double t0 = in[2] + in[3];
  const double t1 = in[2] * in[3];
  out[4] = t0;
  out[6] = in[0];
  out[7] = in[0];
  out[9] = t0;
  out[10] = in[1];
  out[11] = in[1];
  out[19] = 1.0;
  out[20] = t1;
  out[22] = in[3] * in[0];
  out[23] = in[2] * in[0];
  out[25] = t1;
  out[26] = in[3] * in[1];
  out[27] = in[2] * in[1];
}
