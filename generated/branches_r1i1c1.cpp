// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.1.0
// Spec hash: fnv1a64:003c20ce53d454ef
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_branches_r1i1c1_N1: 2 inputs, 7 outputs, 1 operations
//   hisnet_branches_r1i1c1_N2: 2 inputs, 7 outputs, 1 operations
//   hisnet_branches_r1i1c1_N3: 2 inputs, 7 outputs, 2 operations
//   hisnet_branches_r1i1c1_N4: 3 inputs, 7 outputs, 2 operations
//   hisnet_branches_r1i1c1_N5: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N6: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N7: 3 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N8: 3 inputs, 7 outputs, 3 operations
//   hisnet_branches_r1i1c1_N9: 3 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N10: 4 inputs, 7 outputs, 4 operations
//   hisnet_branches_r1i1c1_N11: 4 inputs, 7 outputs, 8 operations
//   hisnet_branches_r1i1c1_N12: 4 inputs, 7 outputs, 6 operations
//   hisnet_branches_r1i1c1_N13: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N14: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N15: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N16: 4 inputs, 7 outputs, 7 operations
//   hisnet_branches_r1i1c1_N17: 4 inputs, 7 outputs, 6 operations

extern "C" {
int hisnet_branches_r1i1c1_abi_version() noexcept;
const char* hisnet_branches_r1i1c1_spec_hash() noexcept;
const char* hisnet_branches_r1i1c1_metadata() noexcept;
void hisnet_branches_r1i1c1_N1(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N2(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N3(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N4(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N5(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N6(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N7(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N8(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N9(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N10(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N11(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N12(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N13(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N14(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N15(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N16(const double* in, double* out) noexcept;
void hisnet_branches_r1i1c1_N17(const double* in, double* out) noexcept;
}  // extern "C"

namespace hisnet::generated::branches_r1i1c1 {
namespace {

constexpr char kSpecHash[] = "fnv1a64:003c20ce53d454ef";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.1.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:003c20ce53d454ef\",\"symbol_prefix\":\"hisnet_branches_r1i1c1_\",\"functions\":["
    "{\"name\":\"N1\",\"symbol\":\"hisnet_branches_r1i1c1_N1\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":1,\"inputs\":[\"R\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N2\",\"symbol\":\"hisnet_branches_r1i1c1_N2\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":1,\"inputs\":[\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N3\",\"symbol\":\"hisnet_branches_r1i1c1_N3\",\"num_inputs\":2,\"num_outputs\":7,\"operations\":2,\"inputs\":[\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N4\",\"symbol\":\"hisnet_branches_r1i1c1_N4\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":2,\"inputs\":[\"R\",\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N5\",\"symbol\":\"hisnet_branches_r1i1c1_N5\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"R\",\"I\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N6\",\"symbol\":\"hisnet_branches_r1i1c1_N6\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"R\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N7\",\"symbol\":\"hisnet_branches_r1i1c1_N7\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"R\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N8\",\"symbol\":\"hisnet_branches_r1i1c1_N8\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":3,\"inputs\":[\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N9\",\"symbol\":\"hisnet_branches_r1i1c1_N9\",\"num_inputs\":3,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N10\",\"symbol\":\"hisnet_branches_r1i1c1_N10\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":4,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N11\",\"symbol\":\"hisnet_branches_r1i1c1_N11\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":8,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N12\",\"symbol\":\"hisnet_branches_r1i1c1_N12\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":6,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N13\",\"symbol\":\"hisnet_branches_r1i1c1_N13\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N14\",\"symbol\":\"hisnet_branches_r1i1c1_N14\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N15\",\"symbol\":\"hisnet_branches_r1i1c1_N15\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N16\",\"symbol\":\"hisnet_branches_r1i1c1_N16\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":7,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
    ",{\"name\":\"N17\",\"symbol\":\"hisnet_branches_r1i1c1_N17\",\"num_inputs\":4,\"num_outputs\":7,\"operations\":6,\"inputs\":[\"R\",\"I\",\"C\",\"C_A\"],\"outputs\":[\"P0\",\"P1\",\"P2\",\"P3\",\"Q0\",\"Q1\",\"Q2\"]}"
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
