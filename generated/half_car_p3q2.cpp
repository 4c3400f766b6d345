// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.2.0
// Spec hash: fnv1a64:6c3a30951325dc47
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_half_car_p3q2_tf: 30 inputs, 391 outputs, 11639 operations
//   hisnet_half_car_p3q2_layout: 0 inputs, 3 outputs, 0 operations

extern "C" {
int hisnet_half_car_p3q2_abi_version() noexcept;
const char* hisnet_half_car_p3q2_spec_hash() noexcept;
const char* hisnet_half_car_p3q2_metadata() noexcept;
void hisnet_half_car_p3q2_tf(const double* in, double* out) noexcept;
void hisnet_half_car_p3q2_layout(const double* in, double* out) noexcept;
}  // extern "C"

namespace hisnet::generated::half_car_p3q2 {
namespace {

constexpr char kSpecHash[] = "fnv1a64:6c3a30951325dc47";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.2.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:6c3a30951325dc47\",\"symbol_prefix\":\"hisnet_half_car_p3q2_\",\"functions\":["
    "{\"name\":\"tf\",\"symbol\":\"hisnet_half_car_p3q2_tf\",\"num_inputs\":30,\"num_outputs\":391,\"operations\":11639,\"inputs\":[\"m_s\",\"I_r\",\"m_uL\",\"m_uR\",\"l_L\",\"l_R\",\"k_L\",\"k_R\",\"k_tL\",\"k_tR\",\"c_tL\",\"c_tR\",\"A_u\",\"A_l\",\"R_u\",\"R_l\",\"A_P0\",\"A_P1\",\"A_P2\",\"A_P3\",\"A_Q0\",\"A_Q1\",\"A_Q2\",\"B_P0\",\"B_P1\",\"B_P2\",\"B_P3\",\"B_Q0\",\"B_Q1\",\"B_Q2\"],\"outputs\":[\"den[0]\",\"den[1]\",\"den[2]\",\"den[3]\",\"den[4]\",\"den[5]\",\"den[6]\",\"den[7]\",\"den[8]\",\"den[9]\",\"den[10]\",\"den[11]\",\"den[12]\",\"z_s/z_rL[0]\",\"z_s/z_rL[1]\",\"z_s/z_rL[2]\",\"z_s/z_rL[3]\",\"z_s/z_rL[4]\",\"z_s/z_rL[5]\",\"z_s/z_rL[6]\",\"z_s/z_rL[7]\",\"z_s/z_rL[8]\",\"z_s/z_rL[9]\",\"z_s/z_rL[10]\",\"z_s/z_rL[11]\",\"z_s/z_rL[12]\",\"z_s/z_rL[13]\",\"z_s/z_rR[0]\",\"z_s/z_rR[1]\",\"z_s/z_rR[2]\",\"z_s/z_rR[3]\",\"z_s/z_rR[4]\",\"z_s/z_rR[5]\",\"z_s/z_rR[6]\",\"z_s/z_rR[7]\",\"z_s/z_rR[8]\",\"z_s/z_rR[9]\",\"z_s/z_rR[10]\",\"z_s/z_rR[11]\",\"z_s/z_rR[12]\",\"z_s/z_rR[13]\",\"z_s/M_x[0]\",\"z_s/M_x[1]\",\"z_s/M_x[2]\",\"z_s/M_x[3]\",\"z_s/M_x[4]\",\"z_s/M_x[5]\",\"z_s/M_x[6]\",\"z_s/M_x[7]\",\"z_s/M_x[8]\",\"z_s/M_x[9]\",\"z_s/M_x[10]\",\"z_s/M_x[11]\",\"z_s/M_x[12]\",\"z_s/M_x[13]\",\"theta/z_rL[0]\",\"theta/z_rL[1]\",\"theta/z_rL[2]\",\"theta/z_rL[3]\",\"theta/z_rL[4]\",\"theta/z_rL[5]\",\"theta/z_rL[6]\",\"theta/z_rL[7]\",\"theta/z_rL[8]\",\"theta/z_rL[9]\",\"theta/z_rL[10]\",\"theta/z_rL[11]\",\"theta/z_rL[12]\",\"theta/z_rL[13]\",\"theta/z_rR[0]\",\"theta/z_rR[1]\",\"theta/z_rR[2]\",\"theta/z_rR[3]\",\"theta/z_rR[4]\",\"theta/z_rR[5]\",\"theta/z_rR[6]\",\"theta/z_rR[7]\",\"theta/z_rR[8]\",\"theta/z_rR[9]\",\"theta/z_rR[10]\",\"theta/z_rR[11]\",\"theta/z_rR[12]\",\"theta/z_rR[13]\",\"theta/M_x[0]\",\"theta/M_x[1]\",\"theta/M_x[2]\",\"theta/M_x[3]\",\"theta/M_x[4]\",\"theta/M_x[5]\",\"theta/M_x[6]\",\"theta/M_x[7]\",\"theta/M_x[8]\",\"theta/M_x[9]\",\"theta/M_x[10]\",\"theta/M_x[11]\",\"theta/M_x[12]\",\"theta/M_x[13]\",\"zdd_s/z_rL[0]\",\"zdd_s/z_rL[1]\",\"zdd_s/z_rL[2]\",\"zdd_s/z_rL[3]\",\"zdd_s/z_rL[4]\",\"zdd_s/z_rL[5]\",\"zdd_s/z_rL[6]\",\"zdd_s/z_rL[7]\",\"zdd_s/z_rL[8]\",\"zdd_s/z_rL[9]\",\"zdd_s/z_rL[10]\",\"zdd_s/z_rL[11]\",\"zdd_s/z_rL[12]\",\"zdd_s/z_rL[13]\",\"zdd_s/z_rR[0]\",\"zdd_s/z_rR[1]\",\"zdd_s/z_rR[2]\",\"zdd_s/z_rR[3]\",\"zdd_s/z_rR[4]\",\"zdd_s/z_rR[5]\",\"zdd_s/z_rR[6]\",\"zdd_s/z_rR[7]\",\"zdd_s/z_rR[8]\",\"zdd_s/z_rR[9]\",\"zdd_s/z_rR[10]\",\"zdd_s/z_rR[11]\",\"zdd_s/z_rR[12]\",\"zdd_s/z_rR[13]\",\"zdd_s/M_x[0]\",\"zdd_s/M_x[1]\",\"zdd_s/M_x[2]\",\"zdd_s/M_x[3]\",\"zdd_s/M_x[4]\",\"zdd_s/M_x[5]\",\"zdd_s/M_x[6]\",\"zdd_s/M_x[7]\",\"zdd_s/M_x[8]\",\"zdd_s/M_x[9]\",\"zdd_s/M_x[10]\",\"zdd_s/M_x[11]\",\"zdd_s/M_x[12]\",\"zdd_s/M_x[13]\",\"Delta_L/z_rL[0]\",\"Delta_L/z_rL[1]\",\"Delta_L/z_rL[2]\",\"Delta_L/z_rL[3]\",\"Delta_L/z_rL[4]\",\"Delta_L/z_rL[5]\",\"Delta_L/z_rL[6]\",\"Delta_L/z_rL[7]\",\"Delta_L/z_rL[8]\",\"Delta_L/z_rL[9]\",\"Delta_L/z_rL[10]\",\"Delta_L/z_rL[11]\",\"Delta_L/z_rL[12]\",\"Delta_L/z_rL[13]\",\"Delta_L/z_rR[0]\",\"Delta_L/z_rR[1]\",\"Delta_L/z_rR[2]\",\"Delta_L/z_rR[3]\",\"Delta_L/z_rR[4]\",\"Delta_L/z_rR[5]\",\"Delta_L/z_rR[6]\",\"Delta_L/z_rR[7]\",\"Delta_L/z_rR[8]\",\"Delta_L/z_rR[9]\",\"Delta_L/z_rR[10]\",\"Delta_L/z_rR[11]\",\"Delta_L/z_rR[12]\",\"Delta_L/z_rR[13]\",\"Delta_L/M_x[0]\",\"Delta_L/M_x[1]\",\"Delta_L/M_x[2]\",\"Delta_L/M_x[3]\",\"Delta_L/M_x[4]\",\"Delta_L/M_x[5]\",\"Delta_L/M_x[6]\",\"Delta_L/M_x[7]\",\"Delta_L/M_x[8]\",\"Delta_L/M_x[9]\",\"Delta_L/M_x[10]\",\"Delta_L/M_x[11]\",\"Delta_L/M_x[12]\",\"Delta_L/M_x[13]\",\"Delta_R/z_rL[0]\",\"Delta_R/z_rL[1]\",\"Delta_R/z_rL[2]\",\"Delta_R/z_rL[3]\",\"Delta_R/z_rL[4]\",\"Delta_R/z_rL[5]\",\"Delta_R/z_rL[6]\",\"Delta_R/z_rL[7]\",\"Delta_R/z_rL[8]\",\"Delta_R/z_rL[9]\",\"Delta_R/z_rL[10]\",\"Delta_R/z_rL[11]\",\"Delta_R/z_rL[12]\",\"Delta_R/z_rL[13]\",\"Delta_R/z_rR[0]\",\"Delta_R/z_rR[1]\",\"Delta_R/z_rR[2]\",\"Delta_R/z_rR[3]\",\"Delta_R/z_rR[4]\",\"Delta_R/z_rR[5]\",\"Delta_R/z_rR[6]\",\"Delta_R/z_rR[7]\",\"Delta_R/z_rR[8]\",\"Delta_R/z_rR[9]\",\"Delta_R/z_rR[10]\",\"Delta_R/z_rR[11]\",\"Delta_R/z_rR[12]\",\"Delta_R/z_rR[13]\",\"Delta_R/M_x[0]\",\"Delta_R/M_x[1]\",\"Delta_R/M_x[2]\",\"Delta_R/M_x[3]\",\"Delta_R/M_x[4]\",\"Delta_R/M_x[5]\",\"Delta_R/M_x[6]\",\"Delta_R/M_x[7]\",\"Delta_R/M_x[8]\",\"Delta_R/M_x[9]\",\"Delta_R/M_x[10]\",\"Delta_R/M_x[11]\",\"Delta_R/M_x[12]\",\"Delta_R/M_x[13]\",\"F_L/z_rL[0]\",\"F_L/z_rL[1]\",\"F_L/z_rL[2]\",\"F_L/z_rL[3]\",\"F_L/z_rL[4]\",\"F_L/z_rL[5]\",\"F_L/z_rL[6]\",\"F_L/z_rL[7]\",\"F_L/z_rL[8]\",\"F_L/z_rL[9]\",\"F_L/z_rL[10]\",\"F_L/z_rL[11]\",\"F_L/z_rL[12]\",\"F_L/z_rL[13]\",\"F_L/z_rR[0]\",\"F_L/z_rR[1]\",\"F_L/z_rR[2]\",\"F_L/z_rR[3]\",\"F_L/z_rR[4]\",\"F_L/z_rR[5]\",\"F_L/z_rR[6]\",\"F_L/z_rR[7]\",\"F_L/z_rR[8]\",\"F_L/z_rR[9]\",\"F_L/z_rR[10]\",\"F_L/z_rR[11]\",\"F_L/z_rR[12]\",\"F_L/z_rR[13]\",\"F_L/M_x[0]\",\"F_L/M_x[1]\",\"F_L/M_x[2]\",\"F_L/M_x[3]\",\"F_L/M_x[4]\",\"F_L/M_x[5]\",\"F_L/M_x[6]\",\"F_L/M_x[7]\",\"F_L/M_x[8]\",\"F_L/M_x[9]\",\"F_L/M_x[10]\",\"F_L/M_x[11]\",\"F_L/M_x[12]\",\"F_L/M_x[13]\",\"F_R/z_rL[0]\",\"F_R/z_rL[1]\",\"F_R/z_rL[2]\",\"F_R/z_rL[3]\",\"F_R/z_rL[4]\",\"F_R/z_rL[5]\",\"F_R/z_rL[6]\",\"F_R/z_rL[7]\",\"F_R/z_rL[8]\",\"F_R/z_rL[9]\",\"F_R/z_rL[10]\",\"F_R/z_rL[11]\",\"F_R/z_rL[12]\",\"F_R/z_rL[13]\",\"F_R/z_rR[0]\",\"F_R/z_rR[1]\",\"F_R/z_rR[2]\",\"F_R/z_rR[3]\",\"F_R/z_rR[4]\",\"F_R/z_rR[5]\",\"F_R/z_rR[6]\",\"F_R/z_rR[7]\",\"F_R/z_rR[8]\",\"F_R/z_rR[9]\",\"F_R/z_rR[10]\",\"F_R/z_rR[11]\",\"F_R/z_rR[12]\",\"F_R/z_rR[13]\",\"F_R/M_x[0]\",\"F_R/M_x[1]\",\"F_R/M_x[2]\",\"F_R/M_x[3]\",\"F_R/M_x[4]\",\"F_R/M_x[5]\",\"F_R/M_x[6]\",\"F_R/M_x[7]\",\"F_R/M_x[8]\",\"F_R/M_x[9]\",\"F_R/M_x[10]\",\"F_R/M_x[11]\",\"F_R/M_x[12]\",\"F_R/M_x[13]\",\"F_tL/z_rL[0]\",\"F_tL/z_rL[1]\",\"F_tL/z_rL[2]\",\"F_tL/z_rL[3]\",\"F_tL/z_rL[4]\",\"F_tL/z_rL[5]\",\"F_tL/z_rL[6]\",\"F_tL/z_rL[7]\",\"F_tL/z_rL[8]\",\"F_tL/z_rL[9]\",\"F_tL/z_rL[10]\",\"F_tL/z_rL[11]\",\"F_tL/z_rL[12]\",\"F_tL/z_rL[13]\",\"F_tL/z_rR[0]\",\"F_tL/z_rR[1]\",\"F_tL/z_rR[2]\",\"F_tL/z_rR[3]\",\"F_tL/z_rR[4]\",\"F_tL/z_rR[5]\",\"F_tL/z_rR[6]\",\"F_tL/z_rR[7]\",\"F_tL/z_rR[8]\",\"F_tL/z_rR[9]\",\"F_tL/z_rR[10]\",\"F_tL/z_rR[11]\",\"F_tL/z_rR[12]\",\"F_tL/z_rR[13]\",\"F_tL/M_x[0]\",\"F_tL/M_x[1]\",\"F_tL/M_x[2]\",\"F_tL/M_x[3]\",\"F_tL/M_x[4]\",\"F_tL/M_x[5]\",\"F_tL/M_x[6]\",\"F_tL/M_x[7]\",\"F_tL/M_x[8]\",\"F_tL/M_x[9]\",\"F_tL/M_x[10]\",\"F_tL/M_x[11]\",\"F_tL/M_x[12]\",\"F_tL/M_x[13]\",\"F_tR/z_rL[0]\",\"F_tR/z_rL[1]\",\"F_tR/z_rL[2]\",\"F_tR/z_rL[3]\",\"F_tR/z_rL[4]\",\"F_tR/z_rL[5]\",\"F_tR/z_rL[6]\",\"F_tR/z_rL[7]\",\"F_tR/z_rL[8]\",\"F_tR/z_rL[9]\",\"F_tR/z_rL[10]\",\"F_tR/z_rL[11]\",\"F_tR/z_rL[12]\",\"F_tR/z_rL[13]\",\"F_tR/z_rR[0]\",\"F_tR/z_rR[1]\",\"F_tR/z_rR[2]\",\"F_tR/z_rR[3]\",\"F_tR/z_rR[4]\",\"F_tR/z_rR[5]\",\"F_tR/z_rR[6]\",\"F_tR/z_rR[7]\",\"F_tR/z_rR[8]\",\"F_tR/z_rR[9]\",\"F_tR/z_rR[10]\",\"F_tR/z_rR[11]\",\"F_tR/z_rR[12]\",\"F_tR/z_rR[13]\",\"F_tR/M_x[0]\",\"F_tR/M_x[1]\",\"F_tR/M_x[2]\",\"F_tR/M_x[3]\",\"F_tR/M_x[4]\",\"F_tR/M_x[5]\",\"F_tR/M_x[6]\",\"F_tR/M_x[7]\",\"F_tR/M_x[8]\",\"F_tR/M_x[9]\",\"F_tR/M_x[10]\",\"F_tR/M_x[11]\",\"F_tR/M_x[12]\",\"F_tR/M_x[13]\"]}"
    ",{\"name\":\"layout\",\"symbol\":\"hisnet_half_car_p3q2_layout\",\"num_inputs\":0,\"num_outputs\":3,\"operations\":0,\"inputs\":[],\"outputs\":[\"deg_p\",\"deg_q\",\"deg_den\"]}"
    "]}";

}  // namespace
}  // namespace hisnet::generated::half_car_p3q2

extern "C" int hisnet_half_car_p3q2_abi_version() noexcept { return 1; }
extern "C" const char* hisnet_half_car_p3q2_spec_hash() noexcept { return hisnet::generated::half_car_p3q2::kSpecHash; }
extern "C" const char* hisnet_half_car_p3q2_metadata() noexcept { return hisnet::generated::half_car_p3q2::kMetadata; }

// in[0] = m_s
// in[1] = I_r
// in[2] = m_uL
// in[3] = m_uR
// in[4] = l_L
// in[5] = l_R
// in[6] = k_L
// in[7] = k_R
// in[8] = k_tL
// in[9] = k_tR
// in[10] = c_tL
// in[11] = c_tR
// in[12] = A_u
// in[13] = A_l
// in[14] = R_u
// in[15] = R_l
// in[16] = A_P0
// in[17] = A_P1
// in[18] = A_P2
// in[19] = A_P3
// in[20] = A_Q0
// in[21] = A_Q1
// in[22] = A_Q2
// in[23] = B_P0
// in[24] = B_P1
// in[25] = B_P2
// in[26] = B_P3
// in[27] = B_Q0
// in[28] = B_Q1
// in[29] = B_Q2
// out[0] = den[0]
// out[1] = den[1]
// out[2] = den[2]
// out[3] = den[3]
// out[4] = den[4]
// out[5] = den[5]
// out[6] = den[6]
// out[7] = den[7]
// out[8] = den[8]
// out[9] = den[9]
// out[10] = den[10]
// out[11] = den[11]
// out[12] = den[12]
// out[13] = z_s/z_rL[0]
// out[14] = z_s/z_rL[1]
// out[15] = z_s/z_rL[2]
// out[16] = z_s/z_rL[3]
// out[17] = z_s/z_rL[4]
// out[18] = z_s/z_rL[5]
// out[19] = z_s/z_rL[6]
// out[20] = z_s/z_rL[7]
// out[21] = z_s/z_rL[8]
// out[22] = z_s/z_rL[9]
// out[23] = z_s/z_rL[10]
// out[24] = z_s/z_rL[11]
// out[25] = z_s/z_rL[12]
// out[26] = z_s/z_rL[13]
// out[27] = z_s/z_rR[0]
// out[28] = z_s/z_rR[1]
// out[29] = z_s/z_rR[2]
// out[30] = z_s/z_rR[3]
// out[31] = z_s/z_rR[4]
// out[32] = z_s/z_rR[5]
// out[33] = z_s/z_rR[6]
// out[34] = z_s/z_rR[7]
// out[35] = z_s/z_rR[8]
// out[36] = z_s/z_rR[9]
// out[37] = z_s/z_rR[10]
// out[38] = z_s/z_rR[11]
// out[39] = z_s/z_rR[12]
// out[40] = z_s/z_rR[13]
// out[41] = z_s/M_x[0]
// out[42] = z_s/M_x[1]
// out[43] = z_s/M_x[2]
// out[44] = z_s/M_x[3]
// out[45] = z_s/M_x[4]
// out[46] = z_s/M_x[5]
// out[47] = z_s/M_x[6]
// out[48] = z_s/M_x[7]
// out[49] = z_s/M_x[8]
// out[50] = z_s/M_x[9]
// out[51] = z_s/M_x[10]
// out[52] = z_s/M_x[11]
// out[53] = z_s/M_x[12]
// out[54] = z_s/M_x[13]
// out[55] = theta/z_rL[0]
// out[56] = theta/z_rL[1]
// out[57] = theta/z_rL[2]
// out[58] = theta/z_rL[3]
// out[59] = theta/z_rL[4]
// out[60] = theta/z_rL[5]
// out[61] = theta/z_rL[6]
// out[62] = theta/z_rL[7]
// out[63] = theta/z_rL[8]
// out[64] = theta/z_rL[9]
// out[65] = theta/z_rL[10]
// out[66] = theta/z_rL[11]
// out[67] = theta/z_rL[12]
// out[68] = theta/z_rL[13]
// out[69] = theta/z_rR[0]
// out[70] = theta/z_rR[1]
// out[71] = theta/z_rR[2]
// out[72] = theta/z_rR[3]
// out[73] = theta/z_rR[4]
// out[74] = theta/z_rR[5]
// out[75] = theta/z_rR[6]
// out[76] = theta/z_rR[7]
// out[77] = theta/z_rR[8]
// out[78] = theta/z_rR[9]
// out[79] = theta/z_rR[10]
// out[80] = theta/z_rR[11]
// out[81] = theta/z_rR[12]
// out[82] = theta/z_rR[13]
// out[83] = theta/M_x[0]
// out[84] = theta/M_x[1]
// out[85] = theta/M_x[2]
// out[86] = theta/M_x[3]
// out[87] = theta/M_x[4]
// out[88] = theta/M_x[5]
// out[89] = theta/M_x[6]
// out[90] = theta/M_x[7]
// out[91] = theta/M_x[8]
// out[92] = theta/M_x[9]
// out[93] = theta/M_x[10]
// out[94] = theta/M_x[11]
// out[95] = theta/M_x[12]
// out[96] = theta/M_x[13]
// out[97] = zdd_s/z_rL[0]
// out[98] = zdd_s/z_rL[1]
// out[99] = zdd_s/z_rL[2]
// out[100] = zdd_s/z_rL[3]
// out[101] = zdd_s/z_rL[4]
// out[102] = zdd_s/z_rL[5]
// out[103] = zdd_s/z_rL[6]
// out[104] = zdd_s/z_rL[7]
// out[105] = zdd_s/z_rL[8]
// out[106] = zdd_s/z_rL[9]
// out[107] = zdd_s/z_rL[10]
// out[108] = zdd_s/z_rL[11]
// out[109] = zdd_s/z_rL[12]
// out[110] = zdd_s/z_rL[13]
// out[111] = zdd_s/z_rR[0]
// out[112] = zdd_s/z_rR[1]
// out[113] = zdd_s/z_rR[2]
// out[114] = zdd_s/z_rR[3]
// out[115] = zdd_s/z_rR[4]
// out[116] = zdd_s/z_rR[5]
// out[117] = zdd_s/z_rR[6]
// out[118] = zdd_s/z_rR[7]
// out[119] = zdd_s/z_rR[8]
// out[120] = zdd_s/z_rR[9]
// out[121] = zdd_s/z_rR[10]
// out[122] = zdd_s/z_rR[11]
// out[123] = zdd_s/z_rR[12]
// out[124] = zdd_s/z_rR[13]
// out[125] = zdd_s/M_x[0]
// out[126] = zdd_s/M_x[1]
// out[127] = zdd_s/M_x[2]
// out[128] = zdd_s/M_x[3]
// out[129] = zdd_s/M_x[4]
// out[130] = zdd_s/M_x[5]
// out[131] = zdd_s/M_x[6]
// out[132] = zdd_s/M_x[7]
// out[133] = zdd_s/M_x[8]
// out[134] = zdd_s/M_x[9]
// out[135] = zdd_s/M_x[10]
// out[136] = zdd_s/M_x[11]
// out[137] = zdd_s/M_x[12]
// out[138] = zdd_s/M_x[13]
// out[139] = Delta_L/z_rL[0]
// out[140] = Delta_L/z_rL[1]
// out[141] = Delta_L/z_rL[2]
// out[142] = Delta_L/z_rL[3]
// out[143] = Delta_L/z_rL[4]
// out[144] = Delta_L/z_rL[5]
// out[145] = Delta_L/z_rL[6]
// out[146] = Delta_L/z_rL[7]
// out[147] = Delta_L/z_rL[8]
// out[148] = Delta_L/z_rL[9]
// out[149] = Delta_L/z_rL[10]
// out[150] = Delta_L/z_rL[11]
// out[151] = Delta_L/z_rL[12]
// out[152] = Delta_L/z_rL[13]
// out[153] = Delta_L/z_rR[0]
// out[154] = Delta_L/z_rR[1]
// out[155] = Delta_L/z_rR[2]
// out[156] = Delta_L/z_rR[3]
// out[157] = Delta_L/z_rR[4]
// out[158] = Delta_L/z_rR[5]
// out[159] = Delta_L/z_rR[6]
// out[160] = Delta_L/z_rR[7]
// out[161] = Delta_L/z_rR[8]
// out[162] = Delta_L/z_rR[9]
// out[163] = Delta_L/z_rR[10]
// out[164] = Delta_L/z_rR[11]
// out[165] = Delta_L/z_rR[12]
// out[166] = Delta_L/z_rR[13]
// out[167] = Delta_L/M_x[0]
// out[168] = Delta_L/M_x[1]
// out[169] = Delta_L/M_x[2]
// out[170] = Delta_L/M_x[3]
// out[171] = Delta_L/M_x[4]
// out[172] = Delta_L/M_x[5]
// out[173] = Delta_L/M_x[6]
// out[174] = Delta_L/M_x[7]
// out[175] = Delta_L/M_x[8]
// out[176] = Delta_L/M_x[9]
// out[177] = Delta_L/M_x[10]
// out[178] = Delta_L/M_x[11]
// out[179] = Delta_L/M_x[12]
// out[180] = Delta_L/M_x[13]
// out[181] = Delta_R/z_rL[0]
// out[182] = Delta_R/z_rL[1]
// out[183] = Delta_R/z_rL[2]
// out[184] = Delta_R/z_rL[3]
// out[185] = Delta_R/z_rL[4]
// out[186] = Delta_R/z_rL[5]
// out[187] = Delta_R/z_rL[6]
// out[188] = Delta_R/z_rL[7]
// out[189] = Delta_R/z_rL[8]
// out[190] = Delta_R/z_rL[9]
// out[191] = Delta_R/z_rL[10]
// out[192] = Delta_R/z_rL[11]
// out[193] = Delta_R/z_rL[12]
// out[194] = Delta_R/z_rL[13]
// out[195] = Delta_R/z_rR[0]
// out[196] = Delta_R/z_rR[1]
// out[197] = Delta_R/z_rR[2]
// out[198] = Delta_R/z_rR[3]
// out[199] = Delta_R/z_rR[4]
// out[200] = Delta_R/z_rR[5]
// out[201] = Delta_R/z_rR[6]
// out[202] = Delta_R/z_rR[7]
// out[203] = Delta_R/z_rR[8]
// out[204] = Delta_R/z_rR[9]
// out[205] = Delta_R/z_rR[10]
// out[206] = Delta_R/z_rR[11]
// out[207] = Delta_R/z_rR[12]
// out[208] = Delta_R/z_rR[13]
// out[209] = Delta_R/M_x[0]
// out[210] = Delta_R/M_x[1]
// out[211] = Delta_R/M_x[2]
// out[212] = Delta_R/M_x[3]
// out[213] = Delta_R/M_x[4]
// out[214] = Delta_R/M_x[5]
// out[215] = Delta_R/M_x[6]
// out[216] = Delta_R/M_x[7]
// out[217] = Delta_R/M_x[8]
// out[218] = Delta_R/M_x[9]
// out[219] = Delta_R/M_x[10]
// out[220] = Delta_R/M_x[11]
// out[221] = Delta_R/M_x[12]
// out[222] = Delta_R/M_x[13]
// out[223] = F_L/z_rL[0]
// out[224] = F_L/z_rL[1]
// out[225] = F_L/z_rL[2]
// out[226] = F_L/z_rL[3]
// out[227] = F_L/z_rL[4]
// out[228] = F_L/z_rL[5]
// out[229] = F_L/z_rL[6]
// out[230] = F_L/z_rL[7]
// out[231] = F_L/z_rL[8]
// out[232] = F_L/z_rL[9]
// out[233] = F_L/z_rL[10]
// out[234] = F_L/z_rL[11]
// out[235] = F_L/z_rL[12]
// out[236] = F_L/z_rL[13]
// out[237] = F_L/z_rR[0]
// out[238] = F_L/z_rR[1]
// out[239] = F_L/z_rR[2]
// out[240] = F_L/z_rR[3]
// out[241] = F_L/z_rR[4]
// out[242] = F_L/z_rR[5]
// out[243] = F_L/z_rR[6]
// out[244] = F_L/z_rR[7]
// out[245] = F_L/z_rR[8]
// out[246] = F_L/z_rR[9]
// out[247] = F_L/z_rR[10]
// out[248] = F_L/z_rR[11]
// out[249] = F_L/z_rR[12]
// out[250] = F_L/z_rR[13]
// out[251] = F_L/M_x[0]
// out[252] = F_L/M_x[1]
// out[253] = F_L/M_x[2]
// out[254] = F_L/M_x[3]
// out[255] = F_L/M_x[4]
// out[256] = F_L/M_x[5]
// out[257] = F_L/M_x[6]
// out[258] = F_L/M_x[7]
// out[259] = F_L/M_x[8]
// out[260] = F_L/M_x[9]
// out[261] = F_L/M_x[10]
// out[262] = F_L/M_x[11]
// out[263] = F_L/M_x[12]
// out[264] = F_L/M_x[13]
// out[265] = F_R/z_rL[0]
// out[266] = F_R/z_rL[1]
// out[267] = F_R/z_rL[2]
// out[268] = F_R/z_rL[3]
// out[269] = F_R/z_rL[4]
// out[270] = F_R/z_rL[5]
// out[271] = F_R/z_rL[6]
// out[272] = F_R/z_rL[7]
// out[273] = F_R/z_rL[8]
// out[274] = F_R/z_rL[9]
// out[275] = F_R/z_rL[10]
// out[276] = F_R/z_rL[11]
// out[277] = F_R/z_rL[12]
// out[278] = F_R/z_rL[13]
// out[279] = F_R/z_rR[0]
// out[280] = F_R/z_rR[1]
// out[281] = F_R/z_rR[2]
// out[282] = F_R/z_rR[3]
// out[283] = F_R/z_rR[4]
// out[284] = F_R/z_rR[5]
// out[285] = F_R/z_rR[6]
// out[286] = F_R/z_rR[7]
// out[287] = F_R/z_rR[8]
// out[288] = F_R/z_rR[9]
// out[289] = F_R/z_rR[10]
// out[290] = F_R/z_rR[11]
// out[291] = F_R/z_rR[12]
// out[292] = F_R/z_rR[13]
// out[293] = F_R/M_x[0]
// out[294] = F_R/M_x[1]
// out[295] = F_R/M_x[2]
// out[296] = F_R/M_x[3]
// out[297] = F_R/M_x[4]
// out[298] = F_R/M_x[5]
// out[299] = F_R/M_x[6]
// out[300] = F_R/M_x[7]
// out[301] = F_R/M_x[8]
// out[302] = F_R/M_x[9]
// out[303] = F_R/M_x[10]
// out[304] = F_R/M_x[11]
// out[305] = F_R/M_x[12]
// out[306] = F_R/M_x[13]
// out[307] = F_tL/z_rL[0]
// out[308] = F_tL/z_rL[1]
// out[309] = F_tL/z_rL[2]
// out[310] = F_tL/z_rL[3]
// out[311] = F_tL/z_rL[4]
// out[312] = F_tL/z_rL[5]
// out[313] = F_tL/z_rL[6]
// out[314] = F_tL/z_rL[7]
// out[315] = F_tL/z_rL[8]
// out[316] = F_tL/z_rL[9]
// out[317] = F_tL/z_rL[10]
// out[318] = F_tL/z_rL[11]
// out[319] = F_tL/z_rL[12]
// out[320] = F_tL/z_rL[13]
// out[321] = F_tL/z_rR[0]
// out[322] = F_tL/z_rR[1]
// out[323] = F_tL/z_rR[2]
// out[324] = F_tL/z_rR[3]
// out[325] = F_tL/z_rR[4]
// out[326] = F_tL/z_rR[5]
// out[327] = F_tL/z_rR[6]
// out[328] = F_tL/z_rR[7]
// out[329] = F_tL/z_rR[8]
// out[330] = F_tL/z_rR[9]
// out[331] = F_tL/z_rR[10]
// out[332] = F_tL/z_rR[11]
// out[333] = F_tL/z_rR[12]
// out[334] = F_tL/z_rR[13]
// out[335] = F_tL/M_x[0]
// out[336] = F_tL/M_x[1]
// out[337] = F_tL/M_x[2]
// out[338] = F_tL/M_x[3]
// out[339] = F_tL/M_x[4]
// out[340] = F_tL/M_x[5]
// out[341] = F_tL/M_x[6]
// out[342] = F_tL/M_x[7]
// out[343] = F_tL/M_x[8]
// out[344] = F_tL/M_x[9]
// out[345] = F_tL/M_x[10]
// out[346] = F_tL/M_x[11]
// out[347] = F_tL/M_x[12]
// out[348] = F_tL/M_x[13]
// out[349] = F_tR/z_rL[0]
// out[350] = F_tR/z_rL[1]
// out[351] = F_tR/z_rL[2]
// out[352] = F_tR/z_rL[3]
// out[353] = F_tR/z_rL[4]
// out[354] = F_tR/z_rL[5]
// out[355] = F_tR/z_rL[6]
// out[356] = F_tR/z_rL[7]
// out[357] = F_tR/z_rL[8]
// out[358] = F_tR/z_rL[9]
// out[359] = F_tR/z_rL[10]
// out[360] = F_tR/z_rL[11]
// out[361] = F_tR/z_rL[12]
// out[362] = F_tR/z_rL[13]
// out[363] = F_tR/z_rR[0]
// out[364] = F_tR/z_rR[1]
// out[365] = F_tR/z_rR[2]
// out[366] = F_tR/z_rR[3]
// out[367] = F_tR/z_rR[4]
// out[368] = F_tR/z_rR[5]
// out[369] = F_tR/z_rR[6]
// out[370] = F_tR/z_rR[7]
// out[371] = F_tR/z_rR[8]
// out[372] = F_tR/z_rR[9]
// out[373] = F_tR/z_rR[10]
// out[374] = F_tR/z_rR[11]
// out[375] = F_tR/z_rR[12]
// out[376] = F_tR/z_rR[13]
// out[377] = F_tR/M_x[0]
// out[378] = F_tR/M_x[1]
// out[379] = F_tR/M_x[2]
// out[380] = F_tR/M_x[3]
// out[381] = F_tR/M_x[4]
// out[382] = F_tR/M_x[5]
// out[383] = F_tR/M_x[6]
// out[384] = F_tR/M_x[7]
// out[385] = F_tR/M_x[8]
// out[386] = F_tR/M_x[9]
// out[387] = F_tR/M_x[10]
// out[388] = F_tR/M_x[11]
// out[389] = F_tR/M_x[12]
// out[390] = F_tR/M_x[13]
// Split into 11 parts of at most 1000 operations.
namespace hisnet::generated::half_car_p3q2 {
namespace {

[[gnu::noinline]] void tf_part0(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t0 = w[0] = in[12] * in[12] * in[14] + in[13] * in[13] * in[15];
  w[1] = in[6] + in[7];
  w[2] = t0 + t0;
  const double t3 = w[3] = in[6] * in[4];
  const double t4 = w[4] = t0 * in[4];
  const double t5 = w[5] = in[7] * in[5];
  const double t6 = w[6] = t0 * in[5];
  w[7] = t3 - t5;
  w[8] = t4 - t6;
  const double t9 = w[9] = in[12] - in[13];
  const double t10 = in[4] * in[4];
  const double t11 = in[5] * in[5];
  w[10] = in[6] * t10 + in[7] * t11;
  w[11] = t0 * t10 + t0 * t11;
  w[12] = in[4] * in[12] + in[5] * in[13];
  w[13] = in[4] * in[13] + in[5] * in[12];
  const double t16 = w[14] = in[6] + in[8];
  const double t17 = w[15] = t0 + in[10];
  const double t18 = w[16] = in[7] + in[9];
  const double t19 = w[17] = t0 + in[11];
  w[18] = in[16] * t9;
  w[19] = in[17] * t9;
  w[20] = in[18] * t9;
  w[21] = in[19] * t9;
  const double t24 = in[12] * in[4] + in[13] * in[5];
  const double t25 = w[22] = in[16] * t24;
  const double t26 = w[23] = in[17] * t24;
  const double t27 = w[24] = in[18] * t24;
  const double t28 = w[25] = in[19] * t24;
  const double t29 = w[26] = in[16] * in[12];
  const double t30 = w[27] = in[17] * in[12];
  const double t31 = w[28] = in[18] * in[12];
  const double t32 = w[29] = in[19] * in[12];
  const double t33 = w[30] = in[16] * in[13];
  const double t34 = w[31] = in[17] * in[13];
  const double t35 = w[32] = in[18] * in[13];
  const double t36 = w[33] = in[19] * in[13];
  w[34] = in[23] * t9;
  w[35] = in[24] * t9;
  w[36] = in[25] * t9;
  w[37] = in[26] * t9;
  const double t41 = in[13] * in[4] + in[12] * in[5];
  const double t42 = w[38] = in[23] * t41;
  const double t43 = w[39] = in[24] * t41;
  const double t44 = w[40] = in[25] * t41;
  const double t45 = w[41] = in[26] * t41;
  const double t46 = w[42] = in[23] * in[13];
  const double t47 = w[43] = in[24] * in[13];
  const double t48 = w[44] = in[25] * in[13];
  const double t49 = w[45] = in[26] * in[13];
  const double t50 = w[46] = in[23] * in[12];
  const double t51 = w[47] = in[24] * in[12];
  const double t52 = w[48] = in[25] * in[12];
  const double t53 = w[49] = in[26] * in[12];
  const double t54 = w[50] = in[20] * in[27];
  const double t55 = w[51] = in[20] * in[28] + in[21] * in[27];
  const double t56 = w[52] = in[20] * in[29] + in[21] * in[28] + in[22] * in[27];
  const double t57 = w[53] = in[21] * in[29] + in[22] * in[28];
  const double t58 = w[54] = in[22] * in[29];
  const double t59 = w[55] = in[3] * t58;
  const double t60 = w[56] = t33 * in[27];
  const double t61 = w[57] = t33 * in[28] + t34 * in[27];
  const double t62 = w[58] = t33 * in[29] + t34 * in[28] + t35 * in[27];
  const double t63 = w[59] = t34 * in[29] + t35 * in[28] + t36 * in[27];
  const double t64 = w[60] = t35 * in[29] + t36 * in[28];
  const double t65 = w[61] = t36 * in[29];
  const double t66 = w[62] = in[20] * t50;
  const double t67 = w[63] = in[20] * t51 + in[21] * t50;
  const double t68 = w[64] = in[20] * t52 + in[21] * t51 + in[22] * t50;
  const double t69 = w[65] = in[20] * t53 + in[21] * t52 + in[22] * t51;
  const double t70 = w[66] = in[21] * t53 + in[22] * t52;
  const double t71 = w[67] = in[22] * t53;
  const double t72 = w[68] = t18 * t54 + in[13] * t60 + in[12] * t66;
  const double t73 = w[69] = t18 * t55 + t19 * t54 + in[13] * t61 + in[12] * t67;
  const double t74 = w[70] = t18 * t56 + t19 * t55 + in[3] * t54 + in[13] * t62 + in[12] * t68;
  const double t75 = w[71] = t18 * t57 + t19 * t56 + in[3] * t55 + in[13] * t63 + in[12] * t69;
  const double t76 = w[72] = t18 * t58 + t19 * t57 + in[3] * t56 + in[13] * t64 + in[12] * t70;
  const double t77 = w[73] = t19 * t58 + in[3] * t57 + in[13] * t65 + in[12] * t71;
  const double t78 = w[74] = in[2] * t59;
  const double t79 = w[75] = t29 * in[27];
  const double t80 = w[76] = t29 * in[28] + t30 * in[27];
  const double t81 = w[77] = t29 * in[29] + t30 * in[28] + t31 * in[27];
  const double t82 = w[78] = t30 * in[29] + t31 * in[28] + t32 * in[27];
  const double t83 = w[79] = t31 * in[29] + t32 * in[28];
  const double t84 = w[80] = t32 * in[29];
  const double t85 = w[81] = in[3] * t84;
  const double t86 = w[82] = t29 * t50 - t33 * t46;
  const double t87 = w[83] = t29 * t51 + t30 * t50 - (t33 * t47 + t34 * t46);
  const double t88 = w[84] = t29 * t52 + t30 * t51 + t31 * t50 - (t33 * t48 + t34 * t47 + t35 * t46);
  const double t89 = w[85] = t29 * t53 + t30 * t52 + t31 * t51 + t32 * t50 - (t33 * t49 + t34 * t48 + t35 * t47 + t36 * t46);
  const double t90 = w[86] = t30 * t53 + t31 * t52 + t32 * t51 - (t34 * t49 + t35 * t48 + t36 * t47);
  const double t91 = w[87] = t31 * t53 + t32 * t52 - (t35 * t49 + t36 * t48);
  const double t92 = w[88] = t32 * t53 - t36 * t49;
  const double t93 = w[89] = in[12] * t86;
  const double t94 = w[90] = in[12] * t87;
  const double t95 = w[91] = in[12] * t88;
  const double t96 = w[92] = in[12] * t89;
  const double t97 = w[93] = in[12] * t90;
  const double t98 = w[94] = in[12] * t91;
  const double t99 = w[95] = in[12] * t92;
  const double t100 = w[96] = t18 * t79 + t93;
  const double t101 = w[97] = t18 * t80 + t19 * t79 + t94;
  const double t102 = w[98] = t18 * t81 + t19 * t80 + in[3] * t79 + t95;
  const double t103 = w[99] = t18 * t82 + t19 * t81 + in[3] * t80 + t96;
  const double t104 = w[100] = t18 * t83 + t19 * t82 + in[3] * t81 + t97;
  const double t105 = w[101] = t18 * t84 + t19 * t83 + in[3] * t82 + t98;
  const double t106 = w[102] = t19 * t84 + in[3] * t83 + t99;
  const double t107 = w[103] = in[20] * t46;
  const double t108 = w[104] = in[20] * t47 + in[21] * t46;
  const double t109 = w[105] = in[20] * t48 + in[21] * t47 + in[22] * t46;
  const double t110 = w[106] = in[20] * t49 + in[21] * t48 + in[22] * t47;
  const double t111 = w[107] = in[21] * t49 + in[22] * t48;
  const double t112 = w[108] = in[22] * t49;
  const double t113 = w[109] = in[3] * t112;
  const double t114 = w[110] = in[13] * t86;
  const double t115 = w[111] = in[13] * t87;
  const double t116 = w[112] = in[13] * t88;
  const double t117 = w[113] = in[13] * t89;
  const double t118 = w[114] = in[13] * t90;
  const double t119 = w[115] = in[13] * t91;
  const double t120 = w[116] = in[13] * t92;
  const double t121 = w[117] = t114 - t18 * t107;
  const double t122 = w[118] = t115 - (t18 * t108 + t19 * t107);
  const double t123 = w[119] = t116 - (t18 * t109 + t19 * t108 + in[3] * t107);
  const double t124 = w[120] = t117 - (t18 * t110 + t19 * t109 + in[3] * t108);
  const double t125 = w[121] = t118 - (t18 * t111 + t19 * t110 + in[3] * t109);
  const double t126 = w[122] = t119 - (t18 * t112 + t19 * t111 + in[3] * t110);
  const double t127 = w[123] = t120 - (t19 * t112 + in[3] * t111);
  w[124] = t16 * t72 + in[12] * t100 - in[13] * t121;
  w[125] = t16 * t73 + t17 * t72 + in[12] * t101 - in[13] * t122;
  w[126] = t16 * t74 + t17 * t73 + in[2] * t72 + in[12] * t102 - in[13] * t123;
  w[127] = t16 * t75 + t17 * t74 + in[2] * t73 + in[12] * t103 - in[13] * t124;
  w[128] = t16 * t76 + t17 * t75 + in[2] * t74 + in[12] * t104 - in[13] * t125;
  w[129] = t16 * t77 + t17 * t76 + in[2] * t75 + in[12] * t105 - in[13] * t126;
  w[130] = t16 * t59 + t17 * t77 + in[2] * t76 + in[12] * t106 - in[13] * t127;
  w[131] = t17 * t59 + in[2] * t77 + in[12] * t85 + in[13] * t113;
  w[132] = in[1] * t78;
  const double t137 = w[133] = t3 * t72;
  const double t138 = w[134] = t3 * t73 + t4 * t72;
  const double t139 = w[135] = t3 * t74 + t4 * t73;
  const double t140 = w[136] = t3 * t75 + t4 * t74;
  const double t141 = w[137] = t3 * t76 + t4 * t75;
  const double t142 = w[138] = t3 * t77 + t4 * t76;
  const double t143 = w[139] = t3 * t59 + t4 * t77;
  const double t144 = w[140] = t4 * t59;
  const double t145 = w[141] = t25 * in[27];
  const double t146 = w[142] = t25 * in[28] + t26 * in[27];
  const double t147 = w[143] = t25 * in[29] + t26 * in[28] + t27 * in[27];
  const double t148 = w[144] = t26 * in[29] + t27 * in[28] + t28 * in[27];
  const double t149 = w[145] = t27 * in[29] + t28 * in[28];
  const double t150 = w[146] = t28 * in[29];
  const double t151 = w[147] = in[3] * t150;
  const double t152 = w[148] = t33 * t42 - t25 * t50;
  const double t153 = w[149] = t33 * t43 + t34 * t42 - (t25 * t51 + t26 * t50);
  const double t154 = w[150] = t33 * t44 + t34 * t43 + t35 * t42 - (t25 * t52 + t26 * t51 + t27 * t50);
  const double t155 = w[151] = t33 * t45 + t34 * t44 + t35 * t43 + t36 * t42 - (t25 * t53 + t26 * t52 + t27 * t51 + t28 * t50);
  const double t156 = w[152] = t34 * t45 + t35 * t44 + t36 * t43 - (t26 * t53 + t27 * t52 + t28 * t51);
  const double t157 = w[153] = t35 * t45 + t36 * t44 - (t27 * t53 + t28 * t52);
  const double t158 = w[154] = t36 * t45 - t28 * t53;
  const double t159 = w[155] = in[12] * t152;
  const double t160 = w[156] = in[12] * t153;
  const double t161 = w[157] = in[12] * t154;
  const double t162 = w[158] = in[12] * t155;
  const double t163 = w[159] = in[12] * t156;
  const double t164 = w[160] = in[12] * t157;
  const double t165 = w[161] = in[12] * t158;
  const double t166 = w[162] = t18 * t145 - t5 * t60 - t159;
  const double t167 = w[163] = t18 * t146 + t19 * t145 - (t5 * t61 + t6 * t60) - t160;
  const double t168 = w[164] = t18 * t147 + t19 * t146 + in[3] * t145 - (t5 * t62 + t6 * t61) - t161;
  const double t169 = w[165] = t18 * t148 + t19 * t147 + in[3] * t146 - (t5 * t63 + t6 * t62) - t162;
  const double t170 = w[166] = t18 * t149 + t19 * t148 + in[3] * t147 - (t5 * t64 + t6 * t63) - t163;
  const double t171 = w[167] = t18 * t150 + t19 * t149 + in[3] * t148 - (t5 * t65 + t6 * t64) - t164;
  const double t172 = w[168] = t19 * t150 + in[3] * t149 - t6 * t65 - t165;
  const double t173 = w[169] = in[20] * t42;
  const double t174 = w[170] = in[20] * t43 + in[21] * t42;
  const double t175 = w[171] = in[20] * t44 + in[21] * t43 + in[22] * t42;
  const double t176 = w[172] = in[20] * t45 + in[21] * t44 + in[22] * t43;
  const double t177 = w[173] = in[21] * t45 + in[22] * t44;
  const double t178 = w[174] = in[22] * t45;
  const double t179 = w[175] = in[3] * t178;
  const double t180 = w[176] = in[13] * t152;
  const double t181 = w[177] = in[13] * t153;
  const double t182 = w[178] = in[13] * t154;
  const double t183 = w[179] = in[13] * t155;
  const double t184 = w[180] = in[13] * t156;
  const double t185 = w[181] = in[13] * t157;
  const double t186 = w[182] = in[13] * t158;
  const double t187 = w[183] = t18 * t173 - t5 * t66 + t180;
  const double t188 = w[184] = t18 * t174 + t19 * t173 - (t5 * t67 + t6 * t66) + t181;
  const double t189 = w[185] = t18 * t175 + t19 * t174 + in[3] * t173 - (t5 * t68 + t6 * t67) + t182;
  const double t190 = w[186] = t18 * t176 + t19 * t175 + in[3] * t174 - (t5 * t69 + t6 * t68) + t183;
  const double t191 = w[187] = t18 * t177 + t19 * t176 + in[3] * t175 - (t5 * t70 + t6 * t69) + t184;
  const double t192 = w[188] = t18 * t178 + t19 * t177 + in[3] * t176 - (t5 * t71 + t6 * t70) + t185;
  const double t193 = w[189] = t19 * t178 + in[3] * t177 - t6 * t71 + t186;
  w[190] = t137 + in[12] * t166 + in[13] * t187;
  w[191] = t138 + in[12] * t167 + in[13] * t188;
  w[192] = t139 + in[12] * t168 + in[13] * t189;
  w[193] = t140 + in[12] * t169 + in[13] * t190;
  w[194] = t141 + in[12] * t170 + in[13] * t191;
  w[195] = t142 + in[12] * t171 + in[13] * t192;
  w[196] = t143 + in[12] * t172 + in[13] * t193;
  w[197] = t144 + in[12] * t151 + in[13] * t179;
  const double t202 = w[198] = in[13] * t79 + in[12] * t107;
  const double t203 = w[199] = in[13] * t80 + in[12] * t108;
  const double t204 = w[200] = in[13] * t81 + in[12] * t109;
  const double t205 = w[201] = in[13] * t82 + in[12] * t110;
  const double t206 = w[202] = in[13] * t83 + in[12] * t111;
  const double t207 = w[203] = in[13] * t84 + in[12] * t112;
  const double t208 = w[204] = t5 * t54 + in[13] * t145 + in[12] * t173;
  const double t209 = w[205] = t5 * t55 + t6 * t54 + in[13] * t146 + in[12] * t174;
  const double t210 = w[206] = t5 * t56 + t6 * t55 + in[13] * t147 + in[12] * t175;
  const double t211 = w[207] = t5 * t57 + t6 * t56 + in[13] * t148 + in[12] * t176;
  const double t212 = w[208] = t5 * t58 + t6 * t57 + in[13] * t149 + in[12] * t177;
  const double t213 = w[209] = t6 * t58 + in[13] * t150 + in[12] * t178;
  w[210] = in[2] * t213;
  const double t215 = w[211] = t25 * t46 - t29 * t42;
  const double t216 = w[212] = t25 * t47 + t26 * t46 - (t29 * t43 + t30 * t42);
  const double t217 = w[213] = t25 * t48 + t26 * t47 + t27 * t46 - (t29 * t44 + t30 * t43 + t31 * t42);
  const double t218 = w[214] = t25 * t49 + t26 * t48 + t27 * t47 + t28 * t46 - (t29 * t45 + t30 * t44 + t31 * t43 + t32 * t42);
  const double t219 = w[215] = t26 * t49 + t27 * t48 + t28 * t47 - (t30 * t45 + t31 * t44 + t32 * t43);
  const double t220 = w[216] = t27 * t49 + t28 * t48 - (t31 * t45 + t32 * t44);
  const double t221 = w[217] = t28 * t49 - t32 * t45;
  const double t222 = w[218] = in[12] * t215;
  const double t223 = w[219] = in[12] * t216;
  const double t224 = w[220] = in[12] * t217;
  const double t225 = w[221] = in[12] * t218;
  const double t226 = w[222] = in[12] * t219;
  const double t227 = w[223] = in[12] * t220;
  const double t228 = w[224] = in[12] * t221;
  const double t229 = w[225] = t5 * t79 - t222;
  const double t230 = w[226] = t5 * t80 + t6 * t79 - t223;
  const double t231 = w[227] = t5 * t81 + t6 * t80 - t224;
  const double t232 = w[228] = t5 * t82 + t6 * t81 - t225;
  const double t233 = w[229] = t5 * t83 + t6 * t82 - t226;
  const double t234 = w[230] = t5 * t84 + t6 * t83 - t227;
  const double t235 = w[231] = t6 * t84 - t228;
  const double t236 = w[232] = in[13] * t215;
  const double t237 = w[233] = in[13] * t216;
  const double t238 = w[234] = in[13] * t217;
  const double t239 = w[235] = in[13] * t218;
  const double t240 = w[236] = in[13] * t219;
  const double t241 = w[237] = in[13] * t220;
  const double t242 = w[238] = in[13] * t221;
  const double t243 = w[239] = t5 * t107 + t236;
  const double t244 = w[240] = t5 * t108 + t6 * t107 + t237;
  const double t245 = w[241] = t5 * t109 + t6 * t108 + t238;
  const double t246 = w[242] = t5 * t110 + t6 * t109 + t239;
  const double t247 = w[243] = t5 * t111 + t6 * t110 + t240;
  const double t248 = w[244] = t5 * t112 + t6 * t111 + t241;
  const double t249 = w[245] = t6 * t112 + t242;
  w[246] = t3 * t202 - t16 * t208 - in[12] * t229 - in[13] * t243;
  w[247] = t3 * t203 + t4 * t202 - (t16 * t209 + t17 * t208) - in[12] * t230 - in[13] * t244;
  w[248] = t3 * t204 + t4 * t203 - (t16 * t210 + t17 * t209 + in[2] * t208) - in[12] * t231 - in[13] * t245;
  w[249] = t3 * t205 + t4 * t204 - (t16 * t211 + t17 * t210 + in[2] * t209) - in[12] * t232 - in[13] * t246;
  w[250] = t3 * t206 + t4 * t205 - (t16 * t212 + t17 * t211 + in[2] * t210) - in[12] * t233 - in[13] * t247;
  w[251] = t3 * t207 + t4 * t206 - (t16 * t213 + t17 * t212 + in[2] * t211) - in[12] * t234 - in[13] * t248;
  w[252] = t4 * t207 - (t17 * t213 + in[2] * t212) - in[12] * t235 - in[13] * t249;
  w[253] = in[2] * t151;
  w[254] = in[3] * t221;
  w[255] = t5 * t86 + t18 * t215;
  w[256] = t5 * t87 + t6 * t86 + (t18 * t216 + t19 * t215);
  w[257] = t5 * t88 + t6 * t87 + (t18 * t217 + t19 * t216 + in[3] * t215);
  w[258] = t5 * t89 + t6 * t88 + (t18 * t218 + t19 * t217 + in[3] * t216);
  w[259] = t5 * t90 + t6 * t89 + (t18 * t219 + t19 * t218 + in[3] * t217);
  w[260] = t5 * t91 + t6 * t90 + (t18 * t220 + t19 * t219 + in[3] * t218);
  w[261] = t5 * t92 + t6 * t91 + (t18 * t221 + t19 * t220 + in[3] * t219);
}

[[gnu::noinline]] void tf_part1(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t266 = w[262] = w[6] * w[88] + (w[17] * w[217] + in[3] * w[216]);
  const double t267 = w[263] = w[3] * w[96] - w[14] * w[162] - in[13] * w[255];
  const double t268 = w[264] = w[3] * w[97] + w[4] * w[96] - (w[14] * w[163] + w[15] * w[162]) - in[13] * w[256];
  const double t269 = w[265] = w[3] * w[98] + w[4] * w[97] - (w[14] * w[164] + w[15] * w[163] + in[2] * w[162]) - in[13] * w[257];
  const double t270 = w[266] = w[3] * w[99] + w[4] * w[98] - (w[14] * w[165] + w[15] * w[164] + in[2] * w[163]) - in[13] * w[258];
  const double t271 = w[267] = w[3] * w[100] + w[4] * w[99] - (w[14] * w[166] + w[15] * w[165] + in[2] * w[164]) - in[13] * w[259];
  const double t272 = w[268] = w[3] * w[101] + w[4] * w[100] - (w[14] * w[167] + w[15] * w[166] + in[2] * w[165]) - in[13] * w[260];
  const double t273 = w[269] = w[3] * w[102] + w[4] * w[101] - (w[14] * w[168] + w[15] * w[167] + in[2] * w[166]) - in[13] * w[261];
  const double t274 = w[270] = w[3] * w[81] + w[4] * w[102] - (w[14] * w[147] + w[15] * w[168] + in[2] * w[167]) - in[13] * t266;
  const double t275 = w[271] = w[4] * w[81] - (w[15] * w[147] + in[2] * w[168]) - in[13] * w[254];
  const double t276 = w[10] * w[126] + w[11] * w[125] + in[1] * w[124] - (w[3] * w[192] + w[4] * w[191]) + (w[5] * w[248] + w[6] * w[247]) - w[12] * t269;
  const double t277 = w[10] * w[127] + w[11] * w[126] + in[1] * w[125] - (w[3] * w[193] + w[4] * w[192]) + (w[5] * w[249] + w[6] * w[248]) - w[12] * t270;
  const double t278 = w[10] * w[128] + w[11] * w[127] + in[1] * w[126] - (w[3] * w[194] + w[4] * w[193]) + (w[5] * w[250] + w[6] * w[249]) - w[12] * t271;
  const double t279 = w[10] * w[129] + w[11] * w[128] + in[1] * w[127] - (w[3] * w[195] + w[4] * w[194]) + (w[5] * w[251] + w[6] * w[250]) - w[12] * t272;
  const double t280 = w[10] * w[130] + w[11] * w[129] + in[1] * w[128] - (w[3] * w[196] + w[4] * w[195]) + (w[5] * w[252] + w[6] * w[251]) - w[12] * t273;
  const double t281 = w[10] * w[131] + w[11] * w[130] + in[1] * w[129] - (w[3] * w[197] + w[4] * w[196]) + (w[6] * w[252] - w[5] * w[210]) - w[12] * t274;
  const double t282 = w[272] = in[2] * w[175];
  const double t283 = w[273] = in[12] * w[255] - (w[3] * w[117] + w[14] * w[183]);
  const double t284 = w[274] = in[12] * w[256] - (w[3] * w[118] + w[4] * w[117] + (w[14] * w[184] + w[15] * w[183]));
  const double t285 = w[275] = in[12] * w[257] - (w[3] * w[119] + w[4] * w[118] + (w[14] * w[185] + w[15] * w[184] + in[2] * w[183]));
  const double t286 = w[276] = in[12] * w[258] - (w[3] * w[120] + w[4] * w[119] + (w[14] * w[186] + w[15] * w[185] + in[2] * w[184]));
  const double t287 = w[277] = in[12] * w[259] - (w[3] * w[121] + w[4] * w[120] + (w[14] * w[187] + w[15] * w[186] + in[2] * w[185]));
  const double t288 = w[278] = in[12] * w[260] - (w[3] * w[122] + w[4] * w[121] + (w[14] * w[188] + w[15] * w[187] + in[2] * w[186]));
  const double t289 = w[279] = in[12] * w[261] - (w[3] * w[123] + w[4] * w[122] + (w[14] * w[189] + w[15] * w[188] + in[2] * w[187]));
  const double t290 = w[280] = w[3] * w[109] - w[4] * w[123] - (w[14] * w[175] + w[15] * w[189] + in[2] * w[188]) + in[12] * t266;
  const double t291 = w[281] = w[4] * w[109] - (w[15] * w[175] + in[2] * w[189]) + in[12] * w[254];
  w[282] = w[10] * w[124] - w[3] * w[190] + w[5] * w[246] - w[12] * t267 - w[13] * t283;
  w[283] = w[10] * w[125] + w[11] * w[124] - (w[3] * w[191] + w[4] * w[190]) + (w[5] * w[247] + w[6] * w[246]) - w[12] * t268 - w[13] * t284;
  w[284] = t276 - w[13] * t285;
  w[285] = t277 - w[13] * t286;
  w[286] = t278 - w[13] * t287;
  w[287] = t279 - w[13] * t288;
  w[288] = t280 - w[13] * t289;
  w[289] = t281 - w[13] * t290;
  w[290] = w[10] * w[74] + w[11] * w[131] + in[1] * w[130] - w[4] * w[197] - w[6] * w[210] - w[12] * t275 - w[13] * t291;
  w[291] = w[11] * w[74] + in[1] * w[131] + w[12] * w[253] + w[13] * t282;
  w[292] = in[0] * w[132];
  w[293] = w[7] * w[124];
  w[294] = w[7] * w[125] + w[8] * w[124];
  w[295] = w[7] * w[126] + w[8] * w[125];
  w[296] = w[7] * w[127] + w[8] * w[126];
  w[297] = w[7] * w[128] + w[8] * w[127];
  w[298] = w[7] * w[129] + w[8] * w[128];
  w[299] = w[7] * w[130] + w[8] * w[129];
  w[300] = w[7] * w[131] + w[8] * w[130];
  w[301] = w[7] * w[74] + w[8] * w[131];
  w[302] = w[8] * w[74];
  const double t313 = w[303] = w[0] * w[56];
  const double t314 = w[304] = w[0] * w[57];
  const double t315 = w[305] = w[0] * w[58];
  const double t316 = w[306] = w[0] * w[59];
  const double t317 = w[307] = w[0] * w[60];
  const double t318 = w[308] = w[0] * w[61];
  const double t319 = w[309] = w[18] * in[27];
  const double t320 = w[310] = w[18] * in[28] + w[19] * in[27];
  const double t321 = w[311] = w[18] * in[29] + w[19] * in[28] + w[20] * in[27];
  const double t322 = w[312] = w[19] * in[29] + w[20] * in[28] + w[21] * in[27];
  const double t323 = w[313] = w[20] * in[29] + w[21] * in[28];
  const double t324 = w[314] = w[21] * in[29];
  const double t325 = w[315] = in[3] * t324;
  const double t326 = w[316] = w[18] * w[46] + w[30] * w[34];
  const double t327 = w[317] = w[18] * w[47] + w[19] * w[46] + (w[30] * w[35] + w[31] * w[34]);
  const double t328 = w[318] = w[18] * w[48] + w[19] * w[47] + w[20] * w[46] + (w[30] * w[36] + w[31] * w[35] + w[32] * w[34]);
  const double t329 = w[319] = w[18] * w[49] + w[19] * w[48] + w[20] * w[47] + w[21] * w[46] + (w[30] * w[37] + w[31] * w[36] + w[32] * w[35] + w[33] * w[34]);
  const double t330 = w[320] = w[19] * w[49] + w[20] * w[48] + w[21] * w[47] + (w[31] * w[37] + w[32] * w[36] + w[33] * w[35]);
  const double t331 = w[321] = w[20] * w[49] + w[21] * w[48] + (w[32] * w[37] + w[33] * w[36]);
  const double t332 = w[322] = w[21] * w[49] + w[33] * w[37];
  const double t333 = w[323] = in[12] * t326;
  const double t334 = w[324] = in[12] * t327;
  const double t335 = w[325] = in[12] * t328;
  const double t336 = w[326] = in[12] * t329;
  const double t337 = w[327] = in[12] * t330;
  const double t338 = w[328] = in[12] * t331;
  const double t339 = w[329] = in[12] * t332;
  const double t340 = w[330] = in[7] * w[56] + w[16] * t319 + t333;
  const double t341 = w[331] = in[7] * w[57] + t313 + (w[16] * t320 + w[17] * t319) + t334;
  const double t342 = w[332] = in[7] * w[58] + t314 + (w[16] * t321 + w[17] * t320 + in[3] * t319) + t335;
  const double t343 = w[333] = in[7] * w[59] + t315 + (w[16] * t322 + w[17] * t321 + in[3] * t320) + t336;
  const double t344 = w[334] = in[7] * w[60] + t316 + (w[16] * t323 + w[17] * t322 + in[3] * t321) + t337;
  const double t345 = w[335] = in[7] * w[61] + t317 + (w[16] * t324 + w[17] * t323 + in[3] * t322) + t338;
  const double t346 = w[336] = t318 + (w[17] * t324 + in[3] * t323) + t339;
  const double t347 = w[337] = w[0] * w[62];
  const double t348 = w[338] = w[0] * w[63];
  const double t349 = w[339] = w[0] * w[64];
  const double t350 = w[340] = w[0] * w[65];
  const double t351 = w[341] = w[0] * w[66];
  const double t352 = w[342] = w[0] * w[67];
  const double t353 = w[343] = in[20] * w[34];
  const double t354 = w[344] = in[20] * w[35] + in[21] * w[34];
  const double t355 = w[345] = in[20] * w[36] + in[21] * w[35] + in[22] * w[34];
  const double t356 = w[346] = in[20] * w[37] + in[21] * w[36] + in[22] * w[35];
  const double t357 = w[347] = in[21] * w[37] + in[22] * w[36];
  const double t358 = w[348] = in[22] * w[37];
  const double t359 = w[349] = in[3] * t358;
  const double t360 = w[350] = in[13] * t326;
  const double t361 = w[351] = in[13] * t327;
  const double t362 = w[352] = in[13] * t328;
  const double t363 = w[353] = in[13] * t329;
  const double t364 = w[354] = in[13] * t330;
  const double t365 = w[355] = in[13] * t331;
  const double t366 = w[356] = in[13] * t332;
  const double t367 = w[357] = in[7] * w[62] - w[16] * t353 - t360;
  const double t368 = w[358] = in[7] * w[63] + t347 - (w[16] * t354 + w[17] * t353) - t361;
  const double t369 = w[359] = in[7] * w[64] + t348 - (w[16] * t355 + w[17] * t354 + in[3] * t353) - t362;
  const double t370 = w[360] = in[7] * w[65] + t349 - (w[16] * t356 + w[17] * t355 + in[3] * t354) - t363;
  const double t371 = w[361] = in[7] * w[66] + t350 - (w[16] * t357 + w[17] * t356 + in[3] * t355) - t364;
  const double t372 = w[362] = in[7] * w[67] + t351 - (w[16] * t358 + w[17] * t357 + in[3] * t356) - t365;
  const double t373 = w[363] = t352 - (w[17] * t358 + in[3] * t357) - t366;
  w[364] = in[6] * w[68] + in[12] * t340 + in[13] * t367;
  w[365] = in[6] * w[69] + w[0] * w[68] + in[12] * t341 + in[13] * t368;
  w[366] = in[6] * w[70] + w[0] * w[69] + in[12] * t342 + in[13] * t369;
  w[367] = in[6] * w[71] + w[0] * w[70] + in[12] * t343 + in[13] * t370;
  w[368] = in[6] * w[72] + w[0] * w[71] + in[12] * t344 + in[13] * t371;
  w[369] = in[6] * w[73] + w[0] * w[72] + in[12] * t345 + in[13] * t372;
  w[370] = in[6] * w[55] + w[0] * w[73] + in[12] * t346 + in[13] * t373;
  w[371] = in[13] * t359 - (w[0] * w[55] + in[12] * t325);
  const double t382 = w[372] = w[0] * w[50];
  const double t383 = w[373] = w[0] * w[51];
  const double t384 = w[374] = w[0] * w[52];
  const double t385 = w[375] = w[0] * w[53];
  const double t386 = w[376] = w[0] * w[54];
  const double t387 = w[377] = in[13] * t319 - in[7] * w[50] - in[12] * t353;
  const double t388 = w[378] = in[13] * t320 - (in[7] * w[51] + t382) - in[12] * t354;
  const double t389 = w[379] = in[13] * t321 - (in[7] * w[52] + t383) - in[12] * t355;
  const double t390 = w[380] = in[13] * t322 - (in[7] * w[53] + t384) - in[12] * t356;
  const double t391 = w[381] = in[13] * t323 - (in[7] * w[54] + t385) - in[12] * t357;
  const double t392 = w[382] = in[13] * t324 - t386 - in[12] * t358;
  w[383] = in[2] * t392;
  const double t394 = w[384] = w[0] * w[75];
  const double t395 = w[385] = w[0] * w[76];
  const double t396 = w[386] = w[0] * w[77];
  const double t397 = w[387] = w[0] * w[78];
  const double t398 = w[388] = w[0] * w[79];
  const double t399 = w[389] = w[0] * w[80];
  const double t400 = w[390] = w[18] * w[42] + w[26] * w[34];
  const double t401 = w[391] = w[18] * w[43] + w[19] * w[42] + (w[26] * w[35] + w[27] * w[34]);
  const double t402 = w[392] = w[18] * w[44] + w[19] * w[43] + w[20] * w[42] + (w[26] * w[36] + w[27] * w[35] + w[28] * w[34]);
  const double t403 = w[393] = w[18] * w[45] + w[19] * w[44] + w[20] * w[43] + w[21] * w[42] + (w[26] * w[37] + w[27] * w[36] + w[28] * w[35] + w[29] * w[34]);
  const double t404 = w[394] = w[19] * w[45] + w[20] * w[44] + w[21] * w[43] + (w[27] * w[37] + w[28] * w[36] + w[29] * w[35]);
  const double t405 = w[395] = w[20] * w[45] + w[21] * w[44] + (w[28] * w[37] + w[29] * w[36]);
  const double t406 = w[396] = w[21] * w[45] + w[29] * w[37];
  const double t407 = w[397] = in[12] * t400;
  const double t408 = w[398] = in[12] * t401;
  const double t409 = w[399] = in[12] * t402;
  const double t410 = w[400] = in[12] * t403;
  const double t411 = w[401] = in[12] * t404;
  const double t412 = w[402] = in[12] * t405;
  const double t413 = w[403] = in[12] * t406;
  const double t414 = w[404] = in[7] * w[75] + t407;
  const double t415 = w[405] = in[7] * w[76] + t394 + t408;
  const double t416 = w[406] = in[7] * w[77] + t395 + t409;
  const double t417 = w[407] = in[7] * w[78] + t396 + t410;
  const double t418 = w[408] = in[7] * w[79] + t397 + t411;
  const double t419 = w[409] = in[7] * w[80] + t398 + t412;
  const double t420 = w[410] = t399 + t413;
  const double t421 = w[411] = w[0] * w[103];
  const double t422 = w[412] = w[0] * w[104];
  const double t423 = w[413] = w[0] * w[105];
  const double t424 = w[414] = w[0] * w[106];
  const double t425 = w[415] = w[0] * w[107];
  const double t426 = w[416] = w[0] * w[108];
  const double t427 = w[417] = in[13] * t400;
  const double t428 = w[418] = in[13] * t401;
  const double t429 = w[419] = in[13] * t402;
  const double t430 = w[420] = in[13] * t403;
  const double t431 = w[421] = in[13] * t404;
  const double t432 = w[422] = in[13] * t405;
  const double t433 = w[423] = in[13] * t406;
  const double t434 = w[424] = t427 - in[7] * w[103];
  const double t435 = w[425] = t428 - (in[7] * w[104] + t421);
  const double t436 = w[426] = t429 - (in[7] * w[105] + t422);
  const double t437 = w[427] = t430 - (in[7] * w[106] + t423);
  const double t438 = w[428] = t431 - (in[7] * w[107] + t424);
  const double t439 = w[429] = t432 - (in[7] * w[108] + t425);
  const double t440 = w[430] = t433 - t426;
  w[431] = in[6] * w[198] - w[14] * t387 + in[12] * t414 - in[13] * t434;
  w[432] = in[6] * w[199] + w[0] * w[198] - (w[14] * t388 + w[15] * t387) + in[12] * t415 - in[13] * t435;
  w[433] = in[6] * w[200] + w[0] * w[199] - (w[14] * t389 + w[15] * t388 + in[2] * t387) + in[12] * t416 - in[13] * t436;
  w[434] = in[6] * w[201] + w[0] * w[200] - (w[14] * t390 + w[15] * t389 + in[2] * t388) + in[12] * t417 - in[13] * t437;
  w[435] = in[6] * w[202] + w[0] * w[201] - (w[14] * t391 + w[15] * t390 + in[2] * t389) + in[12] * t418 - in[13] * t438;
  w[436] = in[6] * w[203] + w[0] * w[202] - (w[14] * t392 + w[15] * t391 + in[2] * t390) + in[12] * t419 - in[13] * t439;
  w[437] = w[0] * w[203] - (w[15] * t392 + in[2] * t391) + in[12] * t420 - in[13] * t440;
  w[438] = in[2] * t325;
  const double t449 = w[439] = w[0] * w[82];
  const double t450 = w[440] = w[0] * w[83];
  const double t451 = w[441] = w[0] * w[84];
  const double t452 = w[442] = w[0] * w[85];
  const double t453 = w[443] = w[0] * w[86];
  const double t454 = w[444] = w[0] * w[87];
  const double t455 = w[445] = w[0] * w[88];
  w[446] = in[3] * t406;
  const double t457 = w[447] = w[16] * t400 - in[7] * w[82];
  const double t458 = w[448] = w[16] * t401 + w[17] * t400 - (in[7] * w[83] + t449);
  const double t459 = w[449] = w[16] * t402 + w[17] * t401 + in[3] * t400 - (in[7] * w[84] + t450);
  const double t460 = w[450] = w[16] * t403 + w[17] * t402 + in[3] * t401 - (in[7] * w[85] + t451);
  const double t461 = w[451] = w[16] * t404 + w[17] * t403 + in[3] * t402 - (in[7] * w[86] + t452);
  const double t462 = w[452] = w[16] * t405 + w[17] * t404 + in[3] * t403 - (in[7] * w[87] + t453);
  const double t463 = w[453] = w[16] * t406 + w[17] * t405 + in[3] * t404 - (in[7] * w[88] + t454);
  w[454] = w[17] * t406 + in[3] * t405 - t455;
  w[455] = in[6] * w[96] - w[14] * t340 - in[13] * t457;
  w[456] = in[6] * w[97] + w[0] * w[96] - (w[14] * t341 + w[15] * t340) - in[13] * t458;
  w[457] = in[6] * w[98] + w[0] * w[97] - (w[14] * t342 + w[15] * t341 + in[2] * t340) - in[13] * t459;
  w[458] = in[6] * w[99] + w[0] * w[98] - (w[14] * t343 + w[15] * t342 + in[2] * t341) - in[13] * t460;
  w[459] = in[6] * w[100] + w[0] * w[99] - (w[14] * t344 + w[15] * t343 + in[2] * t342) - in[13] * t461;
  w[460] = in[6] * w[101] + w[0] * w[100] - (w[14] * t345 + w[15] * t344 + in[2] * t343) - in[13] * t462;
  w[461] = in[6] * w[102] + w[0] * w[101] - (w[14] * t346 + w[15] * t345 + in[2] * t344) - in[13] * t463;
}

[[gnu::noinline]] void tf_part2(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t472 = w[462] = in[6] * w[81] + w[0] * w[102] - (w[14] * w[315] + w[15] * w[336] + in[2] * w[335]) - in[13] * w[454];
  const double t473 = w[463] = w[0] * w[81] - (w[15] * w[315] + in[2] * w[336]) - in[13] * w[446];
  const double t474 = w[464] = in[2] * w[349];
  const double t475 = w[465] = in[12] * w[447] - (in[6] * w[117] + w[14] * w[357]);
  const double t476 = w[466] = in[12] * w[448] - (in[6] * w[118] + w[0] * w[117] + (w[14] * w[358] + w[15] * w[357]));
  const double t477 = w[467] = in[12] * w[449] - (in[6] * w[119] + w[0] * w[118] + (w[14] * w[359] + w[15] * w[358] + in[2] * w[357]));
  const double t478 = w[468] = in[12] * w[450] - (in[6] * w[120] + w[0] * w[119] + (w[14] * w[360] + w[15] * w[359] + in[2] * w[358]));
  const double t479 = w[469] = in[12] * w[451] - (in[6] * w[121] + w[0] * w[120] + (w[14] * w[361] + w[15] * w[360] + in[2] * w[359]));
  const double t480 = w[470] = in[12] * w[452] - (in[6] * w[122] + w[0] * w[121] + (w[14] * w[362] + w[15] * w[361] + in[2] * w[360]));
  const double t481 = w[471] = in[12] * w[453] - (in[6] * w[123] + w[0] * w[122] + (w[14] * w[363] + w[15] * w[362] + in[2] * w[361]));
  const double t482 = w[472] = in[6] * w[109] - w[0] * w[123] - (w[15] * w[363] - w[14] * w[349] + in[2] * w[362]) + in[12] * w[454];
  const double t483 = w[473] = w[0] * w[109] - (in[2] * w[363] - w[15] * w[349]) + in[12] * w[446];
  w[474] = w[293] - w[3] * w[364] + w[5] * w[431] - w[12] * w[455] - w[13] * t475;
  const double t485 = w[475] = w[294] - (w[3] * w[365] + w[4] * w[364]) + (w[5] * w[432] + w[6] * w[431]) - w[12] * w[456] - w[13] * t476;
  const double t486 = w[295] - (w[3] * w[366] + w[4] * w[365]) + (w[5] * w[433] + w[6] * w[432]) - w[12] * w[457] - w[13] * t477;
  const double t487 = w[296] - (w[3] * w[367] + w[4] * w[366]) + (w[5] * w[434] + w[6] * w[433]) - w[12] * w[458] - w[13] * t478;
  const double t488 = w[297] - (w[3] * w[368] + w[4] * w[367]) + (w[5] * w[435] + w[6] * w[434]) - w[12] * w[459] - w[13] * t479;
  const double t489 = w[298] - (w[3] * w[369] + w[4] * w[368]) + (w[5] * w[436] + w[6] * w[435]) - w[12] * w[460] - w[13] * t480;
  const double t490 = w[299] - (w[3] * w[370] + w[4] * w[369]) + (w[5] * w[437] + w[6] * w[436]) - w[12] * w[461] - w[13] * t481;
  const double t491 = w[300] - (w[4] * w[370] - w[3] * w[371]) + (w[6] * w[437] - w[5] * w[383]) - w[12] * t472 - w[13] * t482;
  const double t492 = w[301] + w[4] * w[371] - w[6] * w[383] - w[12] * t473 - w[13] * t483;
  const double t493 = w[476] = w[302] + w[12] * w[438] - w[13] * t474;
  const double t494 = w[477] = in[1] * w[371];
  const double t495 = w[478] = w[3] * w[377];
  const double t496 = w[479] = w[3] * w[378] + w[4] * w[377];
  const double t497 = w[480] = w[3] * w[379] + w[4] * w[378];
  const double t498 = w[481] = w[3] * w[380] + w[4] * w[379];
  const double t499 = w[482] = w[3] * w[381] + w[4] * w[380];
  const double t500 = w[483] = w[3] * w[382] + w[4] * w[381];
  const double t501 = w[484] = w[4] * w[382];
  const double t502 = w[485] = w[0] * w[141];
  const double t503 = w[486] = w[0] * w[142];
  const double t504 = w[487] = w[0] * w[143];
  const double t505 = w[488] = w[0] * w[144];
  const double t506 = w[489] = w[0] * w[145];
  const double t507 = w[490] = w[0] * w[146];
  const double t508 = w[491] = w[18] * w[38] + w[22] * w[34];
  const double t509 = w[492] = w[18] * w[39] + w[19] * w[38] + (w[22] * w[35] + w[23] * w[34]);
  const double t510 = w[493] = w[18] * w[40] + w[19] * w[39] + w[20] * w[38] + (w[22] * w[36] + w[23] * w[35] + w[24] * w[34]);
  const double t511 = w[494] = w[18] * w[41] + w[19] * w[40] + w[20] * w[39] + w[21] * w[38] + (w[22] * w[37] + w[23] * w[36] + w[24] * w[35] + w[25] * w[34]);
  const double t512 = w[495] = w[19] * w[41] + w[20] * w[40] + w[21] * w[39] + (w[23] * w[37] + w[24] * w[36] + w[25] * w[35]);
  const double t513 = w[496] = w[20] * w[41] + w[21] * w[40] + (w[24] * w[37] + w[25] * w[36]);
  const double t514 = w[497] = w[21] * w[41] + w[25] * w[37];
  const double t515 = w[498] = in[12] * t508;
  const double t516 = w[499] = in[12] * t509;
  const double t517 = w[500] = in[12] * t510;
  const double t518 = w[501] = in[12] * t511;
  const double t519 = w[502] = in[12] * t512;
  const double t520 = w[503] = in[12] * t513;
  const double t521 = w[504] = in[12] * t514;
  const double t522 = w[505] = in[7] * w[141] + w[5] * w[309] + t515;
  const double t523 = w[506] = in[7] * w[142] + t502 + (w[5] * w[310] + w[6] * w[309]) + t516;
  const double t524 = w[507] = in[7] * w[143] + t503 + (w[5] * w[311] + w[6] * w[310]) + t517;
  const double t525 = w[508] = in[7] * w[144] + t504 + (w[5] * w[312] + w[6] * w[311]) + t518;
  const double t526 = w[509] = in[7] * w[145] + t505 + (w[5] * w[313] + w[6] * w[312]) + t519;
  const double t527 = w[510] = in[7] * w[146] + t506 + (w[5] * w[314] + w[6] * w[313]) + t520;
  const double t528 = w[511] = t507 + w[6] * w[314] + t521;
  const double t529 = w[512] = w[0] * w[169];
  const double t530 = w[513] = w[0] * w[170];
  const double t531 = w[514] = w[0] * w[171];
  const double t532 = w[515] = w[0] * w[172];
  const double t533 = w[516] = w[0] * w[173];
  const double t534 = w[517] = w[0] * w[174];
  const double t535 = w[518] = in[13] * t508;
  const double t536 = w[519] = in[13] * t509;
  const double t537 = w[520] = in[13] * t510;
  const double t538 = w[521] = in[13] * t511;
  const double t539 = w[522] = in[13] * t512;
  const double t540 = w[523] = in[13] * t513;
  const double t541 = w[524] = in[13] * t514;
  const double t542 = w[525] = in[7] * w[169] - w[5] * w[343] - t535;
  const double t543 = w[526] = in[7] * w[170] + t529 - (w[5] * w[344] + w[6] * w[343]) - t536;
  const double t544 = w[527] = in[7] * w[171] + t530 - (w[5] * w[345] + w[6] * w[344]) - t537;
  const double t545 = w[528] = in[7] * w[172] + t531 - (w[5] * w[346] + w[6] * w[345]) - t538;
  const double t546 = w[529] = in[7] * w[173] + t532 - (w[5] * w[347] + w[6] * w[346]) - t539;
  const double t547 = w[530] = in[7] * w[174] + t533 - (w[5] * w[348] + w[6] * w[347]) - t540;
  const double t548 = w[531] = t534 - w[6] * w[348] - t541;
  const double t549 = w[532] = t495 - in[6] * w[204] - in[12] * t522 - in[13] * t542;
  const double t550 = w[533] = t496 - (in[6] * w[205] + w[0] * w[204]) - in[12] * t523 - in[13] * t543;
  const double t551 = w[534] = t497 - (in[6] * w[206] + w[0] * w[205]) - in[12] * t524 - in[13] * t544;
  const double t552 = w[535] = t498 - (in[6] * w[207] + w[0] * w[206]) - in[12] * t525 - in[13] * t545;
  const double t553 = w[536] = t499 - (in[6] * w[208] + w[0] * w[207]) - in[12] * t526 - in[13] * t546;
  const double t554 = w[537] = t500 - (in[6] * w[209] + w[0] * w[208]) - in[12] * t527 - in[13] * t547;
  const double t555 = w[538] = t501 - w[0] * w[209] - in[12] * t528 - in[13] * t548;
  const double t556 = w[539] = w[3] * w[330];
  const double t557 = w[540] = w[3] * w[331] + w[4] * w[330];
  const double t558 = w[541] = w[3] * w[332] + w[4] * w[331];
  const double t559 = w[542] = w[3] * w[333] + w[4] * w[332];
  const double t560 = w[543] = w[3] * w[334] + w[4] * w[333];
  const double t561 = w[544] = w[3] * w[335] + w[4] * w[334];
  const double t562 = w[545] = w[3] * w[336] + w[4] * w[335];
  const double t563 = w[546] = w[3] * w[315] + w[4] * w[336];
  const double t564 = w[547] = w[4] * w[315];
  const double t565 = w[548] = w[0] * w[148];
  const double t566 = w[549] = w[0] * w[149];
  const double t567 = w[550] = w[0] * w[150];
  const double t568 = w[551] = w[0] * w[151];
  const double t569 = w[552] = w[0] * w[152];
  const double t570 = w[553] = w[0] * w[153];
  const double t571 = w[554] = w[0] * w[154];
  const double t572 = w[555] = in[3] * t514;
  const double t573 = w[556] = w[5] * w[316] - in[7] * w[148] - w[16] * t508;
  const double t574 = w[557] = w[5] * w[317] + w[6] * w[316] - (in[7] * w[149] + t565) - (w[16] * t509 + w[17] * t508);
  const double t575 = w[558] = w[5] * w[318] + w[6] * w[317] - (in[7] * w[150] + t566) - (w[16] * t510 + w[17] * t509 + in[3] * t508);
  const double t576 = w[559] = w[5] * w[319] + w[6] * w[318] - (in[7] * w[151] + t567) - (w[16] * t511 + w[17] * t510 + in[3] * t509);
  const double t577 = w[560] = w[5] * w[320] + w[6] * w[319] - (in[7] * w[152] + t568) - (w[16] * t512 + w[17] * t511 + in[3] * t510);
  const double t578 = w[561] = w[5] * w[321] + w[6] * w[320] - (in[7] * w[153] + t569) - (w[16] * t513 + w[17] * t512 + in[3] * t511);
  const double t579 = w[562] = w[5] * w[322] + w[6] * w[321] - (in[7] * w[154] + t570) - (w[16] * t514 + w[17] * t513 + in[3] * t512);
  const double t580 = w[563] = w[6] * w[322] - t571 - (w[17] * t514 + in[3] * t513);
  const double t581 = w[564] = t556 - in[6] * w[162] - in[13] * t573;
  const double t582 = w[565] = t557 - (in[6] * w[163] + w[0] * w[162]) - in[13] * t574;
  const double t583 = w[566] = t558 - (in[6] * w[164] + w[0] * w[163]) - in[13] * t575;
  const double t584 = w[567] = t559 - (in[6] * w[165] + w[0] * w[164]) - in[13] * t576;
  const double t585 = w[568] = t560 - (in[6] * w[166] + w[0] * w[165]) - in[13] * t577;
  const double t586 = w[569] = t561 - (in[6] * w[167] + w[0] * w[166]) - in[13] * t578;
  const double t587 = w[570] = t562 - (in[6] * w[168] + w[0] * w[167]) - in[13] * t579;
  const double t588 = w[571] = t563 - (in[6] * w[147] + w[0] * w[168]) - in[13] * t580;
  const double t589 = w[572] = t564 - w[0] * w[147] + in[13] * t572;
  const double t590 = w[10] * w[366] + w[11] * w[365] + in[1] * w[364] - (w[7] * w[192] + w[8] * w[191]) + (w[5] * t551 + w[6] * t550) - w[12] * t583;
  const double t591 = w[10] * w[367] + w[11] * w[366] + in[1] * w[365] - (w[7] * w[193] + w[8] * w[192]) + (w[5] * t552 + w[6] * t551) - w[12] * t584;
  const double t592 = w[10] * w[368] + w[11] * w[367] + in[1] * w[366] - (w[7] * w[194] + w[8] * w[193]) + (w[5] * t553 + w[6] * t552) - w[12] * t585;
  const double t593 = w[10] * w[369] + w[11] * w[368] + in[1] * w[367] - (w[7] * w[195] + w[8] * w[194]) + (w[5] * t554 + w[6] * t553) - w[12] * t586;
  const double t594 = w[10] * w[370] + w[11] * w[369] + in[1] * w[368] - (w[7] * w[196] + w[8] * w[195]) + (w[5] * t555 + w[6] * t554) - w[12] * t587;
  const double t595 = w[573] = w[3] * w[357];
  const double t596 = w[574] = w[3] * w[358] + w[4] * w[357];
  const double t597 = w[575] = w[3] * w[359] + w[4] * w[358];
  const double t598 = w[576] = w[3] * w[360] + w[4] * w[359];
  const double t599 = w[577] = w[3] * w[361] + w[4] * w[360];
  const double t600 = w[578] = w[3] * w[362] + w[4] * w[361];
  const double t601 = w[579] = w[3] * w[363] + w[4] * w[362];
  const double t602 = w[580] = w[3] * w[349] - w[4] * w[363];
  const double t603 = w[581] = w[4] * w[349];
  const double t604 = w[582] = t595 - in[6] * w[183] + in[12] * t573;
  const double t605 = w[583] = t596 - (in[6] * w[184] + w[0] * w[183]) + in[12] * t574;
  const double t606 = w[584] = t597 - (in[6] * w[185] + w[0] * w[184]) + in[12] * t575;
  const double t607 = w[585] = t598 - (in[6] * w[186] + w[0] * w[185]) + in[12] * t576;
  const double t608 = w[586] = t599 - (in[6] * w[187] + w[0] * w[186]) + in[12] * t577;
  const double t609 = w[587] = t600 - (in[6] * w[188] + w[0] * w[187]) + in[12] * t578;
  const double t610 = w[588] = t601 - (in[6] * w[189] + w[0] * w[188]) + in[12] * t579;
  const double t611 = w[589] = in[12] * t580 - (in[6] * w[175] + w[0] * w[189] + t602);
  const double t612 = w[590] = w[0] * w[175] + t603 + in[12] * t572;
  w[591] = w[10] * w[364] - w[7] * w[190] + w[5] * t549 - w[12] * t581 - w[13] * t604;
  const double t614 = w[592] = w[10] * w[365] + w[11] * w[364] - (w[7] * w[191] + w[8] * w[190]) + (w[5] * t550 + w[6] * t549) - w[12] * t582 - w[13] * t605;
  const double t615 = t590 - w[13] * t606;
  const double t616 = t591 - w[13] * t607;
  const double t617 = t592 - w[13] * t608;
  const double t618 = t593 - w[13] * t609;
  const double t619 = t594 - w[13] * t610;
  const double t620 = w[6] * t555 - (w[7] * w[197] + w[8] * w[196] + (w[10] * w[371] - w[11] * w[370] - in[1] * w[369])) - w[12] * t588 - w[13] * t611;
  const double t621 = w[13] * t612 - (w[8] * w[197] + (w[11] * w[371] - in[1] * w[370]) + w[12] * t589);
  w[593] = w[1] * w[284] + w[2] * w[283] + in[0] * w[282] - (w[7] * t486 + w[8] * t485) - (in[6] * t615 + w[0] * t614);
  w[594] = w[1] * w[285] + w[2] * w[284] + in[0] * w[283] - (w[7] * t487 + w[8] * t486) - (in[6] * t616 + w[0] * t615);
  w[595] = w[1] * w[286] + w[2] * w[285] + in[0] * w[284] - (w[7] * t488 + w[8] * t487) - (in[6] * t617 + w[0] * t616);
  w[596] = w[1] * w[287] + w[2] * w[286] + in[0] * w[285] - (w[7] * t489 + w[8] * t488) - (in[6] * t618 + w[0] * t617);
  w[597] = w[1] * w[288] + w[2] * w[287] + in[0] * w[286] - (w[7] * t490 + w[8] * t489) - (in[6] * t619 + w[0] * t618);
  w[598] = w[1] * w[289] + w[2] * w[288] + in[0] * w[287] - (w[7] * t491 + w[8] * t490) - (in[6] * t620 + w[0] * t619);
  w[599] = w[1] * w[290] + w[2] * w[289] + in[0] * w[288] - (w[7] * t492 + w[8] * t491) - (in[6] * t621 + w[0] * t620);
  w[600] = w[1] * w[291] + w[2] * w[290] + in[0] * w[289] - (w[7] * t493 + w[8] * t492) + (in[6] * t494 - w[0] * t621);
  w[601] = in[1] * w[383];
  w[602] = in[2] * t528;
  const double t632 = w[603] = w[0] * w[211];
  const double t633 = w[604] = w[0] * w[212];
  const double t634 = w[605] = w[0] * w[213];
  const double t635 = w[606] = w[0] * w[214];
  const double t636 = w[607] = w[0] * w[215];
  const double t637 = w[608] = w[0] * w[216];
  const double t638 = w[609] = w[0] * w[217];
  const double t639 = w[610] = in[7] * w[211] + w[5] * w[390];
  const double t640 = w[611] = in[7] * w[212] + t632 + (w[5] * w[391] + w[6] * w[390]);
  w[612] = in[7] * w[213] + t633 + (w[5] * w[392] + w[6] * w[391]);
  w[613] = in[7] * w[214] + t634 + (w[5] * w[393] + w[6] * w[392]);
  w[614] = in[7] * w[215] + t635 + (w[5] * w[394] + w[6] * w[393]);
  w[615] = in[7] * w[216] + t636 + (w[5] * w[395] + w[6] * w[394]);
  w[616] = in[7] * w[217] + t637 + (w[5] * w[396] + w[6] * w[395]);
  w[617] = t638 + w[6] * w[396];
  w[618] = w[14] * t522 - (in[6] * w[225] + w[3] * w[404]) + in[13] * t639;
  w[619] = w[14] * t523 + w[15] * t522 - (in[6] * w[226] + w[0] * w[225] + (w[3] * w[405] + w[4] * w[404])) + in[13] * t640;
}

[[gnu::noinline]] void tf_part3(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t649 = w[620] = w[14] * w[507] + w[15] * w[506] + in[2] * w[505] - (in[6] * w[227] + w[0] * w[226] + (w[3] * w[406] + w[4] * w[405])) + in[13] * w[612];
  const double t650 = w[621] = w[14] * w[508] + w[15] * w[507] + in[2] * w[506] - (in[6] * w[228] + w[0] * w[227] + (w[3] * w[407] + w[4] * w[406])) + in[13] * w[613];
  const double t651 = w[622] = w[14] * w[509] + w[15] * w[508] + in[2] * w[507] - (in[6] * w[229] + w[0] * w[228] + (w[3] * w[408] + w[4] * w[407])) + in[13] * w[614];
  const double t652 = w[623] = w[14] * w[510] + w[15] * w[509] + in[2] * w[508] - (in[6] * w[230] + w[0] * w[229] + (w[3] * w[409] + w[4] * w[408])) + in[13] * w[615];
  const double t653 = w[624] = w[14] * w[511] + w[15] * w[510] + in[2] * w[509] - (in[6] * w[231] + w[0] * w[230] + (w[3] * w[410] + w[4] * w[409])) + in[13] * w[616];
  const double t654 = w[625] = w[15] * w[511] + in[2] * w[510] - (w[0] * w[231] + w[4] * w[410]) + in[13] * w[617];
  const double t655 = w[7] * w[248] + w[8] * w[247] - (w[10] * w[433] + w[11] * w[432] + in[1] * w[431]) - (w[3] * w[534] + w[4] * w[533]) - w[12] * t649;
  const double t656 = w[7] * w[249] + w[8] * w[248] - (w[10] * w[434] + w[11] * w[433] + in[1] * w[432]) - (w[3] * w[535] + w[4] * w[534]) - w[12] * t650;
  const double t657 = w[7] * w[250] + w[8] * w[249] - (w[10] * w[435] + w[11] * w[434] + in[1] * w[433]) - (w[3] * w[536] + w[4] * w[535]) - w[12] * t651;
  const double t658 = w[7] * w[251] + w[8] * w[250] - (w[10] * w[436] + w[11] * w[435] + in[1] * w[434]) - (w[3] * w[537] + w[4] * w[536]) - w[12] * t652;
  const double t659 = w[7] * w[252] + w[8] * w[251] - (w[10] * w[437] + w[11] * w[436] + in[1] * w[435]) - (w[3] * w[538] + w[4] * w[537]) - w[12] * t653;
  const double t660 = w[626] = in[2] * w[531];
  const double t661 = w[627] = w[3] * w[424] - in[6] * w[239] + w[14] * w[525] - in[12] * w[610];
  const double t662 = w[628] = w[3] * w[425] + w[4] * w[424] - (in[6] * w[240] + w[0] * w[239]) + (w[14] * w[526] + w[15] * w[525]) - in[12] * w[611];
  const double t663 = w[629] = w[3] * w[426] + w[4] * w[425] - (in[6] * w[241] + w[0] * w[240]) + (w[14] * w[527] + w[15] * w[526] + in[2] * w[525]) - in[12] * w[612];
  const double t664 = w[630] = w[3] * w[427] + w[4] * w[426] - (in[6] * w[242] + w[0] * w[241]) + (w[14] * w[528] + w[15] * w[527] + in[2] * w[526]) - in[12] * w[613];
  const double t665 = w[631] = w[3] * w[428] + w[4] * w[427] - (in[6] * w[243] + w[0] * w[242]) + (w[14] * w[529] + w[15] * w[528] + in[2] * w[527]) - in[12] * w[614];
  const double t666 = w[632] = w[3] * w[429] + w[4] * w[428] - (in[6] * w[244] + w[0] * w[243]) + (w[14] * w[530] + w[15] * w[529] + in[2] * w[528]) - in[12] * w[615];
  const double t667 = w[633] = w[3] * w[430] + w[4] * w[429] - (in[6] * w[245] + w[0] * w[244]) + (w[14] * w[531] + w[15] * w[530] + in[2] * w[529]) - in[12] * w[616];
  const double t668 = w[634] = w[4] * w[430] - w[0] * w[245] + (w[15] * w[531] + in[2] * w[530]) - in[12] * w[617];
  const double t669 = w[7] * w[246] - w[10] * w[431] - w[3] * w[532] - w[12] * w[618] - w[13] * t661;
  const double t670 = w[7] * w[247] + w[8] * w[246] - (w[10] * w[432] + w[11] * w[431]) - (w[3] * w[533] + w[4] * w[532]) - w[12] * w[619] - w[13] * t662;
  const double t671 = t655 - w[13] * t663;
  const double t672 = t656 - w[13] * t664;
  const double t673 = t657 - w[13] * t665;
  const double t674 = t658 - w[13] * t666;
  const double t675 = t659 - w[13] * t667;
  const double t676 = w[8] * w[252] - w[7] * w[210] - (w[11] * w[437] - w[10] * w[383] + in[1] * w[436]) - w[4] * w[538] - w[12] * t654 - w[13] * t668;
  const double t677 = w[8] * w[210] + (in[1] * w[437] - w[11] * w[383]) + w[12] * w[602] + w[13] * t660;
  const double t678 = w[1] * w[283] + w[2] * w[282] - (w[7] * w[475] + w[8] * w[474]) - (in[6] * w[592] + w[0] * w[591]) + (in[7] * t670 + w[0] * t669);
  const double t679 = w[1] * w[132] + w[2] * w[291] + in[0] * w[290] - w[8] * w[476] + w[0] * w[477] + w[0] * w[601];
  const double t680 = w[7] * w[265] + w[8] * w[264] - (w[10] * w[457] + w[11] * w[456] + in[1] * w[455]) - (w[3] * w[566] + w[4] * w[565]);
  const double t681 = w[7] * w[266] + w[8] * w[265] - (w[10] * w[458] + w[11] * w[457] + in[1] * w[456]) - (w[3] * w[567] + w[4] * w[566]);
  const double t682 = w[7] * w[267] + w[8] * w[266] - (w[10] * w[459] + w[11] * w[458] + in[1] * w[457]) - (w[3] * w[568] + w[4] * w[567]);
  const double t683 = w[7] * w[268] + w[8] * w[267] - (w[10] * w[460] + w[11] * w[459] + in[1] * w[458]) - (w[3] * w[569] + w[4] * w[568]);
  const double t684 = w[7] * w[269] + w[8] * w[268] - (w[10] * w[461] + w[11] * w[460] + in[1] * w[459]) - (w[3] * w[570] + w[4] * w[569]);
  const double t685 = w[7] * w[270] + w[8] * w[269] - (w[10] * w[462] + w[11] * w[461] + in[1] * w[460]) - (w[3] * w[571] + w[4] * w[570]);
  const double t686 = w[7] * w[271] + w[8] * w[270] - (w[10] * w[463] + w[11] * w[462] + in[1] * w[461]) - (w[3] * w[572] + w[4] * w[571]);
  const double t687 = w[7] * w[264] + w[8] * w[263] - (w[10] * w[456] + w[11] * w[455]) - (w[3] * w[565] + w[4] * w[564]) - (w[5] * w[619] + w[6] * w[618]);
  const double t688 = w[635] = in[2] * w[555];
  const double t689 = w[636] = w[3] * w[447] - in[6] * w[255] + w[14] * w[556];
  const double t690 = w[637] = w[3] * w[448] + w[4] * w[447] - (in[6] * w[256] + w[0] * w[255]) + (w[14] * w[557] + w[15] * w[556]);
  const double t691 = w[638] = w[3] * w[449] + w[4] * w[448] - (in[6] * w[257] + w[0] * w[256]) + (w[14] * w[558] + w[15] * w[557] + in[2] * w[556]);
  const double t692 = w[639] = w[3] * w[450] + w[4] * w[449] - (in[6] * w[258] + w[0] * w[257]) + (w[14] * w[559] + w[15] * w[558] + in[2] * w[557]);
  const double t693 = w[640] = w[3] * w[451] + w[4] * w[450] - (in[6] * w[259] + w[0] * w[258]) + (w[14] * w[560] + w[15] * w[559] + in[2] * w[558]);
  const double t694 = w[641] = w[3] * w[452] + w[4] * w[451] - (in[6] * w[260] + w[0] * w[259]) + (w[14] * w[561] + w[15] * w[560] + in[2] * w[559]);
  const double t695 = w[642] = w[3] * w[453] + w[4] * w[452] - (in[6] * w[261] + w[0] * w[260]) + (w[14] * w[562] + w[15] * w[561] + in[2] * w[560]);
  const double t696 = w[643] = w[3] * w[454] + w[4] * w[453] - (in[6] * w[262] + w[0] * w[261]) + (w[14] * w[563] + w[15] * w[562] + in[2] * w[561]);
  const double t697 = w[644] = w[3] * w[446] + w[4] * w[454] - (in[6] * w[254] + w[0] * w[262]) + (w[15] * w[563] - w[14] * w[555] + in[2] * w[562]);
  const double t698 = w[645] = w[4] * w[446] - w[0] * w[254] + (in[2] * w[563] - w[15] * w[555]);
  const double t699 = w[9] * (w[7] * w[263] - w[10] * w[455] - w[3] * w[564] - w[5] * w[618] - w[13] * t689);
  const double t700 = w[9] * (w[8] * w[271] - w[7] * w[253] - (w[11] * w[463] - w[10] * w[438] + in[1] * w[462]) - w[4] * w[572] - w[6] * w[602] - w[13] * t698);
  const double t701 = w[593] + (in[7] * t671 + w[0] * t670) + w[9] * (t680 - (w[5] * t649 + w[6] * w[619]) - w[13] * t691);
  const double t702 = w[594] + (in[7] * t672 + w[0] * t671) + w[9] * (t681 - (w[5] * t650 + w[6] * t649) - w[13] * t692);
  const double t703 = w[595] + (in[7] * t673 + w[0] * t672) + w[9] * (t682 - (w[5] * t651 + w[6] * t650) - w[13] * t693);
  const double t704 = w[596] + (in[7] * t674 + w[0] * t673) + w[9] * (t683 - (w[5] * t652 + w[6] * t651) - w[13] * t694);
  const double t705 = w[597] + (in[7] * t675 + w[0] * t674) + w[9] * (t684 - (w[5] * t653 + w[6] * t652) - w[13] * t695);
  const double t706 = w[598] + (in[7] * t676 + w[0] * t675) + w[9] * (t685 - (w[5] * t654 + w[6] * t653) - w[13] * t696);
  const double t707 = w[599] - (in[7] * t677 - w[0] * t676) + w[9] * (t686 - (w[5] * w[602] + w[6] * t654) - w[13] * t697);
  const double t708 = t679 + w[9] * (w[13] * t688 - (w[8] * w[253] + (in[1] * w[463] - w[11] * w[438])));
  const double t709 = w[7] * w[275] + w[8] * w[274] - (w[10] * w[467] + w[11] * w[466] + in[1] * w[465]) - (w[3] * w[584] + w[4] * w[583]);
  const double t710 = w[7] * w[276] + w[8] * w[275] - (w[10] * w[468] + w[11] * w[467] + in[1] * w[466]) - (w[3] * w[585] + w[4] * w[584]);
  const double t711 = w[7] * w[277] + w[8] * w[276] - (w[10] * w[469] + w[11] * w[468] + in[1] * w[467]) - (w[3] * w[586] + w[4] * w[585]);
  const double t712 = w[7] * w[278] + w[8] * w[277] - (w[10] * w[470] + w[11] * w[469] + in[1] * w[468]) - (w[3] * w[587] + w[4] * w[586]);
  const double t713 = w[7] * w[279] + w[8] * w[278] - (w[10] * w[471] + w[11] * w[470] + in[1] * w[469]) - (w[3] * w[588] + w[4] * w[587]);
  const double t714 = w[7] * w[280] + w[8] * w[279] - (w[10] * w[472] + w[11] * w[471] + in[1] * w[470]) - (w[3] * w[589] + w[4] * w[588]);
  const double t715 = w[7] * w[281] + w[8] * w[280] - (w[10] * w[473] + w[11] * w[472] + in[1] * w[471]) + (w[3] * w[590] - w[4] * w[589]);
  const double t716 = w[7] * w[274] + w[8] * w[273] - (w[10] * w[466] + w[11] * w[465]) - (w[3] * w[583] + w[4] * w[582]) - (w[5] * t662 + w[6] * t661);
  const double t717 = w[9] * (w[7] * w[273] - w[10] * w[465] - w[3] * w[582] - w[5] * t661 + w[12] * t689);
  const double t718 = w[9] * (w[8] * w[281] - w[7] * w[272] - (w[10] * w[464] + w[11] * w[473] + in[1] * w[472]) + w[4] * w[590] - w[6] * t660 + w[12] * t698);
  w[646] = w[1] * w[282] - w[7] * w[474] - in[6] * w[591] + in[7] * t669 + t699 - t717;
  w[647] = t678 + w[9] * (t687 - w[13] * t690) - w[9] * (t716 + w[12] * t690);
  w[648] = t701 - w[9] * (t709 - (w[5] * t663 + w[6] * t662) + w[12] * t691);
  w[649] = t702 - w[9] * (t710 - (w[5] * t664 + w[6] * t663) + w[12] * t692);
  w[650] = t703 - w[9] * (t711 - (w[5] * t665 + w[6] * t664) + w[12] * t693);
  w[651] = t704 - w[9] * (t712 - (w[5] * t666 + w[6] * t665) + w[12] * t694);
  w[652] = t705 - w[9] * (t713 - (w[5] * t667 + w[6] * t666) + w[12] * t695);
  w[653] = t706 - w[9] * (t714 - (w[5] * t668 + w[6] * t667) + w[12] * t696);
  w[654] = t707 - w[9] * (t715 - (w[5] * t660 + w[6] * t668) + w[12] * t697);
  w[655] = w[600] - (w[0] * t677 - in[7] * w[601]) + t700 - t718;
  w[656] = t708 + w[9] * (w[8] * w[272] + (w[11] * w[464] + in[1] * w[473]) + w[12] * t688);
  w[657] = w[2] * w[132] + in[0] * w[291] + w[9] * (in[1] * w[438]) + w[9] * (in[1] * w[464]);
  w[658] = w[5] * w[198] - w[133] - w[12] * w[96] + w[13] * w[117];
  w[659] = w[5] * w[199] + w[6] * w[198] - w[134] - w[12] * w[97] + w[13] * w[118];
  w[660] = w[5] * w[200] + w[6] * w[199] - w[135] - w[12] * w[98] + w[13] * w[119];
  w[661] = w[5] * w[201] + w[6] * w[200] - w[136] - w[12] * w[99] + w[13] * w[120];
  w[662] = w[5] * w[202] + w[6] * w[201] - w[137] - w[12] * w[100] + w[13] * w[121];
  w[663] = w[5] * w[203] + w[6] * w[202] - w[138] - w[12] * w[101] + w[13] * w[122];
  w[664] = w[6] * w[203] - w[139] - w[12] * w[102] + w[13] * w[123];
  w[665] = w[140] + w[12] * w[81] + w[13] * w[109];
  w[666] = in[1] * w[55];
  w[667] = w[10] * w[68] - w[5] * w[204] + w[12] * w[162] + w[13] * w[183];
  w[668] = w[10] * w[69] + w[11] * w[68] - (w[5] * w[205] + w[6] * w[204]) + w[12] * w[163] + w[13] * w[184];
}

[[gnu::noinline]] void tf_part4(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t742 = w[669] = w[10] * w[70] + w[11] * w[69] + in[1] * w[68] - (w[5] * w[206] + w[6] * w[205]) + w[12] * w[164] + w[13] * w[185];
  const double t743 = w[670] = w[10] * w[71] + w[11] * w[70] + in[1] * w[69] - (w[5] * w[207] + w[6] * w[206]) + w[12] * w[165] + w[13] * w[186];
  const double t744 = w[671] = w[10] * w[72] + w[11] * w[71] + in[1] * w[70] - (w[5] * w[208] + w[6] * w[207]) + w[12] * w[166] + w[13] * w[187];
  const double t745 = w[672] = w[10] * w[73] + w[11] * w[72] + in[1] * w[71] - (w[5] * w[209] + w[6] * w[208]) + w[12] * w[167] + w[13] * w[188];
  const double t746 = w[673] = w[10] * w[55] + w[11] * w[73] + in[1] * w[72] - w[6] * w[209] + w[12] * w[168] + w[13] * w[189];
  const double t747 = w[674] = w[11] * w[55] + in[1] * w[73] + w[12] * w[147] + w[13] * w[175];
  const double t748 = w[675] = in[1] * w[203];
  const double t749 = w[676] = w[3] * w[204] - w[10] * w[198] + w[12] * w[225] + w[13] * w[239];
  const double t750 = w[677] = w[3] * w[205] + w[4] * w[204] - (w[10] * w[199] + w[11] * w[198]) + w[12] * w[226] + w[13] * w[240];
  const double t751 = w[678] = w[3] * w[206] + w[4] * w[205] - (w[10] * w[200] + w[11] * w[199] + in[1] * w[198]) + w[12] * w[227] + w[13] * w[241];
  const double t752 = w[679] = w[3] * w[207] + w[4] * w[206] - (w[10] * w[201] + w[11] * w[200] + in[1] * w[199]) + w[12] * w[228] + w[13] * w[242];
  const double t753 = w[680] = w[3] * w[208] + w[4] * w[207] - (w[10] * w[202] + w[11] * w[201] + in[1] * w[200]) + w[12] * w[229] + w[13] * w[243];
  const double t754 = w[681] = w[3] * w[209] + w[4] * w[208] - (w[10] * w[203] + w[11] * w[202] + in[1] * w[201]) + w[12] * w[230] + w[13] * w[244];
  const double t755 = w[682] = w[4] * w[209] - (w[11] * w[203] + in[1] * w[202]) + w[12] * w[231] + w[13] * w[245];
  const double t756 = w[683] = in[1] * w[81];
  const double t757 = w[684] = w[3] * w[162] - w[10] * w[96] + w[5] * w[225] + w[13] * w[255];
  const double t758 = w[685] = w[3] * w[163] + w[4] * w[162] - (w[10] * w[97] + w[11] * w[96]) + (w[5] * w[226] + w[6] * w[225]) + w[13] * w[256];
  const double t759 = w[686] = w[3] * w[164] + w[4] * w[163] - (w[10] * w[98] + w[11] * w[97] + in[1] * w[96]) + (w[5] * w[227] + w[6] * w[226]) + w[13] * w[257];
  const double t760 = w[687] = w[3] * w[165] + w[4] * w[164] - (w[10] * w[99] + w[11] * w[98] + in[1] * w[97]) + (w[5] * w[228] + w[6] * w[227]) + w[13] * w[258];
  const double t761 = w[688] = w[3] * w[166] + w[4] * w[165] - (w[10] * w[100] + w[11] * w[99] + in[1] * w[98]) + (w[5] * w[229] + w[6] * w[228]) + w[13] * w[259];
  const double t762 = w[689] = w[3] * w[167] + w[4] * w[166] - (w[10] * w[101] + w[11] * w[100] + in[1] * w[99]) + (w[5] * w[230] + w[6] * w[229]) + w[13] * w[260];
  const double t763 = w[690] = w[3] * w[168] + w[4] * w[167] - (w[10] * w[102] + w[11] * w[101] + in[1] * w[100]) + (w[5] * w[231] + w[6] * w[230]) + w[13] * w[261];
  const double t764 = w[691] = w[3] * w[147] + w[4] * w[168] - (w[10] * w[81] + w[11] * w[102] + in[1] * w[101]) + w[6] * w[231] + w[13] * w[262];
  const double t765 = w[692] = w[4] * w[147] - (w[11] * w[81] + in[1] * w[102]) + w[13] * w[254];
  const double t766 = w[693] = in[1] * w[109];
  const double t767 = w[694] = w[10] * w[117] + w[3] * w[183] + w[5] * w[239] - w[12] * w[255];
  const double t768 = w[695] = w[10] * w[118] + w[11] * w[117] + (w[3] * w[184] + w[4] * w[183]) + (w[5] * w[240] + w[6] * w[239]) - w[12] * w[256];
  const double t769 = w[696] = w[10] * w[119] + w[11] * w[118] + in[1] * w[117] + (w[3] * w[185] + w[4] * w[184]) + (w[5] * w[241] + w[6] * w[240]) - w[12] * w[257];
  const double t770 = w[697] = w[10] * w[120] + w[11] * w[119] + in[1] * w[118] + (w[3] * w[186] + w[4] * w[185]) + (w[5] * w[242] + w[6] * w[241]) - w[12] * w[258];
  const double t771 = w[698] = w[10] * w[121] + w[11] * w[120] + in[1] * w[119] + (w[3] * w[187] + w[4] * w[186]) + (w[5] * w[243] + w[6] * w[242]) - w[12] * w[259];
  const double t772 = w[699] = w[10] * w[122] + w[11] * w[121] + in[1] * w[120] + (w[3] * w[188] + w[4] * w[187]) + (w[5] * w[244] + w[6] * w[243]) - w[12] * w[260];
  const double t773 = w[700] = w[10] * w[123] + w[11] * w[122] + in[1] * w[121] + (w[3] * w[189] + w[4] * w[188]) + (w[5] * w[245] + w[6] * w[244]) - w[12] * w[261];
  const double t774 = w[701] = w[11] * w[123] - w[10] * w[109] + in[1] * w[122] + (w[3] * w[175] + w[4] * w[189]) + w[6] * w[245] - w[12] * w[262];
  const double t775 = w[702] = in[1] * w[123] - w[11] * w[109] + w[4] * w[175] - w[12] * w[254];
  const double t776 = w[7] * w[658] + in[6] * w[667] - in[7] * t749 - w[9] * t757 + w[9] * t767;
  const double t777 = w[7] * w[659] + w[8] * w[658] + (in[6] * w[668] + w[0] * w[667]) - (in[7] * t750 + w[0] * t749) - w[9] * t758 + w[9] * t768;
  const double t778 = w[7] * w[660] + w[8] * w[659] + (in[6] * t742 + w[0] * w[668]) - (in[7] * t751 + w[0] * t750) - w[9] * t759 + w[9] * t769;
  const double t779 = w[7] * w[661] + w[8] * w[660] + (in[6] * t743 + w[0] * t742) - (in[7] * t752 + w[0] * t751) - w[9] * t760 + w[9] * t770;
  const double t780 = w[7] * w[662] + w[8] * w[661] + (in[6] * t744 + w[0] * t743) - (in[7] * t753 + w[0] * t752) - w[9] * t761 + w[9] * t771;
  const double t781 = w[7] * w[663] + w[8] * w[662] + (in[6] * t745 + w[0] * t744) - (in[7] * t754 + w[0] * t753) - w[9] * t762 + w[9] * t772;
  const double t782 = w[7] * w[664] + w[8] * w[663] + (in[6] * t746 + w[0] * t745) - (in[7] * t755 + w[0] * t754) - w[9] * t763 + w[9] * t773;
  const double t783 = w[8] * w[664] - w[7] * w[665] + (in[6] * t747 + w[0] * t746) + (in[7] * t748 - w[0] * t755) - w[9] * t764 + w[9] * t774;
  const double t784 = in[6] * w[666] + w[0] * t747 - w[8] * w[665] + w[0] * t748 - w[9] * t765 + w[9] * t775;
  const double t785 = w[0] * w[666] + w[9] * t756 - w[9] * t766;
  w[703] = in[8] * t776;
  w[704] = in[8] * t777 + in[10] * t776;
  w[705] = in[8] * t778 + in[10] * t777;
  w[706] = in[8] * t779 + in[10] * t778;
  w[707] = in[8] * t780 + in[10] * t779;
  w[708] = in[8] * t781 + in[10] * t780;
  w[709] = in[8] * t782 + in[10] * t781;
  w[710] = in[8] * t783 + in[10] * t782;
  w[711] = in[8] * t784 + in[10] * t783;
  w[712] = in[8] * t785 + in[10] * t784;
  w[713] = in[10] * t785;
  const double t797 = w[714] = in[12] * w[56] + in[13] * w[62];
  const double t798 = w[715] = in[12] * w[57] + in[13] * w[63];
  const double t799 = w[716] = in[12] * w[58] + in[13] * w[64];
  const double t800 = w[717] = in[12] * w[59] + in[13] * w[65];
  const double t801 = w[718] = in[12] * w[60] + in[13] * w[66];
  const double t802 = w[719] = in[12] * w[61] + in[13] * w[67];
  const double t803 = w[720] = in[2] * w[54];
  const double t804 = w[721] = w[14] * w[50] + in[12] * w[75] + in[13] * w[103];
  const double t805 = w[722] = w[14] * w[51] + w[15] * w[50] + in[12] * w[76] + in[13] * w[104];
  const double t806 = w[723] = w[14] * w[52] + w[15] * w[51] + in[2] * w[50] + in[12] * w[77] + in[13] * w[105];
  const double t807 = w[724] = w[14] * w[53] + w[15] * w[52] + in[2] * w[51] + in[12] * w[78] + in[13] * w[106];
  const double t808 = w[725] = w[14] * w[54] + w[15] * w[53] + in[2] * w[52] + in[12] * w[79] + in[13] * w[107];
  const double t809 = w[726] = w[15] * w[54] + in[2] * w[53] + in[12] * w[80] + in[13] * w[108];
  const double t810 = w[727] = in[2] * w[61];
  const double t811 = w[728] = w[110] - w[14] * w[56];
  const double t812 = w[729] = w[111] - (w[14] * w[57] + w[15] * w[56]);
  const double t813 = w[730] = w[112] - (w[14] * w[58] + w[15] * w[57] + in[2] * w[56]);
  const double t814 = w[731] = w[113] - (w[14] * w[59] + w[15] * w[58] + in[2] * w[57]);
  const double t815 = w[732] = w[114] - (w[14] * w[60] + w[15] * w[59] + in[2] * w[58]);
  const double t816 = w[733] = w[115] - (w[14] * w[61] + w[15] * w[60] + in[2] * w[59]);
  const double t817 = w[734] = w[116] - (w[15] * w[61] + in[2] * w[60]);
  const double t818 = w[735] = in[2] * w[67];
  const double t819 = w[736] = w[14] * w[62] + w[89];
  const double t820 = w[737] = w[14] * w[63] + w[15] * w[62] + w[90];
  const double t821 = w[738] = w[14] * w[64] + w[15] * w[63] + in[2] * w[62] + w[91];
  const double t822 = w[739] = w[14] * w[65] + w[15] * w[64] + in[2] * w[63] + w[92];
  const double t823 = w[740] = w[14] * w[66] + w[15] * w[65] + in[2] * w[64] + w[93];
  const double t824 = w[741] = w[14] * w[67] + w[15] * w[66] + in[2] * w[65] + w[94];
  const double t825 = w[742] = w[15] * w[67] + in[2] * w[66] + w[95];
  w[743] = w[3] * t797 - w[5] * t804 + w[12] * t811 - w[13] * t819;
  w[744] = w[3] * t798 + w[4] * t797 - (w[5] * t805 + w[6] * t804) + w[12] * t812 - w[13] * t820;
  w[745] = w[3] * t799 + w[4] * t798 - (w[5] * t806 + w[6] * t805) + w[12] * t813 - w[13] * t821;
  w[746] = w[3] * t800 + w[4] * t799 - (w[5] * t807 + w[6] * t806) + w[12] * t814 - w[13] * t822;
  w[747] = w[3] * t801 + w[4] * t800 - (w[5] * t808 + w[6] * t807) + w[12] * t815 - w[13] * t823;
  w[748] = w[3] * t802 + w[4] * t801 - (w[5] * t809 + w[6] * t808) + w[12] * t816 - w[13] * t824;
  w[749] = w[4] * t802 - (w[5] * t803 + w[6] * t809) + w[12] * t817 - w[13] * t825;
  w[750] = w[6] * t803 + w[12] * t810 + w[13] * t818;
  w[751] = in[1] * t802;
  const double t835 = w[752] = w[3] * w[50] + in[12] * w[141] + in[13] * w[169];
  const double t836 = w[753] = w[3] * w[51] + w[4] * w[50] + in[12] * w[142] + in[13] * w[170];
  const double t837 = w[754] = w[3] * w[52] + w[4] * w[51] + in[12] * w[143] + in[13] * w[171];
  const double t838 = w[755] = w[3] * w[53] + w[4] * w[52] + in[12] * w[144] + in[13] * w[172];
  const double t839 = w[756] = w[3] * w[54] + w[4] * w[53] + in[12] * w[145] + in[13] * w[173];
  const double t840 = w[757] = w[4] * w[54] + in[12] * w[146] + in[13] * w[174];
  const double t841 = w[758] = w[3] * w[56] + w[176];
  const double t842 = w[759] = w[3] * w[57] + w[4] * w[56] + w[177];
  const double t843 = w[760] = w[3] * w[58] + w[4] * w[57] + w[178];
  const double t844 = w[761] = w[3] * w[59] + w[4] * w[58] + w[179];
  const double t845 = w[762] = w[3] * w[60] + w[4] * w[59] + w[180];
  const double t846 = w[763] = w[3] * w[61] + w[4] * w[60] + w[181];
  const double t847 = w[764] = w[4] * w[61] + w[182];
  const double t848 = w[765] = w[3] * w[62] - w[155];
  const double t849 = w[766] = w[3] * w[63] + w[4] * w[62] - w[156];
  const double t850 = w[767] = w[3] * w[64] + w[4] * w[63] - w[157];
  const double t851 = w[768] = w[3] * w[65] + w[4] * w[64] - w[158];
  const double t852 = w[769] = w[3] * w[66] + w[4] * w[65] - w[159];
  const double t853 = w[770] = w[3] * w[67] + w[4] * w[66] - w[160];
  const double t854 = w[771] = w[4] * w[67] - w[161];
  w[772] = w[5] * t835 - w[10] * t797 + w[12] * t841 + w[13] * t848;
  w[773] = w[5] * t836 + w[6] * t835 - (w[10] * t798 + w[11] * t797) + w[12] * t842 + w[13] * t849;
  w[774] = w[5] * t837 + w[6] * t836 - (w[10] * t799 + w[11] * t798 + in[1] * t797) + w[12] * t843 + w[13] * t850;
  w[775] = w[5] * t838 + w[6] * t837 - (w[10] * t800 + w[11] * t799 + in[1] * t798) + w[12] * t844 + w[13] * t851;
  w[776] = w[5] * t839 + w[6] * t838 - (w[10] * t801 + w[11] * t800 + in[1] * t799) + w[12] * t845 + w[13] * t852;
  w[777] = w[5] * t840 + w[6] * t839 - (w[10] * t802 + w[11] * t801 + in[1] * t800) + w[12] * t846 + w[13] * t853;
  w[778] = w[6] * t840 - (w[11] * t802 + in[1] * t801) + w[12] * t847 + w[13] * t854;
  w[779] = in[1] * t803;
  w[780] = in[2] * w[146];
  w[781] = w[14] * w[141] - w[3] * w[75] + w[232];
  w[782] = w[14] * w[142] + w[15] * w[141] - (w[3] * w[76] + w[4] * w[75]) + w[233];
  w[783] = w[14] * w[143] + w[15] * w[142] + in[2] * w[141] - (w[3] * w[77] + w[4] * w[76]) + w[234];
  w[784] = w[14] * w[144] + w[15] * w[143] + in[2] * w[142] - (w[3] * w[78] + w[4] * w[77]) + w[235];
  w[785] = w[14] * w[145] + w[15] * w[144] + in[2] * w[143] - (w[3] * w[79] + w[4] * w[78]) + w[236];
  w[786] = w[14] * w[146] + w[15] * w[145] + in[2] * w[144] - (w[3] * w[80] + w[4] * w[79]) + w[237];
  w[787] = w[15] * w[146] + in[2] * w[145] - w[4] * w[80] + w[238];
  w[788] = in[2] * w[174];
  w[789] = w[14] * w[169] - w[3] * w[103] - w[218];
  w[790] = w[14] * w[170] + w[15] * w[169] - (w[3] * w[104] + w[4] * w[103]) - w[219];
}

[[gnu::noinline]] void tf_part5(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t874 = w[791] = w[14] * w[171] + w[15] * w[170] + in[2] * w[169] - (w[3] * w[105] + w[4] * w[104]) - w[220];
  const double t875 = w[792] = w[14] * w[172] + w[15] * w[171] + in[2] * w[170] - (w[3] * w[106] + w[4] * w[105]) - w[221];
  const double t876 = w[793] = w[14] * w[173] + w[15] * w[172] + in[2] * w[171] - (w[3] * w[107] + w[4] * w[106]) - w[222];
  const double t877 = w[794] = w[14] * w[174] + w[15] * w[173] + in[2] * w[172] - (w[3] * w[108] + w[4] * w[107]) - w[223];
  const double t878 = w[795] = w[15] * w[174] + in[2] * w[173] - w[4] * w[108] - w[224];
  const double t879 = w[796] = w[10] * w[721] - w[3] * w[752] + w[12] * w[781] + w[13] * w[789];
  const double t880 = w[797] = w[10] * w[722] + w[11] * w[721] - (w[3] * w[753] + w[4] * w[752]) + w[12] * w[782] + w[13] * w[790];
  const double t881 = w[798] = w[10] * w[723] + w[11] * w[722] + in[1] * w[721] - (w[3] * w[754] + w[4] * w[753]) + w[12] * w[783] + w[13] * t874;
  const double t882 = w[799] = w[10] * w[724] + w[11] * w[723] + in[1] * w[722] - (w[3] * w[755] + w[4] * w[754]) + w[12] * w[784] + w[13] * t875;
  const double t883 = w[800] = w[10] * w[725] + w[11] * w[724] + in[1] * w[723] - (w[3] * w[756] + w[4] * w[755]) + w[12] * w[785] + w[13] * t876;
  const double t884 = w[801] = w[10] * w[726] + w[11] * w[725] + in[1] * w[724] - (w[3] * w[757] + w[4] * w[756]) + w[12] * w[786] + w[13] * t877;
  const double t885 = w[802] = w[10] * w[720] + w[11] * w[726] + in[1] * w[725] - w[4] * w[757] + w[12] * w[787] + w[13] * t878;
  const double t886 = w[803] = w[11] * w[720] + in[1] * w[726] + w[12] * w[780] + w[13] * w[788];
  const double t887 = w[804] = in[1] * w[727];
  const double t888 = w[805] = in[2] * w[154];
  const double t889 = w[806] = w[3] * w[82] + w[14] * w[148];
  const double t890 = w[807] = w[3] * w[83] + w[4] * w[82] + (w[14] * w[149] + w[15] * w[148]);
  const double t891 = w[808] = w[3] * w[84] + w[4] * w[83] + (w[14] * w[150] + w[15] * w[149] + in[2] * w[148]);
  const double t892 = w[809] = w[3] * w[85] + w[4] * w[84] + (w[14] * w[151] + w[15] * w[150] + in[2] * w[149]);
  const double t893 = w[810] = w[3] * w[86] + w[4] * w[85] + (w[14] * w[152] + w[15] * w[151] + in[2] * w[150]);
  const double t894 = w[811] = w[3] * w[87] + w[4] * w[86] + (w[14] * w[153] + w[15] * w[152] + in[2] * w[151]);
  const double t895 = w[812] = w[3] * w[88] + w[4] * w[87] + (w[14] * w[154] + w[15] * w[153] + in[2] * w[152]);
  const double t896 = w[813] = w[4] * w[88] + (w[15] * w[154] + in[2] * w[153]);
  const double t897 = w[814] = w[10] * w[728] + w[3] * w[758] + w[5] * w[781] - w[13] * t889;
  const double t898 = w[815] = w[10] * w[729] + w[11] * w[728] + (w[3] * w[759] + w[4] * w[758]) + (w[5] * w[782] + w[6] * w[781]) - w[13] * t890;
  const double t899 = w[816] = w[10] * w[730] + w[11] * w[729] + in[1] * w[728] + (w[3] * w[760] + w[4] * w[759]) + (w[5] * w[783] + w[6] * w[782]) - w[13] * t891;
  const double t900 = w[817] = w[10] * w[731] + w[11] * w[730] + in[1] * w[729] + (w[3] * w[761] + w[4] * w[760]) + (w[5] * w[784] + w[6] * w[783]) - w[13] * t892;
  const double t901 = w[818] = w[10] * w[732] + w[11] * w[731] + in[1] * w[730] + (w[3] * w[762] + w[4] * w[761]) + (w[5] * w[785] + w[6] * w[784]) - w[13] * t893;
  const double t902 = w[819] = w[10] * w[733] + w[11] * w[732] + in[1] * w[731] + (w[3] * w[763] + w[4] * w[762]) + (w[5] * w[786] + w[6] * w[785]) - w[13] * t894;
  const double t903 = w[820] = w[10] * w[734] + w[11] * w[733] + in[1] * w[732] + (w[3] * w[764] + w[4] * w[763]) + (w[5] * w[787] + w[6] * w[786]) - w[13] * t895;
  const double t904 = w[821] = w[11] * w[734] - w[10] * w[727] + in[1] * w[733] + w[4] * w[764] + (w[5] * w[780] + w[6] * w[787]) - w[13] * t896;
  const double t905 = w[822] = in[1] * w[734] - w[11] * w[727] + w[6] * w[780] - w[13] * t888;
  const double t906 = w[823] = in[1] * w[735];
  const double t907 = w[824] = w[3] * w[765] - w[10] * w[736] + w[5] * w[789] + w[12] * t889;
  const double t908 = w[825] = w[3] * w[766] + w[4] * w[765] - (w[10] * w[737] + w[11] * w[736]) + (w[5] * w[790] + w[6] * w[789]) + w[12] * t890;
  const double t909 = w[826] = w[3] * w[767] + w[4] * w[766] - (w[10] * w[738] + w[11] * w[737] + in[1] * w[736]) + (w[5] * t874 + w[6] * w[790]) + w[12] * t891;
  const double t910 = w[827] = w[3] * w[768] + w[4] * w[767] - (w[10] * w[739] + w[11] * w[738] + in[1] * w[737]) + (w[5] * t875 + w[6] * t874) + w[12] * t892;
  const double t911 = w[828] = w[3] * w[769] + w[4] * w[768] - (w[10] * w[740] + w[11] * w[739] + in[1] * w[738]) + (w[5] * t876 + w[6] * t875) + w[12] * t893;
  const double t912 = w[829] = w[3] * w[770] + w[4] * w[769] - (w[10] * w[741] + w[11] * w[740] + in[1] * w[739]) + (w[5] * t877 + w[6] * t876) + w[12] * t894;
  const double t913 = w[830] = w[3] * w[771] + w[4] * w[770] - (w[10] * w[742] + w[11] * w[741] + in[1] * w[740]) + (w[5] * t878 + w[6] * t877) + w[12] * t895;
  const double t914 = w[831] = w[4] * w[771] - (w[10] * w[735] + w[11] * w[742] + in[1] * w[741]) + (w[5] * w[788] + w[6] * t878) + w[12] * t896;
  const double t915 = w[832] = w[6] * w[788] - (w[11] * w[735] + in[1] * w[742]) + w[12] * t888;
  const double t916 = w[7] * w[743] + in[6] * w[772] - in[7] * t879 - w[9] * t897 + w[9] * t907;
  const double t917 = w[7] * w[744] + w[8] * w[743] + (in[6] * w[773] + w[0] * w[772]) - (in[7] * t880 + w[0] * t879) - w[9] * t898 + w[9] * t908;
  const double t918 = w[7] * w[745] + w[8] * w[744] + (in[6] * w[774] + w[0] * w[773]) - (in[7] * t881 + w[0] * t880) - w[9] * t899 + w[9] * t909;
  const double t919 = w[7] * w[746] + w[8] * w[745] + (in[6] * w[775] + w[0] * w[774]) - (in[7] * t882 + w[0] * t881) - w[9] * t900 + w[9] * t910;
  const double t920 = w[7] * w[747] + w[8] * w[746] + (in[6] * w[776] + w[0] * w[775]) - (in[7] * t883 + w[0] * t882) - w[9] * t901 + w[9] * t911;
  const double t921 = w[7] * w[748] + w[8] * w[747] + (in[6] * w[777] + w[0] * w[776]) - (in[7] * t884 + w[0] * t883) - w[9] * t902 + w[9] * t912;
  const double t922 = w[7] * w[749] + w[8] * w[748] + (in[6] * w[778] + w[0] * w[777]) - (in[7] * t885 + w[0] * t884) - w[9] * t903 + w[9] * t913;
  const double t923 = w[8] * w[749] - w[7] * w[750] - (in[6] * w[751] - w[0] * w[778]) - (in[7] * t886 + w[0] * t885) - w[9] * t904 + w[9] * t914;
  const double t924 = w[9] * t915 - (w[8] * w[750] + w[0] * w[751] + (in[7] * w[779] + w[0] * t886) + w[9] * t905);
  const double t925 = w[9] * t887 - w[0] * w[779] - w[9] * t906;
  const double t926 = w[833] = in[9] * t916;
  w[834] = -t926;
  const double t928 = w[835] = in[9] * t917 + in[11] * t916;
  w[836] = -t928;
  const double t930 = w[837] = in[9] * t918 + in[11] * t917;
  w[838] = -t930;
  const double t932 = w[839] = in[9] * t919 + in[11] * t918;
  w[840] = -t932;
  const double t934 = w[841] = in[9] * t920 + in[11] * t919;
  w[842] = -t934;
  const double t936 = w[843] = in[9] * t921 + in[11] * t920;
  w[844] = -t936;
  const double t938 = w[845] = in[9] * t922 + in[11] * t921;
  w[846] = -t938;
  const double t940 = w[847] = in[9] * t923 + in[11] * t922;
  w[848] = -t940;
  const double t942 = w[849] = in[9] * t924 + in[11] * t923;
  w[850] = -t942;
  const double t944 = w[851] = in[9] * t925 + in[11] * t924;
  w[852] = -t944;
  const double t946 = w[853] = in[11] * t925;
  w[854] = -t946;
  const double t948 = w[855] = w[293] - in[6] * w[190] - in[7] * w[246] - w[9] * w[263] + w[9] * w[273];
  const double t949 = w[856] = w[294] - (in[6] * w[191] + w[0] * w[190]) - (in[7] * w[247] + w[0] * w[246]) - w[9] * w[264] + w[9] * w[274];
  const double t950 = w[857] = w[295] - (in[6] * w[192] + w[0] * w[191]) - (in[7] * w[248] + w[0] * w[247]) - w[9] * w[265] + w[9] * w[275];
  const double t951 = w[858] = w[296] - (in[6] * w[193] + w[0] * w[192]) - (in[7] * w[249] + w[0] * w[248]) - w[9] * w[266] + w[9] * w[276];
  const double t952 = w[859] = w[297] - (in[6] * w[194] + w[0] * w[193]) - (in[7] * w[250] + w[0] * w[249]) - w[9] * w[267] + w[9] * w[277];
  const double t953 = w[860] = w[298] - (in[6] * w[195] + w[0] * w[194]) - (in[7] * w[251] + w[0] * w[250]) - w[9] * w[268] + w[9] * w[278];
  const double t954 = w[861] = w[299] - (in[6] * w[196] + w[0] * w[195]) - (in[7] * w[252] + w[0] * w[251]) - w[9] * w[269] + w[9] * w[279];
  const double t955 = w[862] = w[300] - (in[6] * w[197] + w[0] * w[196]) + (in[7] * w[210] - w[0] * w[252]) - w[9] * w[270] + w[9] * w[280];
  const double t956 = w[863] = w[301] - w[0] * w[197] + w[0] * w[210] - w[9] * w[271] + w[9] * w[281];
  const double t957 = w[864] = w[302] + w[9] * w[253] - w[9] * w[272];
  w[865] = -t948;
  w[866] = -t949;
  w[867] = -t950;
  w[868] = -t951;
  w[869] = -t952;
  w[870] = -t953;
  w[871] = -t954;
  w[872] = -t955;
  w[873] = -t956;
  w[874] = -t957;
  w[875] = in[0] * w[665];
  w[876] = w[7] * w[68] - w[5] * w[377] + w[12] * w[330] + w[13] * w[357];
  const double t970 = w[877] = w[7] * w[69] + w[8] * w[68] - (w[5] * w[378] + w[6] * w[377]) + w[12] * w[331] + w[13] * w[358];
  const double t971 = w[878] = w[7] * w[70] + w[8] * w[69] - (w[5] * w[379] + w[6] * w[378]) + w[12] * w[332] + w[13] * w[359];
  const double t972 = w[879] = w[7] * w[71] + w[8] * w[70] - (w[5] * w[380] + w[6] * w[379]) + w[12] * w[333] + w[13] * w[360];
  const double t973 = w[880] = w[7] * w[72] + w[8] * w[71] - (w[5] * w[381] + w[6] * w[380]) + w[12] * w[334] + w[13] * w[361];
  const double t974 = w[881] = w[7] * w[73] + w[8] * w[72] - (w[5] * w[382] + w[6] * w[381]) + w[12] * w[335] + w[13] * w[362];
  const double t975 = w[882] = w[7] * w[55] + w[8] * w[73] - w[6] * w[382] + w[12] * w[336] + w[13] * w[363];
  w[883] = w[8] * w[55] + w[12] * w[315] - w[13] * w[349];
  w[884] = w[478] - w[7] * w[198] - w[12] * w[404] + w[13] * w[424];
  const double t978 = w[885] = w[479] - (w[7] * w[199] + w[8] * w[198]) - w[12] * w[405] + w[13] * w[425];
  const double t979 = w[886] = w[480] - (w[7] * w[200] + w[8] * w[199]) - w[12] * w[406] + w[13] * w[426];
  const double t980 = w[887] = w[481] - (w[7] * w[201] + w[8] * w[200]) - w[12] * w[407] + w[13] * w[427];
  const double t981 = w[888] = w[482] - (w[7] * w[202] + w[8] * w[201]) - w[12] * w[408] + w[13] * w[428];
  const double t982 = w[889] = w[483] - (w[7] * w[203] + w[8] * w[202]) - w[12] * w[409] + w[13] * w[429];
  const double t983 = w[890] = w[484] - w[8] * w[203] - w[12] * w[410] + w[13] * w[430];
  w[891] = w[539] - w[7] * w[96] - w[5] * w[404] + w[13] * w[447];
  w[892] = w[540] - (w[7] * w[97] + w[8] * w[96]) - (w[5] * w[405] + w[6] * w[404]) + w[13] * w[448];
  const double t986 = w[893] = w[541] - (w[7] * w[98] + w[8] * w[97]) - (w[5] * w[406] + w[6] * w[405]) + w[13] * w[449];
  const double t987 = w[894] = w[542] - (w[7] * w[99] + w[8] * w[98]) - (w[5] * w[407] + w[6] * w[406]) + w[13] * w[450];
  const double t988 = w[895] = w[543] - (w[7] * w[100] + w[8] * w[99]) - (w[5] * w[408] + w[6] * w[407]) + w[13] * w[451];
  const double t989 = w[896] = w[544] - (w[7] * w[101] + w[8] * w[100]) - (w[5] * w[409] + w[6] * w[408]) + w[13] * w[452];
  const double t990 = w[897] = w[545] - (w[7] * w[102] + w[8] * w[101]) - (w[5] * w[410] + w[6] * w[409]) + w[13] * w[453];
  w[898] = w[546] - (w[7] * w[81] + w[8] * w[102]) - w[6] * w[410] + w[13] * w[454];
  w[899] = w[547] - w[8] * w[81] + w[13] * w[446];
  w[900] = w[1] * w[660] + w[2] * w[659] + in[0] * w[658] + (in[6] * t971 + w[0] * t970) - (in[7] * t979 + w[0] * t978) - w[9] * t986;
  w[901] = w[1] * w[661] + w[2] * w[660] + in[0] * w[659] + (in[6] * t972 + w[0] * t971) - (in[7] * t980 + w[0] * t979) - w[9] * t987;
  w[902] = w[1] * w[662] + w[2] * w[661] + in[0] * w[660] + (in[6] * t973 + w[0] * t972) - (in[7] * t981 + w[0] * t980) - w[9] * t988;
  w[903] = w[1] * w[663] + w[2] * w[662] + in[0] * w[661] + (in[6] * t974 + w[0] * t973) - (in[7] * t982 + w[0] * t981) - w[9] * t989;
  w[904] = w[1] * w[664] + w[2] * w[663] + in[0] * w[662] + (in[6] * t975 + w[0] * t974) - (in[7] * t983 + w[0] * t982) - w[9] * t990;
  w[905] = w[7] * w[117] + w[573] + w[5] * w[424] - w[12] * w[447];
}

[[gnu::noinline]] void tf_part6(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t999 = w[906] = w[7] * w[118] + w[8] * w[117] + w[574] + (w[5] * w[425] + w[6] * w[424]) - w[12] * w[448];
  const double t1000 = w[907] = w[7] * w[119] + w[8] * w[118] + w[575] + (w[5] * w[426] + w[6] * w[425]) - w[12] * w[449];
  const double t1001 = w[908] = w[7] * w[120] + w[8] * w[119] + w[576] + (w[5] * w[427] + w[6] * w[426]) - w[12] * w[450];
  const double t1002 = w[909] = w[7] * w[121] + w[8] * w[120] + w[577] + (w[5] * w[428] + w[6] * w[427]) - w[12] * w[451];
  const double t1003 = w[910] = w[7] * w[122] + w[8] * w[121] + w[578] + (w[5] * w[429] + w[6] * w[428]) - w[12] * w[452];
  const double t1004 = w[911] = w[7] * w[123] + w[8] * w[122] + w[579] + (w[5] * w[430] + w[6] * w[429]) - w[12] * w[453];
  const double t1005 = w[912] = w[8] * w[123] - w[7] * w[109] - w[580] + w[6] * w[430] - w[12] * w[454];
  const double t1006 = w[913] = w[8] * w[109] + w[581] + w[12] * w[446];
  const double t1007 = w[1] * w[658] + in[6] * w[876] - in[7] * w[884] - w[9] * w[891] + w[9] * w[905];
  const double t1008 = w[1] * w[659] + w[2] * w[658] + (in[6] * w[877] + w[0] * w[876]) - (in[7] * w[885] + w[0] * w[884]) - w[9] * w[892] + w[9] * t999;
  const double t1009 = w[900] + w[9] * t1000;
  const double t1010 = w[901] + w[9] * t1001;
  const double t1011 = w[902] + w[9] * t1002;
  const double t1012 = w[903] + w[9] * t1003;
  const double t1013 = w[904] + w[9] * t1004;
  const double t1014 = w[2] * w[664] - w[1] * w[665] + in[0] * w[663] + (in[6] * w[883] + w[0] * w[882]) - w[0] * w[890] - w[9] * w[898] + w[9] * t1005;
  const double t1015 = in[0] * w[664] - w[2] * w[665] + w[0] * w[883] - w[9] * w[899] - w[9] * t1006;
  w[914] = in[8] * t1007;
  w[915] = in[8] * t1008 + in[10] * t1007;
  w[916] = in[8] * t1009 + in[10] * t1008;
  w[917] = in[8] * t1010 + in[10] * t1009;
  w[918] = in[8] * t1011 + in[10] * t1010;
  w[919] = in[8] * t1012 + in[10] * t1011;
  w[920] = in[8] * t1013 + in[10] * t1012;
  w[921] = in[8] * t1014 + in[10] * t1013;
  w[922] = in[8] * t1015 + in[10] * t1014;
  w[923] = in[8] * w[875] - in[10] * t1015;
  w[924] = in[10] * w[875];
  const double t1027 = in[0] * w[750];
  const double t1028 = w[925] = in[13] * w[343] - (in[6] * w[50] + in[12] * w[309]);
  const double t1029 = w[926] = in[13] * w[344] - (in[6] * w[51] + w[372] + in[12] * w[310]);
  const double t1030 = w[927] = in[13] * w[345] - (in[6] * w[52] + w[373] + in[12] * w[311]);
  const double t1031 = w[928] = in[13] * w[346] - (in[6] * w[53] + w[374] + in[12] * w[312]);
  const double t1032 = w[929] = in[13] * w[347] - (in[6] * w[54] + w[375] + in[12] * w[313]);
  const double t1033 = w[930] = in[13] * w[348] - (w[376] + in[12] * w[314]);
  const double t1034 = w[931] = in[6] * w[56] - w[350];
  const double t1035 = w[932] = in[6] * w[57] + w[303] - w[351];
  const double t1036 = w[933] = in[6] * w[58] + w[304] - w[352];
  const double t1037 = w[934] = in[6] * w[59] + w[305] - w[353];
  const double t1038 = w[935] = in[6] * w[60] + w[306] - w[354];
  const double t1039 = w[936] = in[6] * w[61] + w[307] - w[355];
  const double t1040 = w[937] = w[308] - w[356];
  const double t1041 = w[938] = in[6] * w[62] + w[323];
  const double t1042 = w[939] = in[6] * w[63] + w[337] + w[324];
  const double t1043 = w[940] = in[6] * w[64] + w[338] + w[325];
  const double t1044 = w[941] = in[6] * w[65] + w[339] + w[326];
  const double t1045 = w[942] = in[6] * w[66] + w[340] + w[327];
  const double t1046 = w[943] = in[6] * w[67] + w[341] + w[328];
  const double t1047 = w[944] = w[342] + w[329];
  const double t1048 = w[945] = w[12] * t1034 - (w[7] * w[714] + w[5] * t1028) + w[13] * t1041;
  const double t1049 = w[946] = w[12] * t1035 - (w[7] * w[715] + w[8] * w[714] + (w[5] * t1029 + w[6] * t1028)) + w[13] * t1042;
  const double t1050 = w[947] = w[12] * t1036 - (w[7] * w[716] + w[8] * w[715] + (w[5] * t1030 + w[6] * t1029)) + w[13] * t1043;
  const double t1051 = w[948] = w[12] * t1037 - (w[7] * w[717] + w[8] * w[716] + (w[5] * t1031 + w[6] * t1030)) + w[13] * t1044;
  const double t1052 = w[949] = w[12] * t1038 - (w[7] * w[718] + w[8] * w[717] + (w[5] * t1032 + w[6] * t1031)) + w[13] * t1045;
  const double t1053 = w[950] = w[12] * t1039 - (w[7] * w[719] + w[8] * w[718] + (w[5] * t1033 + w[6] * t1032)) + w[13] * t1046;
  const double t1054 = w[951] = w[12] * t1040 - (w[8] * w[719] + w[6] * t1033) + w[13] * t1047;
  const double t1055 = w[952] = in[2] * w[314];
  const double t1056 = w[953] = w[14] * w[309] - in[6] * w[75] + w[417];
  const double t1057 = w[954] = w[14] * w[310] + w[15] * w[309] - (in[6] * w[76] + w[384]) + w[418];
  const double t1058 = w[955] = w[14] * w[311] + w[15] * w[310] + in[2] * w[309] - (in[6] * w[77] + w[385]) + w[419];
  const double t1059 = w[956] = w[14] * w[312] + w[15] * w[311] + in[2] * w[310] - (in[6] * w[78] + w[386]) + w[420];
  const double t1060 = w[957] = w[14] * w[313] + w[15] * w[312] + in[2] * w[311] - (in[6] * w[79] + w[387]) + w[421];
  const double t1061 = w[958] = w[14] * w[314] + w[15] * w[313] + in[2] * w[312] - (in[6] * w[80] + w[388]) + w[422];
  const double t1062 = w[959] = w[15] * w[314] + in[2] * w[313] - w[389] + w[423];
  const double t1063 = w[960] = in[2] * w[348];
  const double t1064 = w[961] = in[6] * w[103] + w[14] * w[343] + w[397];
  const double t1065 = w[962] = in[6] * w[104] + w[411] + (w[14] * w[344] + w[15] * w[343]) + w[398];
  const double t1066 = w[963] = in[6] * w[105] + w[412] + (w[14] * w[345] + w[15] * w[344] + in[2] * w[343]) + w[399];
  const double t1067 = w[964] = in[6] * w[106] + w[413] + (w[14] * w[346] + w[15] * w[345] + in[2] * w[344]) + w[400];
  const double t1068 = w[965] = in[6] * w[107] + w[414] + (w[14] * w[347] + w[15] * w[346] + in[2] * w[345]) + w[401];
  const double t1069 = w[966] = in[6] * w[108] + w[415] + (w[14] * w[348] + w[15] * w[347] + in[2] * w[346]) + w[402];
  const double t1070 = w[967] = w[416] + (w[15] * w[348] + in[2] * w[347]) + w[403];
  const double t1071 = w[968] = w[7] * w[721] + w[3] * t1028 + w[12] * t1056 - w[13] * t1064;
  const double t1072 = w[969] = w[7] * w[722] + w[8] * w[721] + (w[3] * t1029 + w[4] * t1028) + w[12] * t1057 - w[13] * t1065;
  const double t1073 = w[970] = w[7] * w[723] + w[8] * w[722] + (w[3] * t1030 + w[4] * t1029) + w[12] * t1058 - w[13] * t1066;
  const double t1074 = w[971] = w[7] * w[724] + w[8] * w[723] + (w[3] * t1031 + w[4] * t1030) + w[12] * t1059 - w[13] * t1067;
  const double t1075 = w[972] = w[7] * w[725] + w[8] * w[724] + (w[3] * t1032 + w[4] * t1031) + w[12] * t1060 - w[13] * t1068;
  const double t1076 = w[973] = w[7] * w[726] + w[8] * w[725] + (w[3] * t1033 + w[4] * t1032) + w[12] * t1061 - w[13] * t1069;
  const double t1077 = w[974] = w[7] * w[720] + w[8] * w[726] + w[4] * t1033 + w[12] * t1062 - w[13] * t1070;
  const double t1078 = w[975] = w[8] * w[720] + w[12] * t1055 - w[13] * t1063;
  const double t1079 = w[976] = in[2] * w[322];
  const double t1080 = w[977] = w[14] * w[316] - in[6] * w[82];
  const double t1081 = w[978] = w[14] * w[317] + w[15] * w[316] - (in[6] * w[83] + w[439]);
  const double t1082 = w[979] = w[14] * w[318] + w[15] * w[317] + in[2] * w[316] - (in[6] * w[84] + w[440]);
  const double t1083 = w[980] = w[14] * w[319] + w[15] * w[318] + in[2] * w[317] - (in[6] * w[85] + w[441]);
  const double t1084 = w[981] = w[14] * w[320] + w[15] * w[319] + in[2] * w[318] - (in[6] * w[86] + w[442]);
  const double t1085 = w[982] = w[14] * w[321] + w[15] * w[320] + in[2] * w[319] - (in[6] * w[87] + w[443]);
  const double t1086 = w[983] = w[14] * w[322] + w[15] * w[321] + in[2] * w[320] - (in[6] * w[88] + w[444]);
  const double t1087 = w[984] = w[15] * w[322] + in[2] * w[321] - w[445];
  const double t1088 = w[985] = w[7] * w[728] + w[3] * t1034 + w[5] * t1056 + w[13] * t1080;
  const double t1089 = w[986] = w[7] * w[729] + w[8] * w[728] + (w[3] * t1035 + w[4] * t1034) + (w[5] * t1057 + w[6] * t1056) + w[13] * t1081;
  const double t1090 = w[987] = w[7] * w[730] + w[8] * w[729] + (w[3] * t1036 + w[4] * t1035) + (w[5] * t1058 + w[6] * t1057) + w[13] * t1082;
  const double t1091 = w[988] = w[7] * w[731] + w[8] * w[730] + (w[3] * t1037 + w[4] * t1036) + (w[5] * t1059 + w[6] * t1058) + w[13] * t1083;
  const double t1092 = w[989] = w[7] * w[732] + w[8] * w[731] + (w[3] * t1038 + w[4] * t1037) + (w[5] * t1060 + w[6] * t1059) + w[13] * t1084;
  const double t1093 = w[990] = w[7] * w[733] + w[8] * w[732] + (w[3] * t1039 + w[4] * t1038) + (w[5] * t1061 + w[6] * t1060) + w[13] * t1085;
  const double t1094 = w[991] = w[7] * w[734] + w[8] * w[733] + (w[3] * t1040 + w[4] * t1039) + (w[5] * t1062 + w[6] * t1061) + w[13] * t1086;
  const double t1095 = w[992] = w[8] * w[734] - w[7] * w[727] + w[4] * t1040 + (w[5] * t1055 + w[6] * t1062) + w[13] * t1087;
  const double t1096 = w[993] = w[6] * t1055 - w[8] * w[727] + w[13] * t1079;
  const double t1097 = w[1] * w[745] + w[2] * w[744] + in[0] * w[743] + (in[6] * t1050 + w[0] * t1049) - (in[7] * t1073 + w[0] * t1072) - w[9] * t1090;
  const double t1098 = w[1] * w[746] + w[2] * w[745] + in[0] * w[744] + (in[6] * t1051 + w[0] * t1050) - (in[7] * t1074 + w[0] * t1073) - w[9] * t1091;
  const double t1099 = w[1] * w[747] + w[2] * w[746] + in[0] * w[745] + (in[6] * t1052 + w[0] * t1051) - (in[7] * t1075 + w[0] * t1074) - w[9] * t1092;
  const double t1100 = w[1] * w[748] + w[2] * w[747] + in[0] * w[746] + (in[6] * t1053 + w[0] * t1052) - (in[7] * t1076 + w[0] * t1075) - w[9] * t1093;
  const double t1101 = w[1] * w[749] + w[2] * w[748] + in[0] * w[747] + (in[6] * t1054 + w[0] * t1053) - (in[7] * t1077 + w[0] * t1076) - w[9] * t1094;
  const double t1102 = w[994] = w[3] * t1041 - w[7] * w[736] - w[5] * t1064 - w[12] * t1080;
  const double t1103 = w[995] = w[3] * t1042 + w[4] * t1041 - (w[7] * w[737] + w[8] * w[736]) - (w[5] * t1065 + w[6] * t1064) - w[12] * t1081;
  const double t1104 = w[996] = w[3] * t1043 + w[4] * t1042 - (w[7] * w[738] + w[8] * w[737]) - (w[5] * t1066 + w[6] * t1065) - w[12] * t1082;
  const double t1105 = w[997] = w[3] * t1044 + w[4] * t1043 - (w[7] * w[739] + w[8] * w[738]) - (w[5] * t1067 + w[6] * t1066) - w[12] * t1083;
  const double t1106 = w[998] = w[3] * t1045 + w[4] * t1044 - (w[7] * w[740] + w[8] * w[739]) - (w[5] * t1068 + w[6] * t1067) - w[12] * t1084;
  const double t1107 = w[999] = w[3] * t1046 + w[4] * t1045 - (w[7] * w[741] + w[8] * w[740]) - (w[5] * t1069 + w[6] * t1068) - w[12] * t1085;
  const double t1108 = w[1000] = w[3] * t1047 + w[4] * t1046 - (w[7] * w[742] + w[8] * w[741]) - (w[5] * t1070 + w[6] * t1069) - w[12] * t1086;
  const double t1109 = w[1001] = w[4] * t1047 - (w[7] * w[735] + w[8] * w[742]) - (w[5] * t1063 + w[6] * t1070) - w[12] * t1087;
  const double t1110 = w[1002] = w[8] * w[735] + w[6] * t1063 + w[12] * t1079;
  const double t1111 = w[1] * w[743] + in[6] * t1048 - in[7] * t1071 - w[9] * t1088 + w[9] * t1102;
  const double t1112 = w[1] * w[744] + w[2] * w[743] + (in[6] * t1049 + w[0] * t1048) - (in[7] * t1072 + w[0] * t1071) - w[9] * t1089 + w[9] * t1103;
  const double t1113 = t1097 + w[9] * t1104;
  const double t1114 = t1098 + w[9] * t1105;
  const double t1115 = t1099 + w[9] * t1106;
  const double t1116 = t1100 + w[9] * t1107;
  const double t1117 = t1101 + w[9] * t1108;
  const double t1118 = w[2] * w[749] - w[1] * w[750] + in[0] * w[748] + w[0] * t1054 - (in[7] * t1078 + w[0] * t1077) - w[9] * t1095 + w[9] * t1109;
  const double t1119 = in[0] * w[749] - w[2] * w[750] - w[0] * t1078 - w[9] * t1096 - w[9] * t1110;
  w[1003] = in[9] * t1111;
  w[1004] = in[9] * t1112 + in[11] * t1111;
  w[1005] = in[9] * t1113 + in[11] * t1112;
  w[1006] = in[9] * t1114 + in[11] * t1113;
  w[1007] = in[9] * t1115 + in[11] * t1114;
  w[1008] = in[9] * t1116 + in[11] * t1115;
  w[1009] = in[9] * t1117 + in[11] * t1116;
  w[1010] = in[9] * t1118 + in[11] * t1117;
  w[1011] = in[9] * t1119 + in[11] * t1118;
  w[1012] = in[11] * t1119 - in[9] * t1027;
  w[1013] = in[11] * t1027;
  w[1014] = in[0] * w[74];
  w[1015] = w[1] * w[126] + w[2] * w[125] + in[0] * w[124] - (in[6] * w[366] + w[0] * w[365]) - (in[7] * w[433] + w[0] * w[432]) - w[9] * w[457];
  w[1016] = w[1] * w[127] + w[2] * w[126] + in[0] * w[125] - (in[6] * w[367] + w[0] * w[366]) - (in[7] * w[434] + w[0] * w[433]) - w[9] * w[458];
  w[1017] = w[1] * w[128] + w[2] * w[127] + in[0] * w[126] - (in[6] * w[368] + w[0] * w[367]) - (in[7] * w[435] + w[0] * w[434]) - w[9] * w[459];
  w[1018] = w[1] * w[129] + w[2] * w[128] + in[0] * w[127] - (in[6] * w[369] + w[0] * w[368]) - (in[7] * w[436] + w[0] * w[435]) - w[9] * w[460];
  w[1019] = w[1] * w[130] + w[2] * w[129] + in[0] * w[128] - (in[6] * w[370] + w[0] * w[369]) - (in[7] * w[437] + w[0] * w[436]) - w[9] * w[461];
  w[1020] = w[1] * w[131] + w[2] * w[130] + in[0] * w[129] - (w[0] * w[370] - in[6] * w[371]) + (in[7] * w[383] - w[0] * w[437]) - w[9] * w[462];
  w[1021] = w[1] * w[124] - in[6] * w[364] - in[7] * w[431] - w[9] * w[455] + w[9] * w[465];
}

[[gnu::noinline]] void tf_part7(const double* in, double* out, double* w) noexcept {
  (void)out;
  w[1022] = w[1] * w[125] + w[2] * w[124] - (in[6] * w[365] + w[0] * w[364]) - (in[7] * w[432] + w[0] * w[431]) - w[9] * w[456] + w[9] * w[466];
  w[1023] = w[1015] + w[9] * w[467];
  w[1024] = w[1016] + w[9] * w[468];
  w[1025] = w[1017] + w[9] * w[469];
  w[1026] = w[1018] + w[9] * w[470];
  w[1027] = w[1019] + w[9] * w[471];
  w[1028] = w[1020] + w[9] * w[472];
  w[1029] = w[1] * w[74] + w[2] * w[131] + in[0] * w[130] + w[0] * w[371] + w[0] * w[383] - w[9] * w[463] + w[9] * w[473];
  w[1030] = w[2] * w[74] + in[0] * w[131] + w[9] * w[438] + w[9] * w[464];
  const double t1148 = in[0] * w[666];
  const double t1149 = w[1031] = in[1] * w[382];
  const double t1150 = w[1032] = w[7] * w[204] - w[10] * w[377] + w[12] * w[505] + w[13] * w[525];
  const double t1151 = w[1033] = w[7] * w[205] + w[8] * w[204] - (w[10] * w[378] + w[11] * w[377]) + w[12] * w[506] + w[13] * w[526];
  const double t1152 = w[1034] = w[7] * w[206] + w[8] * w[205] - (w[10] * w[379] + w[11] * w[378] + in[1] * w[377]) + w[12] * w[507] + w[13] * w[527];
  const double t1153 = w[1035] = w[7] * w[207] + w[8] * w[206] - (w[10] * w[380] + w[11] * w[379] + in[1] * w[378]) + w[12] * w[508] + w[13] * w[528];
  const double t1154 = w[1036] = w[7] * w[208] + w[8] * w[207] - (w[10] * w[381] + w[11] * w[380] + in[1] * w[379]) + w[12] * w[509] + w[13] * w[529];
  const double t1155 = w[1037] = w[7] * w[209] + w[8] * w[208] - (w[10] * w[382] + w[11] * w[381] + in[1] * w[380]) + w[12] * w[510] + w[13] * w[530];
  const double t1156 = w[1038] = w[8] * w[209] - (w[11] * w[382] + in[1] * w[381]) + w[12] * w[511] + w[13] * w[531];
  const double t1157 = w[1039] = w[0] * t1150;
  const double t1158 = w[1040] = w[0] * t1151;
  const double t1159 = w[1041] = w[0] * t1152;
  const double t1160 = w[1042] = w[0] * t1153;
  const double t1161 = w[1043] = w[0] * t1154;
  const double t1162 = w[1044] = w[0] * t1155;
  const double t1163 = w[1045] = w[0] * t1156;
  const double t1164 = w[1046] = w[0] * t1149;
  const double t1165 = w[1047] = in[1] * w[315];
  const double t1166 = w[1048] = w[7] * w[162] - w[10] * w[330] + w[5] * w[505] + w[13] * w[556];
  const double t1167 = w[1049] = w[7] * w[163] + w[8] * w[162] - (w[10] * w[331] + w[11] * w[330]) + (w[5] * w[506] + w[6] * w[505]) + w[13] * w[557];
  const double t1168 = w[1050] = w[7] * w[164] + w[8] * w[163] - (w[10] * w[332] + w[11] * w[331] + in[1] * w[330]) + (w[5] * w[507] + w[6] * w[506]) + w[13] * w[558];
  const double t1169 = w[1051] = w[7] * w[165] + w[8] * w[164] - (w[10] * w[333] + w[11] * w[332] + in[1] * w[331]) + (w[5] * w[508] + w[6] * w[507]) + w[13] * w[559];
  const double t1170 = w[1052] = w[7] * w[166] + w[8] * w[165] - (w[10] * w[334] + w[11] * w[333] + in[1] * w[332]) + (w[5] * w[509] + w[6] * w[508]) + w[13] * w[560];
  const double t1171 = w[1053] = w[7] * w[167] + w[8] * w[166] - (w[10] * w[335] + w[11] * w[334] + in[1] * w[333]) + (w[5] * w[510] + w[6] * w[509]) + w[13] * w[561];
  const double t1172 = w[1054] = w[7] * w[168] + w[8] * w[167] - (w[10] * w[336] + w[11] * w[335] + in[1] * w[334]) + (w[5] * w[511] + w[6] * w[510]) + w[13] * w[562];
  const double t1173 = w[1055] = w[7] * w[147] + w[8] * w[168] - (w[10] * w[315] + w[11] * w[336] + in[1] * w[335]) + w[6] * w[511] + w[13] * w[563];
  const double t1174 = w[1056] = w[8] * w[147] - (w[11] * w[315] + in[1] * w[336]) - w[13] * w[555];
  const double t1175 = w[1057] = in[1] * w[349];
  const double t1176 = w[1058] = w[7] * w[183] - w[10] * w[357] + w[5] * w[525] - w[12] * w[556];
  const double t1177 = w[1059] = w[7] * w[184] + w[8] * w[183] - (w[10] * w[358] + w[11] * w[357]) + (w[5] * w[526] + w[6] * w[525]) - w[12] * w[557];
  const double t1178 = w[1060] = w[7] * w[185] + w[8] * w[184] - (w[10] * w[359] + w[11] * w[358] + in[1] * w[357]) + (w[5] * w[527] + w[6] * w[526]) - w[12] * w[558];
  const double t1179 = w[1061] = w[7] * w[186] + w[8] * w[185] - (w[10] * w[360] + w[11] * w[359] + in[1] * w[358]) + (w[5] * w[528] + w[6] * w[527]) - w[12] * w[559];
  const double t1180 = w[1062] = w[7] * w[187] + w[8] * w[186] - (w[10] * w[361] + w[11] * w[360] + in[1] * w[359]) + (w[5] * w[529] + w[6] * w[528]) - w[12] * w[560];
  const double t1181 = w[1063] = w[7] * w[188] + w[8] * w[187] - (w[10] * w[362] + w[11] * w[361] + in[1] * w[360]) + (w[5] * w[530] + w[6] * w[529]) - w[12] * w[561];
  const double t1182 = w[1064] = w[7] * w[189] + w[8] * w[188] - (w[10] * w[363] + w[11] * w[362] + in[1] * w[361]) + (w[5] * w[531] + w[6] * w[530]) - w[12] * w[562];
  const double t1183 = w[1065] = w[7] * w[175] + w[8] * w[189] - (w[11] * w[363] - w[10] * w[349] + in[1] * w[362]) + w[6] * w[531] - w[12] * w[563];
  const double t1184 = w[1066] = w[8] * w[175] - (in[1] * w[363] - w[11] * w[349]) + w[12] * w[555];
  const double t1185 = w[1] * w[667] - w[7] * w[876] - in[7] * t1150 - w[9] * t1166 + w[9] * t1176;
  const double t1186 = w[1] * w[668] + w[2] * w[667] - (w[7] * w[877] + w[8] * w[876]) - (in[7] * t1151 + t1157) - w[9] * t1167 + w[9] * t1177;
  const double t1187 = w[1] * w[669] + w[2] * w[668] + in[0] * w[667] - (w[7] * w[878] + w[8] * w[877]) - (in[7] * t1152 + t1158) - w[9] * t1168 + w[9] * t1178;
  const double t1188 = w[1] * w[670] + w[2] * w[669] + in[0] * w[668] - (w[7] * w[879] + w[8] * w[878]) - (in[7] * t1153 + t1159) - w[9] * t1169 + w[9] * t1179;
  const double t1189 = w[1] * w[671] + w[2] * w[670] + in[0] * w[669] - (w[7] * w[880] + w[8] * w[879]) - (in[7] * t1154 + t1160) - w[9] * t1170 + w[9] * t1180;
  const double t1190 = w[1] * w[672] + w[2] * w[671] + in[0] * w[670] - (w[7] * w[881] + w[8] * w[880]) - (in[7] * t1155 + t1161) - w[9] * t1171 + w[9] * t1181;
  const double t1191 = w[1] * w[673] + w[2] * w[672] + in[0] * w[671] - (w[7] * w[882] + w[8] * w[881]) - (in[7] * t1156 + t1162) - w[9] * t1172 + w[9] * t1182;
  const double t1192 = w[1] * w[674] + w[2] * w[673] + in[0] * w[672] - (w[7] * w[883] + w[8] * w[882]) + (in[7] * t1149 - t1163) - w[9] * t1173 + w[9] * t1183;
  const double t1193 = w[1] * w[666] + w[2] * w[674] + in[0] * w[673] - w[8] * w[883] + t1164 - w[9] * t1174 + w[9] * t1184;
  const double t1194 = w[2] * w[666] + in[0] * w[674] + w[9] * t1165 + w[9] * t1175;
  w[1067] = in[8] * t1185;
  w[1068] = in[8] * t1186 + in[10] * t1185;
  w[1069] = in[8] * t1187 + in[10] * t1186;
  w[1070] = in[8] * t1188 + in[10] * t1187;
  w[1071] = in[8] * t1189 + in[10] * t1188;
  w[1072] = in[8] * t1190 + in[10] * t1189;
  w[1073] = in[8] * t1191 + in[10] * t1190;
  w[1074] = in[8] * t1192 + in[10] * t1191;
  w[1075] = in[8] * t1193 + in[10] * t1192;
  w[1076] = in[8] * t1194 + in[10] * t1193;
  w[1077] = in[8] * t1148 + in[10] * t1194;
  w[1078] = in[10] * t1148;
  w[1079] = in[0] * w[751];
  const double t1208 = w[1080] = in[1] * w[930];
  const double t1209 = w[1081] = in[6] * w[141] - w[3] * w[309] - w[518];
  const double t1210 = w[1082] = in[6] * w[142] + w[485] - (w[3] * w[310] + w[4] * w[309]) - w[519];
  const double t1211 = w[1083] = in[6] * w[143] + w[486] - (w[3] * w[311] + w[4] * w[310]) - w[520];
  const double t1212 = w[1084] = in[6] * w[144] + w[487] - (w[3] * w[312] + w[4] * w[311]) - w[521];
  const double t1213 = w[1085] = in[6] * w[145] + w[488] - (w[3] * w[313] + w[4] * w[312]) - w[522];
  const double t1214 = w[1086] = in[6] * w[146] + w[489] - (w[3] * w[314] + w[4] * w[313]) - w[523];
  const double t1215 = w[1087] = w[490] - w[4] * w[314] - w[524];
  const double t1216 = w[1088] = in[6] * w[169] + w[3] * w[343] + w[498];
  const double t1217 = w[1089] = in[6] * w[170] + w[512] + (w[3] * w[344] + w[4] * w[343]) + w[499];
  const double t1218 = w[1090] = in[6] * w[171] + w[513] + (w[3] * w[345] + w[4] * w[344]) + w[500];
  const double t1219 = w[1091] = in[6] * w[172] + w[514] + (w[3] * w[346] + w[4] * w[345]) + w[501];
  const double t1220 = w[1092] = in[6] * w[173] + w[515] + (w[3] * w[347] + w[4] * w[346]) + w[502];
  const double t1221 = w[1093] = in[6] * w[174] + w[516] + (w[3] * w[348] + w[4] * w[347]) + w[503];
  const double t1222 = w[1094] = w[517] + w[4] * w[348] + w[504];
  const double t1223 = w[1095] = w[12] * t1209 - (w[7] * w[752] + w[10] * w[925]) + w[13] * t1216;
  const double t1224 = w[1096] = w[12] * t1210 - (w[7] * w[753] + w[8] * w[752] + (w[10] * w[926] + w[11] * w[925])) + w[13] * t1217;
  const double t1225 = w[1097] = w[12] * t1211 - (w[7] * w[754] + w[8] * w[753] + (w[10] * w[927] + w[11] * w[926] + in[1] * w[925])) + w[13] * t1218;
  const double t1226 = w[1098] = w[12] * t1212 - (w[7] * w[755] + w[8] * w[754] + (w[10] * w[928] + w[11] * w[927] + in[1] * w[926])) + w[13] * t1219;
  const double t1227 = w[1099] = w[12] * t1213 - (w[7] * w[756] + w[8] * w[755] + (w[10] * w[929] + w[11] * w[928] + in[1] * w[927])) + w[13] * t1220;
  const double t1228 = w[1100] = w[12] * t1214 - (w[7] * w[757] + w[8] * w[756] + (w[10] * w[930] + w[11] * w[929] + in[1] * w[928])) + w[13] * t1221;
  const double t1229 = w[1101] = w[12] * t1215 - (w[8] * w[757] + (w[11] * w[930] + in[1] * w[929])) + w[13] * t1222;
  const double t1230 = w[1102] = w[0] * t1223;
  w[1103] = w[0] * t1224;
  w[1104] = w[0] * t1225;
  w[1105] = w[0] * t1226;
  w[1106] = w[0] * t1227;
  w[1107] = w[0] * t1228;
  w[1108] = w[0] * t1229;
  w[1109] = w[0] * t1208;
  w[1110] = in[1] * w[937];
  const double t1239 = w[1111] = in[6] * w[148] + w[3] * w[316];
  const double t1240 = w[1112] = in[6] * w[149] + w[548] + (w[3] * w[317] + w[4] * w[316]);
  const double t1241 = w[1113] = in[6] * w[150] + w[549] + (w[3] * w[318] + w[4] * w[317]);
  const double t1242 = w[1114] = in[6] * w[151] + w[550] + (w[3] * w[319] + w[4] * w[318]);
  const double t1243 = w[1115] = in[6] * w[152] + w[551] + (w[3] * w[320] + w[4] * w[319]);
  const double t1244 = w[1116] = in[6] * w[153] + w[552] + (w[3] * w[321] + w[4] * w[320]);
  const double t1245 = w[1117] = in[6] * w[154] + w[553] + (w[3] * w[322] + w[4] * w[321]);
  const double t1246 = w[1118] = w[554] + w[4] * w[322];
  const double t1247 = w[1119] = w[7] * w[758] - w[10] * w[931] + w[5] * t1209 - w[13] * t1239;
  const double t1248 = w[1120] = w[7] * w[759] + w[8] * w[758] - (w[10] * w[932] + w[11] * w[931]) + (w[5] * t1210 + w[6] * t1209) - w[13] * t1240;
  w[1121] = w[7] * w[760] + w[8] * w[759] - (w[10] * w[933] + w[11] * w[932] + in[1] * w[931]) + (w[5] * t1211 + w[6] * t1210) - w[13] * t1241;
  w[1122] = w[7] * w[761] + w[8] * w[760] - (w[10] * w[934] + w[11] * w[933] + in[1] * w[932]) + (w[5] * t1212 + w[6] * t1211) - w[13] * t1242;
  w[1123] = w[7] * w[762] + w[8] * w[761] - (w[10] * w[935] + w[11] * w[934] + in[1] * w[933]) + (w[5] * t1213 + w[6] * t1212) - w[13] * t1243;
  w[1124] = w[7] * w[763] + w[8] * w[762] - (w[10] * w[936] + w[11] * w[935] + in[1] * w[934]) + (w[5] * t1214 + w[6] * t1213) - w[13] * t1244;
  w[1125] = w[7] * w[764] + w[8] * w[763] - (w[10] * w[937] + w[11] * w[936] + in[1] * w[935]) + (w[5] * t1215 + w[6] * t1214) - w[13] * t1245;
  w[1126] = w[8] * w[764] - (w[11] * w[937] + in[1] * w[936]) + w[6] * t1215 - w[13] * t1246;
  w[1127] = in[1] * w[944];
  const double t1256 = w[1128] = w[7] * w[765] - w[10] * w[938] + w[5] * t1216 + w[12] * t1239;
  const double t1257 = w[1129] = w[7] * w[766] + w[8] * w[765] - (w[10] * w[939] + w[11] * w[938]) + (w[5] * t1217 + w[6] * t1216) + w[12] * t1240;
  w[1130] = w[7] * w[767] + w[8] * w[766] - (w[10] * w[940] + w[11] * w[939] + in[1] * w[938]) + (w[5] * t1218 + w[6] * t1217) + w[12] * t1241;
  w[1131] = w[7] * w[768] + w[8] * w[767] - (w[10] * w[941] + w[11] * w[940] + in[1] * w[939]) + (w[5] * t1219 + w[6] * t1218) + w[12] * t1242;
  w[1132] = w[7] * w[769] + w[8] * w[768] - (w[10] * w[942] + w[11] * w[941] + in[1] * w[940]) + (w[5] * t1220 + w[6] * t1219) + w[12] * t1243;
  w[1133] = w[7] * w[770] + w[8] * w[769] - (w[10] * w[943] + w[11] * w[942] + in[1] * w[941]) + (w[5] * t1221 + w[6] * t1220) + w[12] * t1244;
  w[1134] = w[7] * w[771] + w[8] * w[770] - (w[10] * w[944] + w[11] * w[943] + in[1] * w[942]) + (w[5] * t1222 + w[6] * t1221) + w[12] * t1245;
  w[1135] = w[8] * w[771] - (w[11] * w[944] + in[1] * w[943]) + w[6] * t1222 + w[12] * t1246;
  w[1136] = w[1] * w[772] - w[7] * w[945] - in[7] * t1223 - w[9] * t1247 + w[9] * t1256;
  w[1137] = w[1] * w[773] + w[2] * w[772] - (w[7] * w[946] + w[8] * w[945]) - (in[7] * t1224 + t1230) - w[9] * t1248 + w[9] * t1257;
}

[[gnu::noinline]] void tf_part8(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1266 = w[1] * w[774] + w[2] * w[773] + in[0] * w[772] - (w[7] * w[947] + w[8] * w[946]) - (in[7] * w[1097] + w[1103]) - w[9] * w[1121] + w[9] * w[1130];
  const double t1267 = w[1] * w[775] + w[2] * w[774] + in[0] * w[773] - (w[7] * w[948] + w[8] * w[947]) - (in[7] * w[1098] + w[1104]) - w[9] * w[1122] + w[9] * w[1131];
  const double t1268 = w[1] * w[776] + w[2] * w[775] + in[0] * w[774] - (w[7] * w[949] + w[8] * w[948]) - (in[7] * w[1099] + w[1105]) - w[9] * w[1123] + w[9] * w[1132];
  const double t1269 = w[1] * w[777] + w[2] * w[776] + in[0] * w[775] - (w[7] * w[950] + w[8] * w[949]) - (in[7] * w[1100] + w[1106]) - w[9] * w[1124] + w[9] * w[1133];
  const double t1270 = w[1] * w[778] + w[2] * w[777] + in[0] * w[776] - (w[7] * w[951] + w[8] * w[950]) - (in[7] * w[1101] + w[1107]) - w[9] * w[1125] + w[9] * w[1134];
  const double t1271 = w[2] * w[778] - w[1] * w[751] + in[0] * w[777] - w[8] * w[951] + (in[7] * w[1080] - w[1108]) - w[9] * w[1126] + w[9] * w[1135];
  const double t1272 = in[0] * w[778] - w[2] * w[751] + w[1109] + w[9] * w[1110] - w[9] * w[1127];
  w[1138] = in[9] * w[1136];
  w[1139] = in[9] * w[1137] + in[11] * w[1136];
  w[1140] = in[9] * t1266 + in[11] * w[1137];
  w[1141] = in[9] * t1267 + in[11] * t1266;
  w[1142] = in[9] * t1268 + in[11] * t1267;
  w[1143] = in[9] * t1269 + in[11] * t1268;
  w[1144] = in[9] * t1270 + in[11] * t1269;
  w[1145] = in[9] * t1271 + in[11] * t1270;
  w[1146] = in[9] * t1272 + in[11] * t1271;
  w[1147] = in[9] * w[1079] - in[11] * t1272;
  w[1148] = in[11] * w[1079];
  w[1149] = in[0] * w[197];
  const double t1285 = w[1150] = w[0] * w[532];
  const double t1286 = w[1151] = w[0] * w[533];
  const double t1287 = w[1152] = w[0] * w[534];
  const double t1288 = w[1153] = w[0] * w[535];
  const double t1289 = w[1154] = w[0] * w[536];
  const double t1290 = w[1155] = w[0] * w[537];
  const double t1291 = w[1156] = w[0] * w[538];
  w[1157] = w[7] * w[364] - w[1] * w[190] - in[7] * w[532] - w[9] * w[564] + w[9] * w[582];
  w[1158] = w[7] * w[365] + w[8] * w[364] - (w[1] * w[191] + w[2] * w[190]) - (in[7] * w[533] + t1285) - w[9] * w[565] + w[9] * w[583];
  w[1159] = w[7] * w[366] + w[8] * w[365] - (w[1] * w[192] + w[2] * w[191] + in[0] * w[190]) - (in[7] * w[534] + t1286) - w[9] * w[566] + w[9] * w[584];
  w[1160] = w[7] * w[367] + w[8] * w[366] - (w[1] * w[193] + w[2] * w[192] + in[0] * w[191]) - (in[7] * w[535] + t1287) - w[9] * w[567] + w[9] * w[585];
  w[1161] = w[7] * w[368] + w[8] * w[367] - (w[1] * w[194] + w[2] * w[193] + in[0] * w[192]) - (in[7] * w[536] + t1288) - w[9] * w[568] + w[9] * w[586];
  w[1162] = w[7] * w[369] + w[8] * w[368] - (w[1] * w[195] + w[2] * w[194] + in[0] * w[193]) - (in[7] * w[537] + t1289) - w[9] * w[569] + w[9] * w[587];
  w[1163] = w[7] * w[370] + w[8] * w[369] - (w[1] * w[196] + w[2] * w[195] + in[0] * w[194]) - (in[7] * w[538] + t1290) - w[9] * w[570] + w[9] * w[588];
  w[1164] = w[9] * w[589] - (w[1] * w[197] + w[2] * w[196] + in[0] * w[195] + (w[7] * w[371] - w[8] * w[370]) + t1291 + w[9] * w[571]);
  w[1165] = w[2] * w[197] + in[0] * w[196] + w[8] * w[371] + w[9] * w[572] + w[9] * w[590];
  const double t1301 = in[0] * w[675];
  const double t1302 = w[1166] = in[1] * w[410];
  const double t1303 = w[1167] = w[7] * w[225] + w[10] * w[404] - w[3] * w[505] - w[13] * w[610];
  const double t1304 = w[1168] = w[7] * w[226] + w[8] * w[225] + (w[10] * w[405] + w[11] * w[404]) - (w[3] * w[506] + w[4] * w[505]) - w[13] * w[611];
  const double t1305 = w[1169] = w[7] * w[227] + w[8] * w[226] + (w[10] * w[406] + w[11] * w[405] + in[1] * w[404]) - (w[3] * w[507] + w[4] * w[506]) - w[13] * w[612];
  const double t1306 = w[1170] = w[7] * w[228] + w[8] * w[227] + (w[10] * w[407] + w[11] * w[406] + in[1] * w[405]) - (w[3] * w[508] + w[4] * w[507]) - w[13] * w[613];
  const double t1307 = w[1171] = w[7] * w[229] + w[8] * w[228] + (w[10] * w[408] + w[11] * w[407] + in[1] * w[406]) - (w[3] * w[509] + w[4] * w[508]) - w[13] * w[614];
  const double t1308 = w[1172] = w[7] * w[230] + w[8] * w[229] + (w[10] * w[409] + w[11] * w[408] + in[1] * w[407]) - (w[3] * w[510] + w[4] * w[509]) - w[13] * w[615];
  const double t1309 = w[1173] = w[7] * w[231] + w[8] * w[230] + (w[10] * w[410] + w[11] * w[409] + in[1] * w[408]) - (w[3] * w[511] + w[4] * w[510]) - w[13] * w[616];
  const double t1310 = w[1174] = w[8] * w[231] + (w[11] * w[410] + in[1] * w[409]) - w[4] * w[511] - w[13] * w[617];
  const double t1311 = w[1175] = in[1] * w[430];
  const double t1312 = w[1176] = w[7] * w[239] - w[10] * w[424] - w[3] * w[525] + w[12] * w[610];
  const double t1313 = w[1177] = w[7] * w[240] + w[8] * w[239] - (w[10] * w[425] + w[11] * w[424]) - (w[3] * w[526] + w[4] * w[525]) + w[12] * w[611];
  const double t1314 = w[1178] = w[7] * w[241] + w[8] * w[240] - (w[10] * w[426] + w[11] * w[425] + in[1] * w[424]) - (w[3] * w[527] + w[4] * w[526]) + w[12] * w[612];
  const double t1315 = w[1179] = w[7] * w[242] + w[8] * w[241] - (w[10] * w[427] + w[11] * w[426] + in[1] * w[425]) - (w[3] * w[528] + w[4] * w[527]) + w[12] * w[613];
  const double t1316 = w[1180] = w[7] * w[243] + w[8] * w[242] - (w[10] * w[428] + w[11] * w[427] + in[1] * w[426]) - (w[3] * w[529] + w[4] * w[528]) + w[12] * w[614];
  const double t1317 = w[1181] = w[7] * w[244] + w[8] * w[243] - (w[10] * w[429] + w[11] * w[428] + in[1] * w[427]) - (w[3] * w[530] + w[4] * w[529]) + w[12] * w[615];
  const double t1318 = w[1182] = w[7] * w[245] + w[8] * w[244] - (w[10] * w[430] + w[11] * w[429] + in[1] * w[428]) - (w[3] * w[531] + w[4] * w[530]) + w[12] * w[616];
  const double t1319 = w[1183] = w[8] * w[245] - (w[11] * w[430] + in[1] * w[429]) - w[4] * w[531] + w[12] * w[617];
  const double t1320 = w[1] * w[676] - w[7] * w[884] - in[6] * w[1032] - w[9] * t1303 + w[9] * t1312;
  const double t1321 = w[1] * w[677] + w[2] * w[676] - (w[7] * w[885] + w[8] * w[884]) - (in[6] * w[1033] + w[1039]) - w[9] * t1304 + w[9] * t1313;
  const double t1322 = w[1] * w[678] + w[2] * w[677] + in[0] * w[676] - (w[7] * w[886] + w[8] * w[885]) - (in[6] * w[1034] + w[1040]) - w[9] * t1305 + w[9] * t1314;
  const double t1323 = w[1] * w[679] + w[2] * w[678] + in[0] * w[677] - (w[7] * w[887] + w[8] * w[886]) - (in[6] * w[1035] + w[1041]) - w[9] * t1306 + w[9] * t1315;
  const double t1324 = w[1] * w[680] + w[2] * w[679] + in[0] * w[678] - (w[7] * w[888] + w[8] * w[887]) - (in[6] * w[1036] + w[1042]) - w[9] * t1307 + w[9] * t1316;
  const double t1325 = w[1] * w[681] + w[2] * w[680] + in[0] * w[679] - (w[7] * w[889] + w[8] * w[888]) - (in[6] * w[1037] + w[1043]) - w[9] * t1308 + w[9] * t1317;
  const double t1326 = w[1] * w[682] + w[2] * w[681] + in[0] * w[680] - (w[7] * w[890] + w[8] * w[889]) - (in[6] * w[1038] + w[1044]) - w[9] * t1309 + w[9] * t1318;
  const double t1327 = w[2] * w[682] - w[1] * w[675] + in[0] * w[681] - w[8] * w[890] + (in[6] * w[1031] - w[1045]) - w[9] * t1310 + w[9] * t1319;
  const double t1328 = in[0] * w[682] - w[2] * w[675] + w[1046] - w[9] * t1302 - w[9] * t1311;
  w[1184] = in[8] * t1320;
  w[1185] = in[8] * t1321 + in[10] * t1320;
  w[1186] = in[8] * t1322 + in[10] * t1321;
  w[1187] = in[8] * t1323 + in[10] * t1322;
  w[1188] = in[8] * t1324 + in[10] * t1323;
  w[1189] = in[8] * t1325 + in[10] * t1324;
  w[1190] = in[8] * t1326 + in[10] * t1325;
  w[1191] = in[8] * t1327 + in[10] * t1326;
  w[1192] = in[8] * t1328 + in[10] * t1327;
  w[1193] = in[8] * t1301 - in[10] * t1328;
  w[1194] = in[10] * t1301;
  w[1195] = in[0] * w[779];
  w[1196] = in[1] * w[952];
  const double t1342 = w[1197] = in[2] * w[497];
  const double t1343 = w[1198] = w[3] * w[390] - in[6] * w[211] - w[14] * w[491];
  const double t1344 = w[1199] = w[3] * w[391] + w[4] * w[390] - (in[6] * w[212] + w[603]) - (w[14] * w[492] + w[15] * w[491]);
  const double t1345 = w[1200] = w[3] * w[392] + w[4] * w[391] - (in[6] * w[213] + w[604]) - (w[14] * w[493] + w[15] * w[492] + in[2] * w[491]);
  const double t1346 = w[1201] = w[3] * w[393] + w[4] * w[392] - (in[6] * w[214] + w[605]) - (w[14] * w[494] + w[15] * w[493] + in[2] * w[492]);
  const double t1347 = w[1202] = w[3] * w[394] + w[4] * w[393] - (in[6] * w[215] + w[606]) - (w[14] * w[495] + w[15] * w[494] + in[2] * w[493]);
  const double t1348 = w[1203] = w[3] * w[395] + w[4] * w[394] - (in[6] * w[216] + w[607]) - (w[14] * w[496] + w[15] * w[495] + in[2] * w[494]);
  const double t1349 = w[1204] = w[3] * w[396] + w[4] * w[395] - (in[6] * w[217] + w[608]) - (w[14] * w[497] + w[15] * w[496] + in[2] * w[495]);
  const double t1350 = w[1205] = w[4] * w[396] - w[609] - (w[15] * w[497] + in[2] * w[496]);
  const double t1351 = w[1206] = w[7] * w[781] - w[10] * w[953] - w[3] * w[1081] + w[13] * t1343;
  const double t1352 = w[1207] = w[7] * w[782] + w[8] * w[781] - (w[10] * w[954] + w[11] * w[953]) - (w[3] * w[1082] + w[4] * w[1081]) + w[13] * t1344;
  const double t1353 = w[1208] = w[7] * w[783] + w[8] * w[782] - (w[10] * w[955] + w[11] * w[954] + in[1] * w[953]) - (w[3] * w[1083] + w[4] * w[1082]) + w[13] * t1345;
  const double t1354 = w[1209] = w[7] * w[784] + w[8] * w[783] - (w[10] * w[956] + w[11] * w[955] + in[1] * w[954]) - (w[3] * w[1084] + w[4] * w[1083]) + w[13] * t1346;
  w[1210] = w[7] * w[785] + w[8] * w[784] - (w[10] * w[957] + w[11] * w[956] + in[1] * w[955]) - (w[3] * w[1085] + w[4] * w[1084]) + w[13] * t1347;
  w[1211] = w[7] * w[786] + w[8] * w[785] - (w[10] * w[958] + w[11] * w[957] + in[1] * w[956]) - (w[3] * w[1086] + w[4] * w[1085]) + w[13] * t1348;
  w[1212] = w[7] * w[787] + w[8] * w[786] - (w[10] * w[959] + w[11] * w[958] + in[1] * w[957]) - (w[3] * w[1087] + w[4] * w[1086]) + w[13] * t1349;
  w[1213] = w[7] * w[780] + w[8] * w[787] - (w[10] * w[952] + w[11] * w[959] + in[1] * w[958]) - w[4] * w[1087] + w[13] * t1350;
  w[1214] = w[8] * w[780] - (w[11] * w[952] + in[1] * w[959]) - w[13] * t1342;
  w[1215] = in[1] * w[960];
  const double t1361 = w[1216] = w[7] * w[789] + w[10] * w[961] - w[3] * w[1088] - w[12] * t1343;
  const double t1362 = w[1217] = w[7] * w[790] + w[8] * w[789] + (w[10] * w[962] + w[11] * w[961]) - (w[3] * w[1089] + w[4] * w[1088]) - w[12] * t1344;
  const double t1363 = w[1218] = w[7] * w[791] + w[8] * w[790] + (w[10] * w[963] + w[11] * w[962] + in[1] * w[961]) - (w[3] * w[1090] + w[4] * w[1089]) - w[12] * t1345;
  const double t1364 = w[1219] = w[7] * w[792] + w[8] * w[791] + (w[10] * w[964] + w[11] * w[963] + in[1] * w[962]) - (w[3] * w[1091] + w[4] * w[1090]) - w[12] * t1346;
  w[1220] = w[7] * w[793] + w[8] * w[792] + (w[10] * w[965] + w[11] * w[964] + in[1] * w[963]) - (w[3] * w[1092] + w[4] * w[1091]) - w[12] * t1347;
  w[1221] = w[7] * w[794] + w[8] * w[793] + (w[10] * w[966] + w[11] * w[965] + in[1] * w[964]) - (w[3] * w[1093] + w[4] * w[1092]) - w[12] * t1348;
  w[1222] = w[7] * w[795] + w[8] * w[794] + (w[10] * w[967] + w[11] * w[966] + in[1] * w[965]) - (w[3] * w[1094] + w[4] * w[1093]) - w[12] * t1349;
  w[1223] = w[7] * w[788] + w[8] * w[795] + (w[10] * w[960] + w[11] * w[967] + in[1] * w[966]) - w[4] * w[1094] - w[12] * t1350;
  w[1224] = w[8] * w[788] + (w[11] * w[960] + in[1] * w[967]) + w[12] * t1342;
  w[1225] = w[1] * w[796] - w[7] * w[968] - in[6] * w[1095] - w[9] * t1351 + w[9] * t1361;
  w[1226] = w[1] * w[797] + w[2] * w[796] - (w[7] * w[969] + w[8] * w[968]) - (in[6] * w[1096] + w[1102]) - w[9] * t1352 + w[9] * t1362;
  w[1227] = w[1] * w[798] + w[2] * w[797] + in[0] * w[796] - (w[7] * w[970] + w[8] * w[969]) - (in[6] * w[1097] + w[1103]) - w[9] * t1353 + w[9] * t1363;
  w[1228] = w[1] * w[799] + w[2] * w[798] + in[0] * w[797] - (w[7] * w[971] + w[8] * w[970]) - (in[6] * w[1098] + w[1104]) - w[9] * t1354 + w[9] * t1364;
}

[[gnu::noinline]] void tf_part9(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1374 = w[1] * w[800] + w[2] * w[799] + in[0] * w[798] - (w[7] * w[972] + w[8] * w[971]) - (in[6] * w[1099] + w[1105]) - w[9] * w[1210] + w[9] * w[1220];
  const double t1375 = w[1] * w[801] + w[2] * w[800] + in[0] * w[799] - (w[7] * w[973] + w[8] * w[972]) - (in[6] * w[1100] + w[1106]) - w[9] * w[1211] + w[9] * w[1221];
  const double t1376 = w[1] * w[802] + w[2] * w[801] + in[0] * w[800] - (w[7] * w[974] + w[8] * w[973]) - (in[6] * w[1101] + w[1107]) - w[9] * w[1212] + w[9] * w[1222];
  const double t1377 = w[1] * w[803] + w[2] * w[802] + in[0] * w[801] - (w[7] * w[975] + w[8] * w[974]) + (in[6] * w[1080] - w[1108]) - w[9] * w[1213] + w[9] * w[1223];
  const double t1378 = w[1] * w[779] + w[2] * w[803] + in[0] * w[802] - w[8] * w[975] + w[1109] - w[9] * w[1214] + w[9] * w[1224];
  const double t1379 = w[2] * w[779] + in[0] * w[803] + w[9] * w[1196] + w[9] * w[1215];
  w[1229] = in[9] * w[1225];
  w[1230] = in[9] * w[1226] + in[11] * w[1225];
  w[1231] = in[9] * w[1227] + in[11] * w[1226];
  w[1232] = in[9] * w[1228] + in[11] * w[1227];
  w[1233] = in[9] * t1374 + in[11] * w[1228];
  w[1234] = in[9] * t1375 + in[11] * t1374;
  w[1235] = in[9] * t1376 + in[11] * t1375;
  w[1236] = in[9] * t1377 + in[11] * t1376;
  w[1237] = in[9] * t1378 + in[11] * t1377;
  w[1238] = in[9] * t1379 + in[11] * t1378;
  w[1239] = in[9] * w[1195] + in[11] * t1379;
  w[1240] = in[11] * w[1195];
  w[1241] = in[0] * w[210];
  w[1242] = w[1] * w[246] - w[7] * w[431] - in[6] * w[532] - w[9] * w[618] + w[9] * w[627];
  w[1243] = w[1] * w[247] + w[2] * w[246] - (w[7] * w[432] + w[8] * w[431]) - (in[6] * w[533] + w[1150]) - w[9] * w[619] + w[9] * w[628];
  w[1244] = w[1] * w[248] + w[2] * w[247] + in[0] * w[246] - (w[7] * w[433] + w[8] * w[432]) - (in[6] * w[534] + w[1151]) - w[9] * w[620] + w[9] * w[629];
  w[1245] = w[1] * w[249] + w[2] * w[248] + in[0] * w[247] - (w[7] * w[434] + w[8] * w[433]) - (in[6] * w[535] + w[1152]) - w[9] * w[621] + w[9] * w[630];
  w[1246] = w[1] * w[250] + w[2] * w[249] + in[0] * w[248] - (w[7] * w[435] + w[8] * w[434]) - (in[6] * w[536] + w[1153]) - w[9] * w[622] + w[9] * w[631];
  w[1247] = w[1] * w[251] + w[2] * w[250] + in[0] * w[249] - (w[7] * w[436] + w[8] * w[435]) - (in[6] * w[537] + w[1154]) - w[9] * w[623] + w[9] * w[632];
  w[1248] = w[1] * w[252] + w[2] * w[251] + in[0] * w[250] - (w[7] * w[437] + w[8] * w[436]) - (in[6] * w[538] + w[1155]) - w[9] * w[624] + w[9] * w[633];
  w[1249] = w[2] * w[252] - w[1] * w[210] + in[0] * w[251] - (w[8] * w[437] - w[7] * w[383]) - w[1156] - w[9] * w[625] + w[9] * w[634];
  w[1250] = in[0] * w[252] - w[2] * w[210] + w[8] * w[383] - w[9] * w[602] + w[9] * w[626];
  const double t1402 = in[0] * w[683];
  const double t1403 = w[1] * w[686] + w[2] * w[685] + in[0] * w[684] - (w[7] * w[893] + w[8] * w[892]) - (in[6] * w[1050] + w[0] * w[1049]);
  const double t1404 = w[1] * w[687] + w[2] * w[686] + in[0] * w[685] - (w[7] * w[894] + w[8] * w[893]) - (in[6] * w[1051] + w[0] * w[1050]);
  const double t1405 = w[1] * w[688] + w[2] * w[687] + in[0] * w[686] - (w[7] * w[895] + w[8] * w[894]) - (in[6] * w[1052] + w[0] * w[1051]);
  const double t1406 = w[1] * w[689] + w[2] * w[688] + in[0] * w[687] - (w[7] * w[896] + w[8] * w[895]) - (in[6] * w[1053] + w[0] * w[1052]);
  const double t1407 = w[1] * w[690] + w[2] * w[689] + in[0] * w[688] - (w[7] * w[897] + w[8] * w[896]) - (in[6] * w[1054] + w[0] * w[1053]);
  const double t1408 = w[1] * w[691] + w[2] * w[690] + in[0] * w[689] - (w[7] * w[898] + w[8] * w[897]) - (in[6] * w[1055] + w[0] * w[1054]);
  const double t1409 = w[1] * w[692] + w[2] * w[691] + in[0] * w[690] - (w[7] * w[899] + w[8] * w[898]) - (in[6] * w[1056] + w[0] * w[1055]);
  const double t1410 = w[7] * w[257] + w[8] * w[256] - (w[10] * w[449] + w[11] * w[448] + in[1] * w[447]) - (w[3] * w[558] + w[4] * w[557]);
  const double t1411 = w[7] * w[258] + w[8] * w[257] - (w[10] * w[450] + w[11] * w[449] + in[1] * w[448]) - (w[3] * w[559] + w[4] * w[558]);
  const double t1412 = w[7] * w[259] + w[8] * w[258] - (w[10] * w[451] + w[11] * w[450] + in[1] * w[449]) - (w[3] * w[560] + w[4] * w[559]);
  const double t1413 = w[7] * w[260] + w[8] * w[259] - (w[10] * w[452] + w[11] * w[451] + in[1] * w[450]) - (w[3] * w[561] + w[4] * w[560]);
  const double t1414 = w[7] * w[261] + w[8] * w[260] - (w[10] * w[453] + w[11] * w[452] + in[1] * w[451]) - (w[3] * w[562] + w[4] * w[561]);
  const double t1415 = w[7] * w[262] + w[8] * w[261] - (w[10] * w[454] + w[11] * w[453] + in[1] * w[452]) - (w[3] * w[563] + w[4] * w[562]);
  const double t1416 = w[1251] = w[9] * (w[7] * w[255] - w[10] * w[447] - w[3] * w[556] + w[5] * w[610]);
  const double t1417 = w[1252] = w[9] * (w[7] * w[256] + w[8] * w[255] - (w[10] * w[448] + w[11] * w[447]) - (w[3] * w[557] + w[4] * w[556]) + (w[5] * w[611] + w[6] * w[610]));
  const double t1418 = w[1253] = w[9] * (t1410 + (w[5] * w[612] + w[6] * w[611]));
  const double t1419 = w[1254] = w[9] * (t1411 + (w[5] * w[613] + w[6] * w[612]));
  const double t1420 = w[1255] = w[9] * (t1412 + (w[5] * w[614] + w[6] * w[613]));
  const double t1421 = w[1256] = w[9] * (t1413 + (w[5] * w[615] + w[6] * w[614]));
  const double t1422 = w[1257] = w[9] * (t1414 + (w[5] * w[616] + w[6] * w[615]));
  const double t1423 = w[1258] = w[9] * (t1415 + (w[5] * w[617] + w[6] * w[616]));
  const double t1424 = w[1259] = w[9] * (w[7] * w[254] + w[8] * w[262] - (w[10] * w[446] + w[11] * w[454] + in[1] * w[453]) + (w[3] * w[555] - w[4] * w[563]) + w[6] * w[617]);
  const double t1425 = w[1260] = w[9] * (w[8] * w[254] - (w[11] * w[446] + in[1] * w[454]) + w[4] * w[555]);
  const double t1426 = w[1261] = w[9] * (in[1] * w[446]);
  const double t1427 = w[1] * w[684] - w[7] * w[891] - in[6] * w[1048] + in[7] * w[1167] + t1416;
  const double t1428 = w[1] * w[685] + w[2] * w[684] - (w[7] * w[892] + w[8] * w[891]) - (in[6] * w[1049] + w[0] * w[1048]) + (in[7] * w[1168] + w[0] * w[1167]) + t1417;
  const double t1429 = t1403 + (in[7] * w[1169] + w[0] * w[1168]) + t1418;
  const double t1430 = t1404 + (in[7] * w[1170] + w[0] * w[1169]) + t1419;
  const double t1431 = t1405 + (in[7] * w[1171] + w[0] * w[1170]) + t1420;
  const double t1432 = t1406 + (in[7] * w[1172] + w[0] * w[1171]) + t1421;
  const double t1433 = t1407 + (in[7] * w[1173] + w[0] * w[1172]) + t1422;
  const double t1434 = t1408 + (in[7] * w[1174] + w[0] * w[1173]) + t1423;
  const double t1435 = t1409 + (in[7] * w[1166] + w[0] * w[1174]) + t1424;
  const double t1436 = w[2] * w[692] - w[1] * w[683] + in[0] * w[691] - w[8] * w[899] + (in[6] * w[1047] - w[0] * w[1056]) + w[0] * w[1166] + t1425;
  const double t1437 = in[0] * w[692] - w[2] * w[683] + w[0] * w[1047] - t1426;
  w[1262] = in[8] * t1427;
  w[1263] = in[8] * t1428 + in[10] * t1427;
  w[1264] = in[8] * t1429 + in[10] * t1428;
  w[1265] = in[8] * t1430 + in[10] * t1429;
  w[1266] = in[8] * t1431 + in[10] * t1430;
  w[1267] = in[8] * t1432 + in[10] * t1431;
  w[1268] = in[8] * t1433 + in[10] * t1432;
  w[1269] = in[8] * t1434 + in[10] * t1433;
  w[1270] = in[8] * t1435 + in[10] * t1434;
  w[1271] = in[8] * t1436 + in[10] * t1435;
  w[1272] = in[8] * t1437 + in[10] * t1436;
  w[1273] = in[10] * t1437 - in[8] * t1402;
  w[1274] = in[10] * t1402;
  const double t1451 = in[0] * w[804];
  const double t1452 = w[1] * w[816] + w[2] * w[815] + in[0] * w[814] - (w[7] * w[987] + w[8] * w[986]) - (in[6] * w[1121] + w[0] * w[1120]);
  const double t1453 = w[1] * w[817] + w[2] * w[816] + in[0] * w[815] - (w[7] * w[988] + w[8] * w[987]) - (in[6] * w[1122] + w[0] * w[1121]);
  const double t1454 = w[1] * w[818] + w[2] * w[817] + in[0] * w[816] - (w[7] * w[989] + w[8] * w[988]) - (in[6] * w[1123] + w[0] * w[1122]);
  const double t1455 = w[1] * w[819] + w[2] * w[818] + in[0] * w[817] - (w[7] * w[990] + w[8] * w[989]) - (in[6] * w[1124] + w[0] * w[1123]);
  const double t1456 = w[1] * w[820] + w[2] * w[819] + in[0] * w[818] - (w[7] * w[991] + w[8] * w[990]) - (in[6] * w[1125] + w[0] * w[1124]);
  const double t1457 = w[1] * w[821] + w[2] * w[820] + in[0] * w[819] - (w[7] * w[992] + w[8] * w[991]) - (in[6] * w[1126] + w[0] * w[1125]);
  const double t1458 = w[1] * w[822] + w[2] * w[821] + in[0] * w[820] - (w[7] * w[993] + w[8] * w[992]) + (in[6] * w[1110] - w[0] * w[1126]);
  const double t1459 = w[3] * w[1113] + w[4] * w[1112] - (w[7] * w[808] + w[8] * w[807] + (w[10] * w[979] + w[11] * w[978] + in[1] * w[977]));
  const double t1460 = w[3] * w[1114] + w[4] * w[1113] - (w[7] * w[809] + w[8] * w[808] + (w[10] * w[980] + w[11] * w[979] + in[1] * w[978]));
  const double t1461 = w[3] * w[1115] + w[4] * w[1114] - (w[7] * w[810] + w[8] * w[809] + (w[10] * w[981] + w[11] * w[980] + in[1] * w[979]));
  const double t1462 = w[3] * w[1116] + w[4] * w[1115] - (w[7] * w[811] + w[8] * w[810] + (w[10] * w[982] + w[11] * w[981] + in[1] * w[980]));
  const double t1463 = w[3] * w[1117] + w[4] * w[1116] - (w[7] * w[812] + w[8] * w[811] + (w[10] * w[983] + w[11] * w[982] + in[1] * w[981]));
  const double t1464 = w[3] * w[1118] + w[4] * w[1117] - (w[7] * w[813] + w[8] * w[812] + (w[10] * w[984] + w[11] * w[983] + in[1] * w[982]));
  const double t1465 = w[1275] = w[9] * (w[3] * w[1111] - (w[7] * w[806] + w[10] * w[977]) - w[5] * w[1198]);
  const double t1466 = w[1276] = w[9] * (w[3] * w[1112] + w[4] * w[1111] - (w[7] * w[807] + w[8] * w[806] + (w[10] * w[978] + w[11] * w[977])) - (w[5] * w[1199] + w[6] * w[1198]));
  const double t1467 = w[1277] = w[9] * (t1459 - (w[5] * w[1200] + w[6] * w[1199]));
  const double t1468 = w[1278] = w[9] * (t1460 - (w[5] * w[1201] + w[6] * w[1200]));
  const double t1469 = w[1279] = w[9] * (t1461 - (w[5] * w[1202] + w[6] * w[1201]));
  const double t1470 = w[1280] = w[9] * (t1462 - (w[5] * w[1203] + w[6] * w[1202]));
  const double t1471 = w[1281] = w[9] * (t1463 - (w[5] * w[1204] + w[6] * w[1203]));
  const double t1472 = w[1282] = w[9] * (t1464 - (w[5] * w[1205] + w[6] * w[1204]));
  const double t1473 = w[1283] = w[9] * (w[4] * w[1118] - (w[7] * w[805] + w[8] * w[813] + (w[10] * w[976] + w[11] * w[984] + in[1] * w[983])) - (w[6] * w[1205] - w[5] * w[1197]));
  const double t1474 = w[1284] = w[9] * (w[6] * w[1197] - (w[8] * w[805] + (w[11] * w[976] + in[1] * w[984])));
  const double t1475 = w[1285] = w[9] * (in[1] * w[976]);
  const double t1476 = w[1] * w[814] - w[7] * w[985] - in[6] * w[1119] + in[7] * w[1206] + t1465;
  const double t1477 = w[1] * w[815] + w[2] * w[814] - (w[7] * w[986] + w[8] * w[985]) - (in[6] * w[1120] + w[0] * w[1119]) + (in[7] * w[1207] + w[0] * w[1206]) + t1466;
  const double t1478 = t1452 + (in[7] * w[1208] + w[0] * w[1207]) + t1467;
  const double t1479 = t1453 + (in[7] * w[1209] + w[0] * w[1208]) + t1468;
  const double t1480 = t1454 + (in[7] * w[1210] + w[0] * w[1209]) + t1469;
  const double t1481 = t1455 + (in[7] * w[1211] + w[0] * w[1210]) + t1470;
  const double t1482 = t1456 + (in[7] * w[1212] + w[0] * w[1211]) + t1471;
  const double t1483 = t1457 + (in[7] * w[1213] + w[0] * w[1212]) + t1472;
  const double t1484 = t1458 + (in[7] * w[1214] + w[0] * w[1213]) + t1473;
  const double t1485 = w[2] * w[822] - w[1] * w[804] + in[0] * w[821] - w[8] * w[993] + w[0] * w[1110] - (in[7] * w[1196] - w[0] * w[1214]) + t1474;
  const double t1486 = in[0] * w[822] - w[2] * w[804] - w[0] * w[1196] - t1475;
  w[1286] = in[9] * t1476;
  w[1287] = in[9] * t1477 + in[11] * t1476;
  w[1288] = in[9] * t1478 + in[11] * t1477;
  w[1289] = in[9] * t1479 + in[11] * t1478;
  w[1290] = in[9] * t1480 + in[11] * t1479;
  w[1291] = in[9] * t1481 + in[11] * t1480;
  w[1292] = in[9] * t1482 + in[11] * t1481;
  w[1293] = in[9] * t1483 + in[11] * t1482;
  w[1294] = in[9] * t1484 + in[11] * t1483;
  w[1295] = in[9] * t1485 + in[11] * t1484;
  w[1296] = in[9] * t1486 + in[11] * t1485;
  w[1297] = in[9] * t1451 - in[11] * t1486;
  w[1298] = in[11] * t1451;
  w[1299] = in[0] * w[253];
  w[1300] = w[1] * w[265] + w[2] * w[264] + in[0] * w[263] - (w[7] * w[457] + w[8] * w[456]) - (in[6] * w[566] + w[0] * w[565]);
  w[1301] = w[1] * w[266] + w[2] * w[265] + in[0] * w[264] - (w[7] * w[458] + w[8] * w[457]) - (in[6] * w[567] + w[0] * w[566]);
}

[[gnu::noinline]] void tf_part10(const double* in, double* out, double* w) noexcept {
  const double t1503 = w[1] * w[267] + w[2] * w[266] + in[0] * w[265] - (w[7] * w[459] + w[8] * w[458]) - (in[6] * w[568] + w[0] * w[567]);
  const double t1504 = w[1] * w[268] + w[2] * w[267] + in[0] * w[266] - (w[7] * w[460] + w[8] * w[459]) - (in[6] * w[569] + w[0] * w[568]);
  const double t1505 = w[1] * w[269] + w[2] * w[268] + in[0] * w[267] - (w[7] * w[461] + w[8] * w[460]) - (in[6] * w[570] + w[0] * w[569]);
  const double t1506 = w[1] * w[270] + w[2] * w[269] + in[0] * w[268] - (w[7] * w[462] + w[8] * w[461]) - (in[6] * w[571] + w[0] * w[570]);
  const double t1507 = w[1] * w[271] + w[2] * w[270] + in[0] * w[269] - (w[7] * w[463] + w[8] * w[462]) - (in[6] * w[572] + w[0] * w[571]);
  const double t1508 = w[9] * w[636];
  const double t1509 = w[9] * w[637];
  const double t1510 = w[9] * w[638];
  const double t1511 = w[9] * w[639];
  const double t1512 = w[9] * w[640];
  const double t1513 = w[9] * w[641];
  const double t1514 = w[9] * w[642];
  const double t1515 = w[9] * w[643];
  const double t1516 = w[9] * w[644];
  const double t1517 = w[9] * w[645];
  const double t1518 = w[9] * w[635];
  const double t1519 = w[1] * w[263] - w[7] * w[455] - in[6] * w[564] + in[7] * w[618] + t1508;
  const double t1520 = w[1] * w[264] + w[2] * w[263] - (w[7] * w[456] + w[8] * w[455]) - (in[6] * w[565] + w[0] * w[564]) + (in[7] * w[619] + w[0] * w[618]) + t1509;
  const double t1521 = w[1300] + (in[7] * w[620] + w[0] * w[619]) + t1510;
  const double t1522 = w[1301] + (in[7] * w[621] + w[0] * w[620]) + t1511;
  const double t1523 = t1503 + (in[7] * w[622] + w[0] * w[621]) + t1512;
  const double t1524 = t1504 + (in[7] * w[623] + w[0] * w[622]) + t1513;
  const double t1525 = t1505 + (in[7] * w[624] + w[0] * w[623]) + t1514;
  const double t1526 = t1506 + (in[7] * w[625] + w[0] * w[624]) + t1515;
  const double t1527 = t1507 + (in[7] * w[602] + w[0] * w[625]) + t1516;
  const double t1528 = w[2] * w[271] - w[1] * w[253] + in[0] * w[270] - (w[8] * w[463] - w[7] * w[438]) - w[0] * w[572] + w[0] * w[602] + t1517;
  const double t1529 = in[0] * w[271] - w[2] * w[253] + w[8] * w[438] - t1518;
  const double t1530 = in[0] * w[693];
  const double t1531 = w[1] * w[696] + w[2] * w[695] + in[0] * w[694] - (w[7] * w[907] + w[8] * w[906]) - (in[6] * w[1060] + w[0] * w[1059]);
  const double t1532 = w[1] * w[697] + w[2] * w[696] + in[0] * w[695] - (w[7] * w[908] + w[8] * w[907]) - (in[6] * w[1061] + w[0] * w[1060]);
  const double t1533 = w[1] * w[698] + w[2] * w[697] + in[0] * w[696] - (w[7] * w[909] + w[8] * w[908]) - (in[6] * w[1062] + w[0] * w[1061]);
  const double t1534 = w[1] * w[699] + w[2] * w[698] + in[0] * w[697] - (w[7] * w[910] + w[8] * w[909]) - (in[6] * w[1063] + w[0] * w[1062]);
  const double t1535 = w[1] * w[700] + w[2] * w[699] + in[0] * w[698] - (w[7] * w[911] + w[8] * w[910]) - (in[6] * w[1064] + w[0] * w[1063]);
  const double t1536 = w[1] * w[701] + w[2] * w[700] + in[0] * w[699] - (w[7] * w[912] + w[8] * w[911]) - (in[6] * w[1065] + w[0] * w[1064]);
  const double t1537 = w[1] * w[702] + w[2] * w[701] + in[0] * w[700] - (w[8] * w[912] - w[7] * w[913]) - (in[6] * w[1066] + w[0] * w[1065]);
  const double t1538 = w[1] * w[694] - w[7] * w[905] - in[6] * w[1058] + in[7] * w[1176] + w[1251];
  const double t1539 = w[1] * w[695] + w[2] * w[694] - (w[7] * w[906] + w[8] * w[905]) - (in[6] * w[1059] + w[0] * w[1058]) + (in[7] * w[1177] + w[0] * w[1176]) + w[1252];
  const double t1540 = t1531 + (in[7] * w[1178] + w[0] * w[1177]) + w[1253];
  const double t1541 = t1532 + (in[7] * w[1179] + w[0] * w[1178]) + w[1254];
  const double t1542 = t1533 + (in[7] * w[1180] + w[0] * w[1179]) + w[1255];
  const double t1543 = t1534 + (in[7] * w[1181] + w[0] * w[1180]) + w[1256];
  const double t1544 = t1535 + (in[7] * w[1182] + w[0] * w[1181]) + w[1257];
  const double t1545 = t1536 + (in[7] * w[1183] + w[0] * w[1182]) + w[1258];
  const double t1546 = t1537 - (in[7] * w[1175] - w[0] * w[1183]) + w[1259];
  const double t1547 = w[2] * w[702] - w[1] * w[693] + in[0] * w[701] + w[8] * w[913] - (in[6] * w[1057] + w[0] * w[1066]) - w[0] * w[1175] + w[1260];
  const double t1548 = in[0] * w[702] - w[2] * w[693] - w[0] * w[1057] - w[1261];
  const double t1549 = in[8] * t1538;
  const double t1550 = in[8] * t1539 + in[10] * t1538;
  const double t1551 = in[8] * t1540 + in[10] * t1539;
  const double t1552 = in[8] * t1541 + in[10] * t1540;
  const double t1553 = in[8] * t1542 + in[10] * t1541;
  const double t1554 = in[8] * t1543 + in[10] * t1542;
  const double t1555 = in[8] * t1544 + in[10] * t1543;
  const double t1556 = in[8] * t1545 + in[10] * t1544;
  const double t1557 = in[8] * t1546 + in[10] * t1545;
  const double t1558 = in[8] * t1547 + in[10] * t1546;
  const double t1559 = in[8] * t1548 + in[10] * t1547;
  const double t1560 = in[8] * t1530 - in[10] * t1548;
  const double t1561 = in[10] * t1530;
  const double t1562 = in[0] * w[823];
  const double t1563 = w[1] * w[826] + w[2] * w[825] + in[0] * w[824] - (w[7] * w[996] + w[8] * w[995]) - (in[6] * w[1130] + w[0] * w[1129]);
  const double t1564 = w[1] * w[827] + w[2] * w[826] + in[0] * w[825] - (w[7] * w[997] + w[8] * w[996]) - (in[6] * w[1131] + w[0] * w[1130]);
  const double t1565 = w[1] * w[828] + w[2] * w[827] + in[0] * w[826] - (w[7] * w[998] + w[8] * w[997]) - (in[6] * w[1132] + w[0] * w[1131]);
  const double t1566 = w[1] * w[829] + w[2] * w[828] + in[0] * w[827] - (w[7] * w[999] + w[8] * w[998]) - (in[6] * w[1133] + w[0] * w[1132]);
  const double t1567 = w[1] * w[830] + w[2] * w[829] + in[0] * w[828] - (w[7] * w[1000] + w[8] * w[999]) - (in[6] * w[1134] + w[0] * w[1133]);
  const double t1568 = w[1] * w[831] + w[2] * w[830] + in[0] * w[829] - (w[7] * w[1001] + w[8] * w[1000]) - (in[6] * w[1135] + w[0] * w[1134]);
  const double t1569 = w[1] * w[832] + w[2] * w[831] + in[0] * w[830] - (w[8] * w[1001] - w[7] * w[1002]) + (in[6] * w[1127] - w[0] * w[1135]);
  const double t1570 = w[1] * w[824] - w[7] * w[994] - in[6] * w[1128] + in[7] * w[1216] + w[1275];
  const double t1571 = w[1] * w[825] + w[2] * w[824] - (w[7] * w[995] + w[8] * w[994]) - (in[6] * w[1129] + w[0] * w[1128]) + (in[7] * w[1217] + w[0] * w[1216]) + w[1276];
  const double t1572 = t1563 + (in[7] * w[1218] + w[0] * w[1217]) + w[1277];
  const double t1573 = t1564 + (in[7] * w[1219] + w[0] * w[1218]) + w[1278];
  const double t1574 = t1565 + (in[7] * w[1220] + w[0] * w[1219]) + w[1279];
  const double t1575 = t1566 + (in[7] * w[1221] + w[0] * w[1220]) + w[1280];
  const double t1576 = t1567 + (in[7] * w[1222] + w[0] * w[1221]) + w[1281];
  const double t1577 = t1568 + (in[7] * w[1223] + w[0] * w[1222]) + w[1282];
  const double t1578 = t1569 + (in[7] * w[1224] + w[0] * w[1223]) + w[1283];
  const double t1579 = w[2] * w[832] - w[1] * w[823] + in[0] * w[831] + w[8] * w[1002] + w[0] * w[1127] + (in[7] * w[1215] + w[0] * w[1224]) + w[1284];
  const double t1580 = in[0] * w[832] - w[2] * w[823] + w[0] * w[1215] - w[1285];
  const double t1581 = in[9] * t1570;
  const double t1582 = in[9] * t1571 + in[11] * t1570;
  const double t1583 = in[9] * t1572 + in[11] * t1571;
  const double t1584 = in[9] * t1573 + in[11] * t1572;
  const double t1585 = in[9] * t1574 + in[11] * t1573;
  const double t1586 = in[9] * t1575 + in[11] * t1574;
  const double t1587 = in[9] * t1576 + in[11] * t1575;
  const double t1588 = in[9] * t1577 + in[11] * t1576;
  const double t1589 = in[9] * t1578 + in[11] * t1577;
  const double t1590 = in[9] * t1579 + in[11] * t1578;
  const double t1591 = in[9] * t1580 + in[11] * t1579;
  const double t1592 = in[11] * t1580 - in[9] * t1562;
  const double t1593 = in[11] * t1562;
  const double t1594 = in[0] * w[272];
  const double t1595 = w[1] * w[275] + w[2] * w[274] + in[0] * w[273] - (w[7] * w[467] + w[8] * w[466]) - (in[6] * w[584] + w[0] * w[583]);
  const double t1596 = w[1] * w[276] + w[2] * w[275] + in[0] * w[274] - (w[7] * w[468] + w[8] * w[467]) - (in[6] * w[585] + w[0] * w[584]);
  const double t1597 = w[1] * w[277] + w[2] * w[276] + in[0] * w[275] - (w[7] * w[469] + w[8] * w[468]) - (in[6] * w[586] + w[0] * w[585]);
  const double t1598 = w[1] * w[278] + w[2] * w[277] + in[0] * w[276] - (w[7] * w[470] + w[8] * w[469]) - (in[6] * w[587] + w[0] * w[586]);
  const double t1599 = w[1] * w[279] + w[2] * w[278] + in[0] * w[277] - (w[7] * w[471] + w[8] * w[470]) - (in[6] * w[588] + w[0] * w[587]);
  const double t1600 = w[1] * w[280] + w[2] * w[279] + in[0] * w[278] - (w[7] * w[472] + w[8] * w[471]) - (in[6] * w[589] + w[0] * w[588]);
  const double t1601 = w[1] * w[281] + w[2] * w[280] + in[0] * w[279] - (w[7] * w[473] + w[8] * w[472]) + (in[6] * w[590] - w[0] * w[589]);
  const double t1602 = w[1] * w[273] - w[7] * w[465] - in[6] * w[582] + in[7] * w[627] + t1508;
  const double t1603 = w[1] * w[274] + w[2] * w[273] - (w[7] * w[466] + w[8] * w[465]) - (in[6] * w[583] + w[0] * w[582]) + (in[7] * w[628] + w[0] * w[627]) + t1509;
  const double t1604 = t1595 + (in[7] * w[629] + w[0] * w[628]) + t1510;
  const double t1605 = t1596 + (in[7] * w[630] + w[0] * w[629]) + t1511;
  const double t1606 = t1597 + (in[7] * w[631] + w[0] * w[630]) + t1512;
  const double t1607 = t1598 + (in[7] * w[632] + w[0] * w[631]) + t1513;
  const double t1608 = t1599 + (in[7] * w[633] + w[0] * w[632]) + t1514;
  const double t1609 = t1600 + (in[7] * w[634] + w[0] * w[633]) + t1515;
  const double t1610 = t1601 + (in[7] * w[626] + w[0] * w[634]) + t1516;
  const double t1611 = w[2] * w[281] - w[1] * w[272] + in[0] * w[280] - (w[7] * w[464] + w[8] * w[473]) + w[0] * w[590] + w[0] * w[626] + t1517;
  const double t1612 = in[0] * w[281] - w[2] * w[272] - w[8] * w[464] - t1518;
  const double t1613 = w[914] * in[4] - w[703] + w[1067];
  const double t1614 = w[915] * in[4] - w[704] + w[1068];
  const double t1615 = w[916] * in[4] - w[705] + w[1069];
  const double t1616 = w[917] * in[4] - w[706] + w[1070];
  const double t1617 = w[918] * in[4] - w[707] + w[1071];
  const double t1618 = w[919] * in[4] - w[708] + w[1072];
  const double t1619 = w[920] * in[4] - w[709] + w[1073];
  const double t1620 = w[921] * in[4] - w[710] + w[1074];
  const double t1621 = w[922] * in[4] - w[711] + w[1075];
  const double t1622 = w[1076] - (w[712] + w[923] * in[4]);
  const double t1623 = w[1077] - (w[713] + w[924] * in[4]);
  const double t1624 = w[703] + w[914] * in[5] + w[1184];
  const double t1625 = w[704] + w[915] * in[5] + w[1185];
  const double t1626 = w[705] + w[916] * in[5] + w[1186];
  const double t1627 = w[706] + w[917] * in[5] + w[1187];
  const double t1628 = w[707] + w[918] * in[5] + w[1188];
  const double t1629 = w[708] + w[919] * in[5] + w[1189];
  const double t1630 = w[709] + w[920] * in[5] + w[1190];
  const double t1631 = w[710] + w[921] * in[5] + w[1191];
  const double t1632 = w[711] + w[922] * in[5] + w[1192];
  const double t1633 = w[923] * in[5] - w[712] + w[1193];
  const double t1634 = w[924] * in[5] - w[713] + w[1194];
  const double t1635 = w[646] - w[1067];
  const double t1636 = w[647] - w[1068];
  const double t1637 = w[648] - w[1069];
  const double t1638 = w[649] - w[1070];
  const double t1639 = w[650] - w[1071];
  const double t1640 = w[651] - w[1072];
  const double t1641 = w[652] - w[1073];
  const double t1642 = w[653] - w[1074];
  const double t1643 = w[654] - w[1075];
  const double t1644 = w[655] - w[1076];
  const double t1645 = w[656] - w[1077];
  const double t1646 = w[657] - w[1078];
  const double t1647 = w[833] - w[1003] * in[4] - w[1138];
  const double t1648 = w[835] - w[1004] * in[4] - w[1139];
  const double t1649 = w[837] - w[1005] * in[4] - w[1140];
  const double t1650 = w[839] - w[1006] * in[4] - w[1141];
  const double t1651 = w[841] - w[1007] * in[4] - w[1142];
  const double t1652 = w[843] - w[1008] * in[4] - w[1143];
  const double t1653 = w[845] - w[1009] * in[4] - w[1144];
  const double t1654 = w[847] - w[1010] * in[4] - w[1145];
  const double t1655 = w[849] - w[1011] * in[4] - w[1146];
  const double t1656 = w[851] - w[1012] * in[4] + w[1147];
  const double t1657 = w[853] + w[1013] * in[4] + w[1148];
  const double t1658 = w[833] + w[1003] * in[5] + w[1229];
  const double t1659 = w[835] + w[1004] * in[5] + w[1230];
  const double t1660 = w[837] + w[1005] * in[5] + w[1231];
  const double t1661 = w[839] + w[1006] * in[5] + w[1232];
  const double t1662 = w[841] + w[1007] * in[5] + w[1233];
  const double t1663 = w[843] + w[1008] * in[5] + w[1234];
  const double t1664 = w[845] + w[1009] * in[5] + w[1235];
  const double t1665 = w[847] + w[1010] * in[5] + w[1236];
  const double t1666 = w[849] + w[1011] * in[5] + w[1237];
  const double t1667 = w[851] + w[1012] * in[5] + w[1238];
  const double t1668 = w[853] - w[1013] * in[5] + w[1239];
  const double t1669 = w[646] - w[1229];
  const double t1670 = w[647] - w[1230];
  const double t1671 = w[648] - w[1231];
  const double t1672 = w[649] - w[1232];
  const double t1673 = w[650] - w[1233];
  const double t1674 = w[651] - w[1234];
  const double t1675 = w[652] - w[1235];
  const double t1676 = w[653] - w[1236];
  const double t1677 = w[654] - w[1237];
  const double t1678 = w[655] - w[1238];
  const double t1679 = w[656] - w[1239];
  const double t1680 = w[657] - w[1240];
  const double t1681 = w[1014] * in[4];
  const double t1682 = w[855] - w[1021] * in[4] - w[1157];
  const double t1683 = w[856] - w[1022] * in[4] - w[1158];
  const double t1684 = w[857] - w[1023] * in[4] - w[1159];
  const double t1685 = w[858] - w[1024] * in[4] - w[1160];
  const double t1686 = w[859] - w[1025] * in[4] - w[1161];
  const double t1687 = w[860] - w[1026] * in[4] - w[1162];
  const double t1688 = w[861] - w[1027] * in[4] - w[1163];
  const double t1689 = w[862] - w[1028] * in[4] - w[1164];
  const double t1690 = w[863] - w[1029] * in[4] + w[1165];
  const double t1691 = w[864] - w[1030] * in[4] + w[1149];
  const double t1692 = w[1014] * in[5];
  const double t1693 = w[855] + w[1021] * in[5] + w[1242];
  const double t1694 = w[856] + w[1022] * in[5] + w[1243];
  const double t1695 = w[857] + w[1023] * in[5] + w[1244];
  const double t1696 = w[858] + w[1024] * in[5] + w[1245];
  const double t1697 = w[859] + w[1025] * in[5] + w[1246];
  const double t1698 = w[860] + w[1026] * in[5] + w[1247];
  const double t1699 = w[861] + w[1027] * in[5] + w[1248];
  const double t1700 = w[862] + w[1028] * in[5] + w[1249];
  const double t1701 = w[863] + w[1029] * in[5] + w[1250];
  const double t1702 = w[864] + w[1030] * in[5] - w[1241];
  out[0] = w[646];
  out[1] = w[647];
  out[2] = w[648];
  out[3] = w[649];
  out[4] = w[650];
  out[5] = w[651];
  out[6] = w[652];
  out[7] = w[653];
  out[8] = w[654];
  out[9] = w[655];
  out[10] = w[656];
  out[11] = w[657];
  out[12] = w[292];
  out[13] = w[703];
  out[14] = w[704];
  out[15] = w[705];
  out[16] = w[706];
  out[17] = w[707];
  out[18] = w[708];
  out[19] = w[709];
  out[20] = w[710];
  out[21] = w[711];
  out[22] = w[712];
  out[23] = w[713];
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = w[834];
  out[28] = w[836];
  out[29] = w[838];
  out[30] = w[840];
  out[31] = w[842];
  out[32] = w[844];
  out[33] = w[846];
  out[34] = w[848];
  out[35] = w[850];
  out[36] = w[852];
  out[37] = w[854];
  out[38] = 0.0;
  out[39] = 0.0;
  out[40] = 0.0;
  out[41] = w[865];
  out[42] = w[866];
  out[43] = w[867];
  out[44] = w[868];
  out[45] = w[869];
  out[46] = w[870];
  out[47] = w[871];
  out[48] = w[872];
  out[49] = w[873];
  out[50] = w[874];
  out[51] = 0.0;
  out[52] = 0.0;
  out[53] = 0.0;
  out[54] = 0.0;
  out[55] = -w[914];
  out[56] = -w[915];
  out[57] = -w[916];
  out[58] = -w[917];
  out[59] = -w[918];
  out[60] = -w[919];
  out[61] = -w[920];
  out[62] = -w[921];
  out[63] = -w[922];
  out[64] = w[923];
  out[65] = w[924];
  out[66] = 0.0;
  out[67] = 0.0;
  out[68] = 0.0;
  out[69] = w[1003];
  out[70] = w[1004];
  out[71] = w[1005];
  out[72] = w[1006];
  out[73] = w[1007];
  out[74] = w[1008];
  out[75] = w[1009];
  out[76] = w[1010];
  out[77] = w[1011];
  out[78] = w[1012];
  out[79] = -w[1013];
  out[80] = 0.0;
  out[81] = 0.0;
  out[82] = 0.0;
  out[83] = w[1021];
  out[84] = w[1022];
  out[85] = w[1023];
  out[86] = w[1024];
  out[87] = w[1025];
  out[88] = w[1026];
  out[89] = w[1027];
  out[90] = w[1028];
  out[91] = w[1029];
  out[92] = w[1030];
  out[93] = w[1014];
  out[94] = 0.0;
  out[95] = 0.0;
  out[96] = 0.0;
  out[97] = 0.0;
  out[98] = 0.0;
  out[99] = w[703];
  out[100] = w[704];
  out[101] = w[705];
  out[102] = w[706];
  out[103] = w[707];
  out[104] = w[708];
  out[105] = w[709];
  out[106] = w[710];
  out[107] = w[711];
  out[108] = w[712];
  out[109] = w[713];
  out[110] = 0.0;
  out[111] = 0.0;
  out[112] = 0.0;
  out[113] = w[834];
  out[114] = w[836];
  out[115] = w[838];
  out[116] = w[840];
  out[117] = w[842];
  out[118] = w[844];
  out[119] = w[846];
  out[120] = w[848];
  out[121] = w[850];
  out[122] = w[852];
  out[123] = w[854];
  out[124] = 0.0;
  out[125] = 0.0;
  out[126] = 0.0;
  out[127] = w[865];
  out[128] = w[866];
  out[129] = w[867];
  out[130] = w[868];
  out[131] = w[869];
  out[132] = w[870];
  out[133] = w[871];
  out[134] = w[872];
  out[135] = w[873];
  out[136] = w[874];
  out[137] = 0.0;
  out[138] = 0.0;
  out[139] = t1613;
  out[140] = t1614;
  out[141] = t1615;
  out[142] = t1616;
  out[143] = t1617;
  out[144] = t1618;
  out[145] = t1619;
  out[146] = t1620;
  out[147] = t1621;
  out[148] = t1622;
  out[149] = t1623;
  out[150] = w[1078];
  out[151] = 0.0;
  out[152] = 0.0;
  out[153] = t1647;
  out[154] = t1648;
  out[155] = t1649;
  out[156] = t1650;
  out[157] = t1651;
  out[158] = t1652;
  out[159] = t1653;
  out[160] = t1654;
  out[161] = t1655;
  out[162] = t1656;
  out[163] = t1657;
  out[164] = 0.0;
  out[165] = 0.0;
  out[166] = 0.0;
  out[167] = t1682;
  out[168] = t1683;
  out[169] = t1684;
  out[170] = t1685;
  out[171] = t1686;
  out[172] = t1687;
  out[173] = t1688;
  out[174] = t1689;
  out[175] = t1690;
  out[176] = t1691;
  out[177] = -t1681;
  out[178] = 0.0;
  out[179] = 0.0;
  out[180] = 0.0;
  out[181] = -t1624;
  out[182] = -t1625;
  out[183] = -t1626;
  out[184] = -t1627;
  out[185] = -t1628;
  out[186] = -t1629;
  out[187] = -t1630;
  out[188] = -t1631;
  out[189] = -t1632;
  out[190] = t1633;
  out[191] = t1634;
  out[192] = 0.0;
  out[193] = 0.0;
  out[194] = 0.0;
  out[195] = t1658;
  out[196] = t1659;
  out[197] = t1660;
  out[198] = t1661;
  out[199] = t1662;
  out[200] = t1663;
  out[201] = t1664;
  out[202] = t1665;
  out[203] = t1666;
  out[204] = t1667;
  out[205] = t1668;
  out[206] = w[1240];
  out[207] = 0.0;
  out[208] = 0.0;
  out[209] = t1693;
  out[210] = t1694;
  out[211] = t1695;
  out[212] = t1696;
  out[213] = t1697;
  out[214] = t1698;
  out[215] = t1699;
  out[216] = t1700;
  out[217] = t1701;
  out[218] = t1702;
  out[219] = t1692;
  out[220] = 0.0;
  out[221] = 0.0;
  out[222] = 0.0;
  out[223] = in[6] * t1613 - w[1262] * in[12] - t1549 * in[13];
  out[224] = in[6] * t1614 + w[0] * t1613 - w[1263] * in[12] - t1550 * in[13];
  out[225] = in[6] * t1615 + w[0] * t1614 - w[1264] * in[12] - t1551 * in[13];
  out[226] = in[6] * t1616 + w[0] * t1615 - w[1265] * in[12] - t1552 * in[13];
  out[227] = in[6] * t1617 + w[0] * t1616 - w[1266] * in[12] - t1553 * in[13];
  out[228] = in[6] * t1618 + w[0] * t1617 - w[1267] * in[12] - t1554 * in[13];
  out[229] = in[6] * t1619 + w[0] * t1618 - w[1268] * in[12] - t1555 * in[13];
  out[230] = in[6] * t1620 + w[0] * t1619 - w[1269] * in[12] - t1556 * in[13];
  out[231] = in[6] * t1621 + w[0] * t1620 - w[1270] * in[12] - t1557 * in[13];
  out[232] = in[6] * t1622 + w[0] * t1621 - w[1271] * in[12] - t1558 * in[13];
  out[233] = in[6] * t1623 + w[0] * t1622 - w[1272] * in[12] - t1559 * in[13];
  out[234] = in[6] * w[1078] + w[0] * t1623 - w[1273] * in[12] + t1560 * in[13];
  out[235] = w[0] * w[1078] + w[1274] * in[12] + t1561 * in[13];
  out[236] = 0.0;
  out[237] = in[6] * t1647 + w[1286] * in[12] + t1581 * in[13];
  out[238] = in[6] * t1648 + w[0] * t1647 + w[1287] * in[12] + t1582 * in[13];
  out[239] = in[6] * t1649 + w[0] * t1648 + w[1288] * in[12] + t1583 * in[13];
  out[240] = in[6] * t1650 + w[0] * t1649 + w[1289] * in[12] + t1584 * in[13];
  out[241] = in[6] * t1651 + w[0] * t1650 + w[1290] * in[12] + t1585 * in[13];
  out[242] = in[6] * t1652 + w[0] * t1651 + w[1291] * in[12] + t1586 * in[13];
  out[243] = in[6] * t1653 + w[0] * t1652 + w[1292] * in[12] + t1587 * in[13];
  out[244] = in[6] * t1654 + w[0] * t1653 + w[1293] * in[12] + t1588 * in[13];
  out[245] = in[6] * t1655 + w[0] * t1654 + w[1294] * in[12] + t1589 * in[13];
  out[246] = in[6] * t1656 + w[0] * t1655 + w[1295] * in[12] + t1590 * in[13];
  out[247] = in[6] * t1657 + w[0] * t1656 + w[1296] * in[12] + t1591 * in[13];
  out[248] = w[0] * t1657 - w[1297] * in[12] + t1592 * in[13];
  out[249] = -(w[1298] * in[12] + t1593 * in[13]);
  out[250] = 0.0;
  out[251] = in[6] * t1682 + t1519 * in[12] + t1602 * in[13];
  out[252] = in[6] * t1683 + w[0] * t1682 + t1520 * in[12] + t1603 * in[13];
  out[253] = in[6] * t1684 + w[0] * t1683 + t1521 * in[12] + t1604 * in[13];
  out[254] = in[6] * t1685 + w[0] * t1684 + t1522 * in[12] + t1605 * in[13];
  out[255] = in[6] * t1686 + w[0] * t1685 + t1523 * in[12] + t1606 * in[13];
  out[256] = in[6] * t1687 + w[0] * t1686 + t1524 * in[12] + t1607 * in[13];
  out[257] = in[6] * t1688 + w[0] * t1687 + t1525 * in[12] + t1608 * in[13];
  out[258] = in[6] * t1689 + w[0] * t1688 + t1526 * in[12] + t1609 * in[13];
  out[259] = in[6] * t1690 + w[0] * t1689 + t1527 * in[12] + t1610 * in[13];
  out[260] = in[6] * t1691 + w[0] * t1690 + t1528 * in[12] + t1611 * in[13];
  out[261] = w[0] * t1691 - in[6] * t1681 + t1529 * in[12] + t1612 * in[13];
  out[262] = -(w[0] * t1681 + w[1299] * in[12] + t1594 * in[13]);
  out[263] = 0.0;
  out[264] = 0.0;
  out[265] = w[1262] * in[13] - in[7] * t1624 + t1549 * in[12];
  out[266] = w[1263] * in[13] - (in[7] * t1625 + w[0] * t1624) + t1550 * in[12];
  out[267] = w[1264] * in[13] - (in[7] * t1626 + w[0] * t1625) + t1551 * in[12];
  out[268] = w[1265] * in[13] - (in[7] * t1627 + w[0] * t1626) + t1552 * in[12];
  out[269] = w[1266] * in[13] - (in[7] * t1628 + w[0] * t1627) + t1553 * in[12];
  out[270] = w[1267] * in[13] - (in[7] * t1629 + w[0] * t1628) + t1554 * in[12];
  out[271] = w[1268] * in[13] - (in[7] * t1630 + w[0] * t1629) + t1555 * in[12];
  out[272] = w[1269] * in[13] - (in[7] * t1631 + w[0] * t1630) + t1556 * in[12];
  out[273] = w[1270] * in[13] - (in[7] * t1632 + w[0] * t1631) + t1557 * in[12];
  out[274] = in[7] * t1633 - w[0] * t1632 + w[1271] * in[13] + t1558 * in[12];
  out[275] = in[7] * t1634 + w[0] * t1633 + w[1272] * in[13] + t1559 * in[12];
  out[276] = w[0] * t1634 + w[1273] * in[13] - t1560 * in[12];
  out[277] = -(w[1274] * in[13] + t1561 * in[12]);
  out[278] = 0.0;
  out[279] = in[7] * t1658 - w[1286] * in[13] - t1581 * in[12];
  out[280] = in[7] * t1659 + w[0] * t1658 - w[1287] * in[13] - t1582 * in[12];
  out[281] = in[7] * t1660 + w[0] * t1659 - w[1288] * in[13] - t1583 * in[12];
  out[282] = in[7] * t1661 + w[0] * t1660 - w[1289] * in[13] - t1584 * in[12];
  out[283] = in[7] * t1662 + w[0] * t1661 - w[1290] * in[13] - t1585 * in[12];
  out[284] = in[7] * t1663 + w[0] * t1662 - w[1291] * in[13] - t1586 * in[12];
  out[285] = in[7] * t1664 + w[0] * t1663 - w[1292] * in[13] - t1587 * in[12];
  out[286] = in[7] * t1665 + w[0] * t1664 - w[1293] * in[13] - t1588 * in[12];
  out[287] = in[7] * t1666 + w[0] * t1665 - w[1294] * in[13] - t1589 * in[12];
  out[288] = in[7] * t1667 + w[0] * t1666 - w[1295] * in[13] - t1590 * in[12];
  out[289] = in[7] * t1668 + w[0] * t1667 - w[1296] * in[13] - t1591 * in[12];
  out[290] = in[7] * w[1240] + w[0] * t1668 + w[1297] * in[13] - t1592 * in[12];
  out[291] = w[0] * w[1240] + w[1298] * in[13] + t1593 * in[12];
  out[292] = 0.0;
  out[293] = in[7] * t1693 - t1519 * in[13] - t1602 * in[12];
  out[294] = in[7] * t1694 + w[0] * t1693 - t1520 * in[13] - t1603 * in[12];
  out[295] = in[7] * t1695 + w[0] * t1694 - t1521 * in[13] - t1604 * in[12];
  out[296] = in[7] * t1696 + w[0] * t1695 - t1522 * in[13] - t1605 * in[12];
  out[297] = in[7] * t1697 + w[0] * t1696 - t1523 * in[13] - t1606 * in[12];
  out[298] = in[7] * t1698 + w[0] * t1697 - t1524 * in[13] - t1607 * in[12];
  out[299] = in[7] * t1699 + w[0] * t1698 - t1525 * in[13] - t1608 * in[12];
  out[300] = in[7] * t1700 + w[0] * t1699 - t1526 * in[13] - t1609 * in[12];
  out[301] = in[7] * t1701 + w[0] * t1700 - t1527 * in[13] - t1610 * in[12];
  out[302] = in[7] * t1702 + w[0] * t1701 - t1528 * in[13] - t1611 * in[12];
  out[303] = in[7] * t1692 + w[0] * t1702 - t1529 * in[13] - t1612 * in[12];
  out[304] = w[0] * t1692 + w[1299] * in[13] + t1594 * in[12];
  out[305] = 0.0;
  out[306] = 0.0;
  out[307] = in[8] * t1635;
  out[308] = in[8] * t1636 + in[10] * t1635;
  out[309] = in[8] * t1637 + in[10] * t1636;
  out[310] = in[8] * t1638 + in[10] * t1637;
  out[311] = in[8] * t1639 + in[10] * t1638;
  out[312] = in[8] * t1640 + in[10] * t1639;
  out[313] = in[8] * t1641 + in[10] * t1640;
  out[314] = in[8] * t1642 + in[10] * t1641;
  out[315] = in[8] * t1643 + in[10] * t1642;
  out[316] = in[8] * t1644 + in[10] * t1643;
  out[317] = in[8] * t1645 + in[10] * t1644;
  out[318] = in[8] * t1646 + in[10] * t1645;
  out[319] = in[8] * w[292] + in[10] * t1646;
  out[320] = in[10] * w[292];
  out[321] = in[8] * w[1138];
  out[322] = in[8] * w[1139] + in[10] * w[1138];
  out[323] = in[8] * w[1140] + in[10] * w[1139];
  out[324] = in[8] * w[1141] + in[10] * w[1140];
  out[325] = in[8] * w[1142] + in[10] * w[1141];
  out[326] = in[8] * w[1143] + in[10] * w[1142];
  out[327] = in[8] * w[1144] + in[10] * w[1143];
  out[328] = in[8] * w[1145] + in[10] * w[1144];
  out[329] = in[8] * w[1146] + in[10] * w[1145];
  out[330] = in[10] * w[1146] - in[8] * w[1147];
  out[331] = -(in[8] * w[1148] + in[10] * w[1147]);
  out[332] = -(in[10] * w[1148]);
  out[333] = 0.0;
  out[334] = 0.0;
  out[335] = in[8] * w[1157];
  out[336] = in[8] * w[1158] + in[10] * w[1157];
  out[337] = in[8] * w[1159] + in[10] * w[1158];
  out[338] = in[8] * w[1160] + in[10] * w[1159];
  out[339] = in[8] * w[1161] + in[10] * w[1160];
  out[340] = in[8] * w[1162] + in[10] * w[1161];
  out[341] = in[8] * w[1163] + in[10] * w[1162];
  out[342] = in[8] * w[1164] + in[10] * w[1163];
  out[343] = in[10] * w[1164] - in[8] * w[1165];
  out[344] = -(in[8] * w[1149] + in[10] * w[1165]);
  out[345] = -(in[10] * w[1149]);
  out[346] = 0.0;
  out[347] = 0.0;
  out[348] = 0.0;
  out[349] = in[9] * w[1184];
  out[350] = in[9] * w[1185] + in[11] * w[1184];
  out[351] = in[9] * w[1186] + in[11] * w[1185];
  out[352] = in[9] * w[1187] + in[11] * w[1186];
  out[353] = in[9] * w[1188] + in[11] * w[1187];
  out[354] = in[9] * w[1189] + in[11] * w[1188];
  out[355] = in[9] * w[1190] + in[11] * w[1189];
  out[356] = in[9] * w[1191] + in[11] * w[1190];
  out[357] = in[9] * w[1192] + in[11] * w[1191];
  out[358] = in[11] * w[1192] - in[9] * w[1193];
  out[359] = -(in[9] * w[1194] + in[11] * w[1193]);
  out[360] = -(in[11] * w[1194]);
  out[361] = 0.0;
  out[362] = 0.0;
  out[363] = in[9] * t1669;
  out[364] = in[9] * t1670 + in[11] * t1669;
  out[365] = in[9] * t1671 + in[11] * t1670;
  out[366] = in[9] * t1672 + in[11] * t1671;
  out[367] = in[9] * t1673 + in[11] * t1672;
  out[368] = in[9] * t1674 + in[11] * t1673;
  out[369] = in[9] * t1675 + in[11] * t1674;
  out[370] = in[9] * t1676 + in[11] * t1675;
  out[371] = in[9] * t1677 + in[11] * t1676;
  out[372] = in[9] * t1678 + in[11] * t1677;
  out[373] = in[9] * t1679 + in[11] * t1678;
  out[374] = in[9] * t1680 + in[11] * t1679;
  out[375] = in[9] * w[292] + in[11] * t1680;
  out[376] = in[11] * w[292];
  out[377] = -(in[9] * w[1242]);
  out[378] = -(in[9] * w[1243] + in[11] * w[1242]);
  out[379] = -(in[9] * w[1244] + in[11] * w[1243]);
  out[380] = -(in[9] * w[1245] + in[11] * w[1244]);
  out[381] = -(in[9] * w[1246] + in[11] * w[1245]);
  out[382] = -(in[9] * w[1247] + in[11] * w[1246]);
  out[383] = -(in[9] * w[1248] + in[11] * w[1247]);
  out[384] = -(in[9] * w[1249] + in[11] * w[1248]);
  out[385] = -(in[9] * w[1250] + in[11] * w[1249]);
  out[386] = in[9] * w[1241] - in[11] * w[1250];
  out[387] = in[11] * w[1241];
  out[388] = 0.0;
  out[389] = 0.0;
  out[390] = 0.0;
}

}  // namespace
}  // namespace hisnet::generated::half_car_p3q2

extern "C" void hisnet_half_car_p3q2_tf(const double* in, double* out) noexcept {
  double w[1302];
  hisnet::generated::half_car_p3q2::tf_part0(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part1(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part2(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part3(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part4(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part5(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part6(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part7(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part8(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part9(in, out, w);
  hisnet::generated::half_car_p3q2::tf_part10(in, out, w);
}

// out[0] = deg_p
// out[1] = deg_q
// out[2] = deg_den
extern "C" void hisnet_half_car_p3q2_layout(const double* in, double* out) noexcept {
  (void)in;
  out[0] = 3.0;
  out[1] = 2.0;
  out[2] = 12.0;
}
