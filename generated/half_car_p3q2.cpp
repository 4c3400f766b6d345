// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.1.0
// Spec hash: fnv1a64:ea6652bdccd817a7
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_half_car_p3q2_tf: 30 inputs, 391 outputs, 11947 operations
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

constexpr char kSpecHash[] = "fnv1a64:ea6652bdccd817a7";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.1.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:ea6652bdccd817a7\",\"symbol_prefix\":\"hisnet_half_car_p3q2_\",\"functions\":["
    "{\"name\":\"tf\",\"symbol\":\"hisnet_half_car_p3q2_tf\",\"num_inputs\":30,\"num_outputs\":391,\"operations\":11947,\"inputs\":[\"m_s\",\"I_r\",\"m_uL\",\"m_uR\",\"l_L\",\"l_R\",\"k_L\",\"k_R\",\"k_tL\",\"k_tR\",\"c_tL\",\"c_tR\",\"A_u\",\"A_l\",\"R_u\",\"R_l\",\"A_P0\",\"A_P1\",\"A_P2\",\"A_P3\",\"A_Q0\",\"A_Q1\",\"A_Q2\",\"B_P0\",\"B_P1\",\"B_P2\",\"B_P3\",\"B_Q0\",\"B_Q1\",\"B_Q2\"],\"outputs\":[\"den[0]\",\"den[1]\",\"den[2]\",\"den[3]\",\"den[4]\",\"den[5]\",\"den[6]\",\"den[7]\",\"den[8]\",\"den[9]\",\"den[10]\",\"den[11]\",\"den[12]\",\"z_s/z_rL[0]\",\"z_s/z_rL[1]\",\"z_s/z_rL[2]\",\"z_s/z_rL[3]\",\"z_s/z_rL[4]\",\"z_s/z_rL[5]\",\"z_s/z_rL[6]\",\"z_s/z_rL[7]\",\"z_s/z_rL[8]\",\"z_s/z_rL[9]\",\"z_s/z_rL[10]\",\"z_s/z_rL[11]\",\"z_s/z_rL[12]\",\"z_s/z_rL[13]\",\"z_s/z_rR[0]\",\"z_s/z_rR[1]\",\"z_s/z_rR[2]\",\"z_s/z_rR[3]\",\"z_s/z_rR[4]\",\"z_s/z_rR[5]\",\"z_s/z_rR[6]\",\"z_s/z_rR[7]\",\"z_s/z_rR[8]\",\"z_s/z_rR[9]\",\"z_s/z_rR[10]\",\"z_s/z_rR[11]\",\"z_s/z_rR[12]\",\"z_s/z_rR[13]\",\"z_s/M_x[0]\",\"z_s/M_x[1]\",\"z_s/M_x[2]\",\"z_s/M_x[3]\",\"z_s/M_x[4]\",\"z_s/M_x[5]\",\"z_s/M_x[6]\",\"z_s/M_x[7]\",\"z_s/M_x[8]\",\"z_s/M_x[9]\",\"z_s/M_x[10]\",\"z_s/M_x[11]\",\"z_s/M_x[12]\",\"z_s/M_x[13]\",\"theta/z_rL[0]\",\"theta/z_rL[1]\",\"theta/z_rL[2]\",\"theta/z_rL[3]\",\"theta/z_rL[4]\",\"theta/z_rL[5]\",\"theta/z_rL[6]\",\"theta/z_rL[7]\",\"theta/z_rL[8]\",\"theta/z_rL[9]\",\"theta/z_rL[10]\",\"theta/z_rL[11]\",\"theta/z_rL[12]\",\"theta/z_rL[13]\",\"theta/z_rR[0]\",\"theta/z_rR[1]\",\"theta/z_rR[2]\",\"theta/z_rR[3]\",\"theta/z_rR[4]\",\"theta/z_rR[5]\",\"theta/z_rR[6]\",\"theta/z_rR[7]\",\"theta/z_rR[8]\",\"theta/z_rR[9]\",\"theta/z_rR[10]\",\"theta/z_rR[11]\",\"theta/z_rR[12]\",\"theta/z_rR[13]\",\"theta/M_x[0]\",\"theta/M_x[1]\",\"theta/M_x[2]\",\"theta/M_x[3]\",\"theta/M_x[4]\",\"theta/M_x[5]\",\"theta/M_x[6]\",\"theta/M_x[7]\",\"theta/M_x[8]\",\"theta/M_x[9]\",\"theta/M_x[10]\",\"theta/M_x[11]\",\"theta/M_x[12]\",\"theta/M_x[13]\",\"zdd_s/z_rL[0]\",\"zdd_s/z_rL[1]\",\"zdd_s/z_rL[2]\",\"zdd_s/z_rL[3]\",\"zdd_s/z_rL[4]\",\"zdd_s/z_rL[5]\",\"zdd_s/z_rL[6]\",\"zdd_s/z_rL[7]\",\"zdd_s/z_rL[8]\",\"zdd_s/z_rL[9]\",\"zdd_s/z_rL[10]\",\"zdd_s/z_rL[11]\",\"zdd_s/z_rL[12]\",\"zdd_s/z_rL[13]\",\"zdd_s/z_rR[0]\",\"zdd_s/z_rR[1]\",\"zdd_s/z_rR[2]\",\"zdd_s/z_rR[3]\",\"zdd_s/z_rR[4]\",\"zdd_s/z_rR[5]\",\"zdd_s/z_rR[6]\",\"zdd_s/z_rR[7]\",\"zdd_s/z_rR[8]\",\"zdd_s/z_rR[9]\",\"zdd_s/z_rR[10]\",\"zdd_s/z_rR[11]\",\"zdd_s/z_rR[12]\",\"zdd_s/z_rR[13]\",\"zdd_s/M_x[0]\",\"zdd_s/M_x[1]\",\"zdd_s/M_x[2]\",\"zdd_s/M_x[3]\",\"zdd_s/M_x[4]\",\"zdd_s/M_x[5]\",\"zdd_s/M_x[6]\",\"zdd_s/M_x[7]\",\"zdd_s/M_x[8]\",\"zdd_s/M_x[9]\",\"zdd_s/M_x[10]\",\"zdd_s/M_x[11]\",\"zdd_s/M_x[12]\",\"zdd_s/M_x[13]\",\"Delta_L/z_rL[0]\",\"Delta_L/z_rL[1]\",\"Delta_L/z_rL[2]\",\"Delta_L/z_rL[3]\",\"Delta_L/z_rL[4]\",\"Delta_L/z_rL[5]\",\"Delta_L/z_rL[6]\",\"Delta_L/z_rL[7]\",\"Delta_L/z_rL[8]\",\"Delta_L/z_rL[9]\",\"Delta_L/z_rL[10]\",\"Delta_L/z_rL[11]\",\"Delta_L/z_rL[12]\",\"Delta_L/z_rL[13]\",\"Delta_L/z_rR[0]\",\"Delta_L/z_rR[1]\",\"Delta_L/z_rR[2]\",\"Delta_L/z_rR[3]\",\"Delta_L/z_rR[4]\",\"Delta_L/z_rR[5]\",\"Delta_L/z_rR[6]\",\"Delta_L/z_rR[7]\",\"Delta_L/z_rR[8]\",\"Delta_L/z_rR[9]\",\"Delta_L/z_rR[10]\",\"Delta_L/z_rR[11]\",\"Delta_L/z_rR[12]\",\"Delta_L/z_rR[13]\",\"Delta_L/M_x[0]\",\"Delta_L/M_x[1]\",\"Delta_L/M_x[2]\",\"Delta_L/M_x[3]\",\"Delta_L/M_x[4]\",\"Delta_L/M_x[5]\",\"Delta_L/M_x[6]\",\"Delta_L/M_x[7]\",\"Delta_L/M_x[8]\",\"Delta_L/M_x[9]\",\"Delta_L/M_x[10]\",\"Delta_L/M_x[11]\",\"Delta_L/M_x[12]\",\"Delta_L/M_x[13]\",\"Delta_R/z_rL[0]\",\"Delta_R/z_rL[1]\",\"Delta_R/z_rL[2]\",\"Delta_R/z_rL[3]\",\"Delta_R/z_rL[4]\",\"Delta_R/z_rL[5]\",\"Delta_R/z_rL[6]\",\"Delta_R/z_rL[7]\",\"Delta_R/z_rL[8]\",\"Delta_R/z_rL[9]\",\"Delta_R/z_rL[10]\",\"Delta_R/z_rL[11]\",\"Delta_R/z_rL[12]\",\"Delta_R/z_rL[13]\",\"Delta_R/z_rR[0]\",\"Delta_R/z_rR[1]\",\"Delta_R/z_rR[2]\",\"Delta_R/z_rR[3]\",\"Delta_R/z_rR[4]\",\"Delta_R/z_rR[5]\",\"Delta_R/z_rR[6]\",\"Delta_R/z_rR[7]\",\"Delta_R/z_rR[8]\",\"Delta_R/z_rR[9]\",\"Delta_R/z_rR[10]\",\"Delta_R/z_rR[11]\",\"Delta_R/z_rR[12]\",\"Delta_R/z_rR[13]\",\"Delta_R/M_x[0]\",\"Delta_R/M_x[1]\",\"Delta_R/M_x[2]\",\"Delta_R/M_x[3]\",\"Delta_R/M_x[4]\",\"Delta_R/M_x[5]\",\"Delta_R/M_x[6]\",\"Delta_R/M_x[7]\",\"Delta_R/M_x[8]\",\"Delta_R/M_x[9]\",\"Delta_R/M_x[10]\",\"Delta_R/M_x[11]\",\"Delta_R/M_x[12]\",\"Delta_R/M_x[13]\",\"F_L/z_rL[0]\",\"F_L/z_rL[1]\",\"F_L/z_rL[2]\",\"F_L/z_rL[3]\",\"F_L/z_rL[4]\",\"F_L/z_rL[5]\",\"F_L/z_rL[6]\",\"F_L/z_rL[7]\",\"F_L/z_rL[8]\",\"F_L/z_rL[9]\",\"F_L/z_rL[10]\",\"F_L/z_rL[11]\",\"F_L/z_rL[12]\",\"F_L/z_rL[13]\",\"F_L/z_rR[0]\",\"F_L/z_rR[1]\",\"F_L/z_rR[2]\",\"F_L/z_rR[3]\",\"F_L/z_rR[4]\",\"F_L/z_rR[5]\",\"F_L/z_rR[6]\",\"F_L/z_rR[7]\",\"F_L/z_rR[8]\",\"F_L/z_rR[9]\",\"F_L/z_rR[10]\",\"F_L/z_rR[11]\",\"F_L/z_rR[12]\",\"F_L/z_rR[13]\",\"F_L/M_x[0]\",\"F_L/M_x[1]\",\"F_L/M_x[2]\",\"F_L/M_x[3]\",\"F_L/M_x[4]\",\"F_L/M_x[5]\",\"F_L/M_x[6]\",\"F_L/M_x[7]\",\"F_L/M_x[8]\",\"F_L/M_x[9]\",\"F_L/M_x[10]\",\"F_L/M_x[11]\",\"F_L/M_x[12]\",\"F_L/M_x[13]\",\"F_R/z_rL[0]\",\"F_R/z_rL[1]\",\"F_R/z_rL[2]\",\"F_R/z_rL[3]\",\"F_R/z_rL[4]\",\"F_R/z_rL[5]\",\"F_R/z_rL[6]\",\"F_R/z_rL[7]\",\"F_R/z_rL[8]\",\"F_R/z_rL[9]\",\"F_R/z_rL[10]\",\"F_R/z_rL[11]\",\"F_R/z_rL[12]\",\"F_R/z_rL[13]\",\"F_R/z_rR[0]\",\"F_R/z_rR[1]\",\"F_R/z_rR[2]\",\"F_R/z_rR[3]\",\"F_R/z_rR[4]\",\"F_R/z_rR[5]\",\"F_R/z_rR[6]\",\"F_R/z_rR[7]\",\"F_R/z_rR[8]\",\"F_R/z_rR[9]\",\"F_R/z_rR[10]\",\"F_R/z_rR[11]\",\"F_R/z_rR[12]\",\"F_R/z_rR[13]\",\"F_R/M_x[0]\",\"F_R/M_x[1]\",\"F_R/M_x[2]\",\"F_R/M_x[3]\",\"F_R/M_x[4]\",\"F_R/M_x[5]\",\"F_R/M_x[6]\",\"F_R/M_x[7]\",\"F_R/M_x[8]\",\"F_R/M_x[9]\",\"F_R/M_x[10]\",\"F_R/M_x[11]\",\"F_R/M_x[12]\",\"F_R/M_x[13]\",\"F_tL/z_rL[0]\",\"F_tL/z_rL[1]\",\"F_tL/z_rL[2]\",\"F_tL/z_rL[3]\",\"F_tL/z_rL[4]\",\"F_tL/z_rL[5]\",\"F_tL/z_rL[6]\",\"F_tL/z_rL[7]\",\"F_tL/z_rL[8]\",\"F_tL/z_rL[9]\",\"F_tL/z_rL[10]\",\"F_tL/z_rL[11]\",\"F_tL/z_rL[12]\",\"F_tL/z_rL[13]\",\"F_tL/z_rR[0]\",\"F_tL/z_rR[1]\",\"F_tL/z_rR[2]\",\"F_tL/z_rR[3]\",\"F_tL/z_rR[4]\",\"F_tL/z_rR[5]\",\"F_tL/z_rR[6]\",\"F_tL/z_rR[7]\",\"F_tL/z_rR[8]\",\"F_tL/z_rR[9]\",\"F_tL/z_rR[10]\",\"F_tL/z_rR[11]\",\"F_tL/z_rR[12]\",\"F_tL/z_rR[13]\",\"F_tL/M_x[0]\",\"F_tL/M_x[1]\",\"F_tL/M_x[2]\",\"F_tL/M_x[3]\",\"F_tL/M_x[4]\",\"F_tL/M_x[5]\",\"F_tL/M_x[6]\",\"F_tL/M_x[7]\",\"F_tL/M_x[8]\",\"F_tL/M_x[9]\",\"F_tL/M_x[10]\",\"F_tL/M_x[11]\",\"F_tL/M_x[12]\",\"F_tL/M_x[13]\",\"F_tR/z_rL[0]\",\"F_tR/z_rL[1]\",\"F_tR/z_rL[2]\",\"F_tR/z_rL[3]\",\"F_tR/z_rL[4]\",\"F_tR/z_rL[5]\",\"F_tR/z_rL[6]\",\"F_tR/z_rL[7]\",\"F_tR/z_rL[8]\",\"F_tR/z_rL[9]\",\"F_tR/z_rL[10]\",\"F_tR/z_rL[11]\",\"F_tR/z_rL[12]\",\"F_tR/z_rL[13]\",\"F_tR/z_rR[0]\",\"F_tR/z_rR[1]\",\"F_tR/z_rR[2]\",\"F_tR/z_rR[3]\",\"F_tR/z_rR[4]\",\"F_tR/z_rR[5]\",\"F_tR/z_rR[6]\",\"F_tR/z_rR[7]\",\"F_tR/z_rR[8]\",\"F_tR/z_rR[9]\",\"F_tR/z_rR[10]\",\"F_tR/z_rR[11]\",\"F_tR/z_rR[12]\",\"F_tR/z_rR[13]\",\"F_tR/M_x[0]\",\"F_tR/M_x[1]\",\"F_tR/M_x[2]\",\"F_tR/M_x[3]\",\"F_tR/M_x[4]\",\"F_tR/M_x[5]\",\"F_tR/M_x[6]\",\"F_tR/M_x[7]\",\"F_tR/M_x[8]\",\"F_tR/M_x[9]\",\"F_tR/M_x[10]\",\"F_tR/M_x[11]\",\"F_tR/M_x[12]\",\"F_tR/M_x[13]\"]}"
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
// Split into 12 parts of at most 1000 operations.
namespace hisnet::generated::half_car_p3q2 {
namespace {

[[gnu::noinline]] void tf_part0(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t0 = w[0] = -in[4];
  const double t1 = w[1] = -in[12];
  const double t2 = w[2] = in[12] * in[12] * in[14] + in[13] * in[13] * in[15];
  const double t3 = -1.0 * -1.0;
  const double t4 = t2 * t3;
  w[3] = in[6] * t3 + in[7] * t3;
  w[4] = t4 + t4;
  const double t7 = -1.0 * t0;
  const double t8 = -1.0 * in[5];
  w[5] = in[6] * t7 + in[7] * t8;
  w[6] = t2 * t7 + t2 * t8;
  w[7] = in[6] * -1.0;
  w[8] = t2 * -1.0;
  w[9] = in[7] * -1.0;
  const double t14 = -1.0 * t1;
  const double t15 = -1.0 * in[13];
  w[10] = t14 + t15;
  w[11] = t15 + t14;
  const double t18 = t0 * -1.0;
  const double t19 = in[5] * -1.0;
  w[12] = in[6] * t18 + in[7] * t19;
  w[13] = t2 * t18 + t2 * t19;
  const double t22 = t0 * t0;
  const double t23 = in[5] * in[5];
  w[14] = in[6] * t22 + in[7] * t23;
  w[15] = t2 * t22 + t2 * t23;
  const double t26 = w[16] = in[6] * t0;
  const double t27 = w[17] = t2 * t0;
  const double t28 = w[18] = in[7] * in[5];
  const double t29 = w[19] = t2 * in[5];
  w[20] = t0 * t1 + in[5] * in[13];
  w[21] = t0 * in[13] + in[5] * t1;
  const double t32 = w[22] = in[6] + in[8];
  const double t33 = w[23] = t2 + in[10];
  const double t34 = w[24] = in[7] + in[9];
  const double t35 = w[25] = t2 + in[11];
  const double t36 = t1 * -1.0;
  const double t37 = in[13] * -1.0;
  const double t38 = t36 + t37;
  w[26] = -(in[16] * t38);
  w[27] = -(in[17] * t38);
  w[28] = -(in[18] * t38);
  w[29] = -(in[19] * t38);
  const double t43 = t1 * t0 + in[13] * in[5];
  const double t44 = w[30] = -(in[16] * t43);
  const double t45 = w[31] = -(in[17] * t43);
  const double t46 = w[32] = -(in[18] * t43);
  const double t47 = w[33] = -(in[19] * t43);
  const double t48 = w[34] = -(in[16] * t1);
  const double t49 = w[35] = -(in[17] * t1);
  const double t50 = w[36] = -(in[18] * t1);
  const double t51 = w[37] = -(in[19] * t1);
  const double t52 = w[38] = -(in[16] * in[13]);
  const double t53 = w[39] = -(in[17] * in[13]);
  const double t54 = w[40] = -(in[18] * in[13]);
  const double t55 = w[41] = -(in[19] * in[13]);
  const double t56 = t37 + t36;
  w[42] = -(in[23] * t56);
  w[43] = -(in[24] * t56);
  w[44] = -(in[25] * t56);
  w[45] = -(in[26] * t56);
  const double t61 = in[13] * t0 + t1 * in[5];
  const double t62 = w[46] = -(in[23] * t61);
  const double t63 = w[47] = -(in[24] * t61);
  const double t64 = w[48] = -(in[25] * t61);
  const double t65 = w[49] = -(in[26] * t61);
  const double t66 = w[50] = -(in[23] * in[13]);
  const double t67 = w[51] = -(in[24] * in[13]);
  const double t68 = w[52] = -(in[25] * in[13]);
  const double t69 = w[53] = -(in[26] * in[13]);
  const double t70 = w[54] = -(in[23] * t1);
  const double t71 = w[55] = -(in[24] * t1);
  const double t72 = w[56] = -(in[25] * t1);
  const double t73 = w[57] = -(in[26] * t1);
  const double t74 = w[58] = in[20] * in[27];
  const double t75 = w[59] = in[20] * in[28] + in[21] * in[27];
  const double t76 = w[60] = in[20] * in[29] + in[21] * in[28] + in[22] * in[27];
  const double t77 = w[61] = in[21] * in[29] + in[22] * in[28];
  const double t78 = w[62] = in[22] * in[29];
  const double t79 = w[63] = in[3] * t78;
  const double t80 = w[64] = t52 * in[27];
  const double t81 = w[65] = t52 * in[28] + t53 * in[27];
  const double t82 = w[66] = t52 * in[29] + t53 * in[28] + t54 * in[27];
  const double t83 = w[67] = t53 * in[29] + t54 * in[28] + t55 * in[27];
  const double t84 = w[68] = t54 * in[29] + t55 * in[28];
  const double t85 = w[69] = t55 * in[29];
  const double t86 = w[70] = -(in[20] * t70);
  const double t87 = w[71] = -(in[20] * t71 + in[21] * t70);
  const double t88 = w[72] = -(in[20] * t72 + in[21] * t71 + in[22] * t70);
  const double t89 = w[73] = -(in[20] * t73 + in[21] * t72 + in[22] * t71);
  const double t90 = w[74] = -(in[21] * t73 + in[22] * t72);
  const double t91 = w[75] = -(in[22] * t73);
  const double t92 = w[76] = t34 * t74 - in[13] * t80 + t1 * t86;
  const double t93 = w[77] = t34 * t75 + t35 * t74 - in[13] * t81 + t1 * t87;
  const double t94 = w[78] = t34 * t76 + t35 * t75 + in[3] * t74 - in[13] * t82 + t1 * t88;
  const double t95 = w[79] = t34 * t77 + t35 * t76 + in[3] * t75 - in[13] * t83 + t1 * t89;
  const double t96 = w[80] = t34 * t78 + t35 * t77 + in[3] * t76 - in[13] * t84 + t1 * t90;
  const double t97 = w[81] = t35 * t78 + in[3] * t77 - in[13] * t85 + t1 * t91;
  const double t98 = w[82] = in[2] * t79;
  const double t99 = w[83] = t48 * in[27];
  const double t100 = w[84] = t48 * in[28] + t49 * in[27];
  const double t101 = w[85] = t48 * in[29] + t49 * in[28] + t50 * in[27];
  const double t102 = w[86] = t49 * in[29] + t50 * in[28] + t51 * in[27];
  const double t103 = w[87] = t50 * in[29] + t51 * in[28];
  const double t104 = w[88] = t51 * in[29];
  const double t105 = w[89] = -(in[3] * t104);
  const double t106 = w[90] = t48 * t70 - t52 * t66;
  const double t107 = w[91] = t48 * t71 + t49 * t70 - (t52 * t67 + t53 * t66);
  const double t108 = w[92] = t48 * t72 + t49 * t71 + t50 * t70 - (t52 * t68 + t53 * t67 + t54 * t66);
  const double t109 = w[93] = t48 * t73 + t49 * t72 + t50 * t71 + t51 * t70 - (t52 * t69 + t53 * t68 + t54 * t67 + t55 * t66);
  const double t110 = w[94] = t49 * t73 + t50 * t72 + t51 * t71 - (t53 * t69 + t54 * t68 + t55 * t67);
  const double t111 = w[95] = t50 * t73 + t51 * t72 - (t54 * t69 + t55 * t68);
  const double t112 = w[96] = t51 * t73 - t55 * t69;
  const double t113 = w[97] = t1 * t106;
  const double t114 = w[98] = t1 * t107;
  const double t115 = w[99] = t1 * t108;
  const double t116 = w[100] = t1 * t109;
  const double t117 = w[101] = t1 * t110;
  const double t118 = w[102] = t1 * t111;
  const double t119 = w[103] = t1 * t112;
  const double t120 = w[104] = -(t34 * t99) + t113;
  const double t121 = w[105] = -(t34 * t100 + t35 * t99) + t114;
  const double t122 = w[106] = -(t34 * t101 + t35 * t100 + in[3] * t99) + t115;
  const double t123 = w[107] = -(t34 * t102 + t35 * t101 + in[3] * t100) + t116;
  const double t124 = w[108] = -(t34 * t103 + t35 * t102 + in[3] * t101) + t117;
  const double t125 = w[109] = -(t34 * t104 + t35 * t103 + in[3] * t102) + t118;
  const double t126 = w[110] = -(t35 * t104 + in[3] * t103) + t119;
  const double t127 = w[111] = -(in[20] * t66);
  const double t128 = w[112] = -(in[20] * t67 + in[21] * t66);
  const double t129 = w[113] = -(in[20] * t68 + in[21] * t67 + in[22] * t66);
  const double t130 = w[114] = -(in[20] * t69 + in[21] * t68 + in[22] * t67);
  const double t131 = w[115] = -(in[21] * t69 + in[22] * t68);
  const double t132 = w[116] = -(in[22] * t69);
  const double t133 = w[117] = -(in[3] * t132);
  const double t134 = w[118] = in[13] * t106;
  const double t135 = w[119] = in[13] * t107;
  const double t136 = w[120] = in[13] * t108;
  const double t137 = w[121] = in[13] * t109;
  const double t138 = w[122] = in[13] * t110;
  const double t139 = w[123] = in[13] * t111;
  const double t140 = w[124] = in[13] * t112;
  const double t141 = w[125] = -(t34 * t127) + t134;
  const double t142 = w[126] = -(t34 * t128 + t35 * t127) + t135;
  const double t143 = w[127] = -(t34 * t129 + t35 * t128 + in[3] * t127) + t136;
  const double t144 = w[128] = -(t34 * t130 + t35 * t129 + in[3] * t128) + t137;
  const double t145 = w[129] = -(t34 * t131 + t35 * t130 + in[3] * t129) + t138;
  const double t146 = w[130] = -(t34 * t132 + t35 * t131 + in[3] * t130) + t139;
  const double t147 = w[131] = -(t35 * t132 + in[3] * t131) + t140;
  w[132] = t32 * t92 + t1 * t120 - in[13] * t141;
  w[133] = t32 * t93 + t33 * t92 + t1 * t121 - in[13] * t142;
  w[134] = t32 * t94 + t33 * t93 + in[2] * t92 + t1 * t122 - in[13] * t143;
  w[135] = t32 * t95 + t33 * t94 + in[2] * t93 + t1 * t123 - in[13] * t144;
  w[136] = t32 * t96 + t33 * t95 + in[2] * t94 + t1 * t124 - in[13] * t145;
  w[137] = t32 * t97 + t33 * t96 + in[2] * t95 + t1 * t125 - in[13] * t146;
  w[138] = t32 * t79 + t33 * t97 + in[2] * t96 + t1 * t126 - in[13] * t147;
  w[139] = t33 * t79 + in[2] * t97 + t1 * t105 - in[13] * t133;
  w[140] = in[1] * t98;
  const double t157 = w[141] = t26 * t92;
  const double t158 = w[142] = t26 * t93 + t27 * t92;
  const double t159 = w[143] = t26 * t94 + t27 * t93;
  const double t160 = w[144] = t26 * t95 + t27 * t94;
  const double t161 = w[145] = t26 * t96 + t27 * t95;
  const double t162 = w[146] = t26 * t97 + t27 * t96;
  const double t163 = w[147] = t26 * t79 + t27 * t97;
  const double t164 = w[148] = t27 * t79;
  const double t165 = w[149] = t44 * in[27];
  const double t166 = w[150] = t44 * in[28] + t45 * in[27];
  const double t167 = w[151] = t44 * in[29] + t45 * in[28] + t46 * in[27];
  const double t168 = w[152] = t45 * in[29] + t46 * in[28] + t47 * in[27];
  const double t169 = w[153] = t46 * in[29] + t47 * in[28];
  const double t170 = w[154] = t47 * in[29];
  const double t171 = w[155] = -(in[3] * t170);
  const double t172 = w[156] = t44 * t70 - t52 * t62;
  const double t173 = w[157] = t44 * t71 + t45 * t70 - (t52 * t63 + t53 * t62);
  const double t174 = w[158] = t44 * t72 + t45 * t71 + t46 * t70 - (t52 * t64 + t53 * t63 + t54 * t62);
  const double t175 = w[159] = t44 * t73 + t45 * t72 + t46 * t71 + t47 * t70 - (t52 * t65 + t53 * t64 + t54 * t63 + t55 * t62);
  const double t176 = w[160] = t45 * t73 + t46 * t72 + t47 * t71 - (t53 * t65 + t54 * t64 + t55 * t63);
  const double t177 = w[161] = t46 * t73 + t47 * t72 - (t54 * t65 + t55 * t64);
  const double t178 = w[162] = t47 * t73 - t55 * t65;
  const double t179 = w[163] = t1 * t172;
  const double t180 = w[164] = t1 * t173;
  const double t181 = w[165] = t1 * t174;
  const double t182 = w[166] = t1 * t175;
  const double t183 = w[167] = t1 * t176;
  const double t184 = w[168] = t1 * t177;
  const double t185 = w[169] = t1 * t178;
  const double t186 = w[170] = t28 * t80 - t34 * t165 + t179;
  const double t187 = w[171] = t28 * t81 + t29 * t80 - (t34 * t166 + t35 * t165) + t180;
  const double t188 = w[172] = t28 * t82 + t29 * t81 - (t34 * t167 + t35 * t166 + in[3] * t165) + t181;
  const double t189 = w[173] = t28 * t83 + t29 * t82 - (t34 * t168 + t35 * t167 + in[3] * t166) + t182;
  const double t190 = w[174] = t28 * t84 + t29 * t83 - (t34 * t169 + t35 * t168 + in[3] * t167) + t183;
  const double t191 = w[175] = t28 * t85 + t29 * t84 - (t34 * t170 + t35 * t169 + in[3] * t168) + t184;
  const double t192 = w[176] = t29 * t85 - (t35 * t170 + in[3] * t169) + t185;
  const double t193 = w[177] = -(in[20] * t62);
  const double t194 = w[178] = -(in[20] * t63 + in[21] * t62);
  const double t195 = w[179] = -(in[20] * t64 + in[21] * t63 + in[22] * t62);
  const double t196 = w[180] = -(in[20] * t65 + in[21] * t64 + in[22] * t63);
  const double t197 = w[181] = -(in[21] * t65 + in[22] * t64);
  const double t198 = w[182] = -(in[22] * t65);
  const double t199 = w[183] = -(in[3] * t198);
  const double t200 = w[184] = in[13] * t172;
  const double t201 = w[185] = in[13] * t173;
  const double t202 = w[186] = in[13] * t174;
  const double t203 = w[187] = in[13] * t175;
  const double t204 = w[188] = in[13] * t176;
  const double t205 = w[189] = in[13] * t177;
  const double t206 = w[190] = in[13] * t178;
  const double t207 = w[191] = t28 * t86 - t34 * t193 + t200;
  const double t208 = w[192] = t28 * t87 + t29 * t86 - (t34 * t194 + t35 * t193) + t201;
  const double t209 = w[193] = t28 * t88 + t29 * t87 - (t34 * t195 + t35 * t194 + in[3] * t193) + t202;
  const double t210 = w[194] = t28 * t89 + t29 * t88 - (t34 * t196 + t35 * t195 + in[3] * t194) + t203;
  const double t211 = w[195] = t28 * t90 + t29 * t89 - (t34 * t197 + t35 * t196 + in[3] * t195) + t204;
  const double t212 = w[196] = t28 * t91 + t29 * t90 - (t34 * t198 + t35 * t197 + in[3] * t196) + t205;
  const double t213 = w[197] = t29 * t91 - (t35 * t198 + in[3] * t197) + t206;
  w[198] = t157 + t1 * t186 - in[13] * t207;
  w[199] = t158 + t1 * t187 - in[13] * t208;
  w[200] = t159 + t1 * t188 - in[13] * t209;
  w[201] = t160 + t1 * t189 - in[13] * t210;
  w[202] = t161 + t1 * t190 - in[13] * t211;
  w[203] = t162 + t1 * t191 - in[13] * t212;
  w[204] = t163 + t1 * t192 - in[13] * t213;
  w[205] = t164 + t1 * t171 - in[13] * t199;
  const double t222 = w[206] = -(in[13] * t99) + t1 * t127;
  const double t223 = w[207] = -(in[13] * t100) + t1 * t128;
  const double t224 = w[208] = -(in[13] * t101) + t1 * t129;
  w[209] = -(in[13] * t102) + t1 * t130;
  w[210] = -(in[13] * t103) + t1 * t131;
  w[211] = -(in[13] * t104) + t1 * t132;
  const double t228 = w[212] = t28 * t74 - in[13] * t165 + t1 * t193;
  const double t229 = w[213] = t28 * t75 + t29 * t74 - in[13] * t166 + t1 * t194;
  const double t230 = w[214] = t28 * t76 + t29 * t75 - in[13] * t167 + t1 * t195;
  w[215] = t28 * t77 + t29 * t76 - in[13] * t168 + t1 * t196;
  w[216] = t28 * t78 + t29 * t77 - in[13] * t169 + t1 * t197;
  const double t233 = w[217] = t29 * t78 - in[13] * t170 + t1 * t198;
  w[218] = -(in[2] * t233);
  const double t235 = w[219] = t44 * t66 - t48 * t62;
  const double t236 = w[220] = t44 * t67 + t45 * t66 - (t48 * t63 + t49 * t62);
  const double t237 = w[221] = t44 * t68 + t45 * t67 + t46 * t66 - (t48 * t64 + t49 * t63 + t50 * t62);
  const double t238 = w[222] = t44 * t69 + t45 * t68 + t46 * t67 + t47 * t66 - (t48 * t65 + t49 * t64 + t50 * t63 + t51 * t62);
  const double t239 = w[223] = t45 * t69 + t46 * t68 + t47 * t67 - (t49 * t65 + t50 * t64 + t51 * t63);
  const double t240 = w[224] = t46 * t69 + t47 * t68 - (t50 * t65 + t51 * t64);
  const double t241 = w[225] = t47 * t69 - t51 * t65;
  const double t242 = w[226] = t1 * t235;
  const double t243 = w[227] = t1 * t236;
  const double t244 = w[228] = t1 * t237;
  const double t245 = w[229] = t1 * t238;
  const double t246 = w[230] = t1 * t239;
  const double t247 = w[231] = t1 * t240;
  const double t248 = w[232] = t1 * t241;
  const double t249 = w[233] = t28 * t99 + t242;
  const double t250 = w[234] = t28 * t100 + t29 * t99 + t243;
  const double t251 = w[235] = t28 * t101 + t29 * t100 + t244;
  w[236] = t28 * t102 + t29 * t101 + t245;
  w[237] = t28 * t103 + t29 * t102 + t246;
  w[238] = t28 * t104 + t29 * t103 + t247;
  w[239] = t29 * t104 + t248;
  const double t256 = w[240] = in[13] * t235;
  const double t257 = w[241] = in[13] * t236;
  const double t258 = w[242] = in[13] * t237;
  const double t259 = w[243] = in[13] * t238;
  const double t260 = w[244] = in[13] * t239;
  const double t261 = w[245] = in[13] * t240;
  const double t262 = w[246] = in[13] * t241;
  const double t263 = w[247] = t28 * t127 + t256;
  const double t264 = w[248] = t28 * t128 + t29 * t127 + t257;
  const double t265 = w[249] = t28 * t129 + t29 * t128 + t258;
  w[250] = t28 * t130 + t29 * t129 + t259;
  w[251] = t28 * t131 + t29 * t130 + t260;
  w[252] = t28 * t132 + t29 * t131 + t261;
  w[253] = t29 * t132 + t262;
  w[254] = t26 * t222 - t32 * t228 + t1 * t249 - in[13] * t263;
  w[255] = t26 * t223 + t27 * t222 - (t32 * t229 + t33 * t228) + t1 * t250 - in[13] * t264;
  w[256] = t26 * t224 + t27 * t223 - (t32 * t230 + t33 * t229 + in[2] * t228) + t1 * t251 - in[13] * t265;
}

[[gnu::noinline]] void tf_part1(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t273 = w[257] = w[16] * w[209] + w[17] * w[208] - (w[22] * w[215] + w[23] * w[214] + in[2] * w[213]) + w[1] * w[236] - in[13] * w[250];
  const double t274 = w[258] = w[16] * w[210] + w[17] * w[209] - (w[22] * w[216] + w[23] * w[215] + in[2] * w[214]) + w[1] * w[237] - in[13] * w[251];
  const double t275 = w[259] = w[16] * w[211] + w[17] * w[210] - (w[22] * w[217] + w[23] * w[216] + in[2] * w[215]) + w[1] * w[238] - in[13] * w[252];
  const double t276 = w[260] = w[17] * w[211] - (w[23] * w[217] + in[2] * w[216]) + w[1] * w[239] - in[13] * w[253];
  const double t277 = w[261] = -(in[2] * w[155]);
  const double t278 = w[262] = in[3] * w[225];
  const double t279 = w[263] = w[18] * w[90] + w[24] * w[219];
  const double t280 = w[264] = w[18] * w[91] + w[19] * w[90] + (w[24] * w[220] + w[25] * w[219]);
  const double t281 = w[265] = w[18] * w[92] + w[19] * w[91] + (w[24] * w[221] + w[25] * w[220] + in[3] * w[219]);
  const double t282 = w[266] = w[18] * w[93] + w[19] * w[92] + (w[24] * w[222] + w[25] * w[221] + in[3] * w[220]);
  const double t283 = w[267] = w[18] * w[94] + w[19] * w[93] + (w[24] * w[223] + w[25] * w[222] + in[3] * w[221]);
  const double t284 = w[268] = w[18] * w[95] + w[19] * w[94] + (w[24] * w[224] + w[25] * w[223] + in[3] * w[222]);
  const double t285 = w[269] = w[18] * w[96] + w[19] * w[95] + (w[24] * w[225] + w[25] * w[224] + in[3] * w[223]);
  const double t286 = w[270] = w[19] * w[96] + (w[25] * w[225] + in[3] * w[224]);
  const double t287 = w[271] = w[16] * w[104] - w[22] * w[170] - in[13] * t279;
  const double t288 = w[272] = w[16] * w[105] + w[17] * w[104] - (w[22] * w[171] + w[23] * w[170]) - in[13] * t280;
  const double t289 = w[273] = w[16] * w[106] + w[17] * w[105] - (w[22] * w[172] + w[23] * w[171] + in[2] * w[170]) - in[13] * t281;
  const double t290 = w[274] = w[16] * w[107] + w[17] * w[106] - (w[22] * w[173] + w[23] * w[172] + in[2] * w[171]) - in[13] * t282;
  const double t291 = w[275] = w[16] * w[108] + w[17] * w[107] - (w[22] * w[174] + w[23] * w[173] + in[2] * w[172]) - in[13] * t283;
  const double t292 = w[276] = w[16] * w[109] + w[17] * w[108] - (w[22] * w[175] + w[23] * w[174] + in[2] * w[173]) - in[13] * t284;
  const double t293 = w[277] = w[16] * w[110] + w[17] * w[109] - (w[22] * w[176] + w[23] * w[175] + in[2] * w[174]) - in[13] * t285;
  const double t294 = w[278] = w[16] * w[89] + w[17] * w[110] - (w[22] * w[155] + w[23] * w[176] + in[2] * w[175]) - in[13] * t286;
  const double t295 = w[279] = w[17] * w[89] - (w[23] * w[155] + in[2] * w[176]) - in[13] * t278;
  const double t296 = w[14] * w[134] + w[15] * w[133] + in[1] * w[132] - (w[16] * w[200] + w[17] * w[199]) + (w[18] * w[256] + w[19] * w[255]) - w[20] * t289;
  const double t297 = w[14] * w[135] + w[15] * w[134] + in[1] * w[133] - (w[16] * w[201] + w[17] * w[200]) + (w[18] * t273 + w[19] * w[256]) - w[20] * t290;
  const double t298 = w[14] * w[136] + w[15] * w[135] + in[1] * w[134] - (w[16] * w[202] + w[17] * w[201]) + (w[18] * t274 + w[19] * t273) - w[20] * t291;
  const double t299 = w[14] * w[137] + w[15] * w[136] + in[1] * w[135] - (w[16] * w[203] + w[17] * w[202]) + (w[18] * t275 + w[19] * t274) - w[20] * t292;
  const double t300 = w[14] * w[138] + w[15] * w[137] + in[1] * w[136] - (w[16] * w[204] + w[17] * w[203]) + (w[18] * t276 + w[19] * t275) - w[20] * t293;
  const double t301 = w[14] * w[139] + w[15] * w[138] + in[1] * w[137] - (w[16] * w[205] + w[17] * w[204]) + (w[18] * w[218] + w[19] * t276) - w[20] * t294;
  const double t302 = w[280] = -(in[2] * w[183]);
  const double t303 = w[281] = w[16] * w[125] - w[22] * w[191] - w[1] * t279;
  const double t304 = w[282] = w[16] * w[126] + w[17] * w[125] - (w[22] * w[192] + w[23] * w[191]) - w[1] * t280;
  const double t305 = w[283] = w[16] * w[127] + w[17] * w[126] - (w[22] * w[193] + w[23] * w[192] + in[2] * w[191]) - w[1] * t281;
  const double t306 = w[284] = w[16] * w[128] + w[17] * w[127] - (w[22] * w[194] + w[23] * w[193] + in[2] * w[192]) - w[1] * t282;
  const double t307 = w[285] = w[16] * w[129] + w[17] * w[128] - (w[22] * w[195] + w[23] * w[194] + in[2] * w[193]) - w[1] * t283;
  const double t308 = w[286] = w[16] * w[130] + w[17] * w[129] - (w[22] * w[196] + w[23] * w[195] + in[2] * w[194]) - w[1] * t284;
  const double t309 = w[287] = w[16] * w[131] + w[17] * w[130] - (w[22] * w[197] + w[23] * w[196] + in[2] * w[195]) - w[1] * t285;
  const double t310 = w[288] = w[16] * w[117] + w[17] * w[131] - (w[22] * w[183] + w[23] * w[197] + in[2] * w[196]) - w[1] * t286;
  const double t311 = w[289] = w[17] * w[117] - (w[23] * w[183] + in[2] * w[197]) - w[1] * t278;
  w[290] = w[14] * w[132] - w[16] * w[198] + w[18] * w[254] - w[20] * t287 + w[21] * t303;
  w[291] = w[14] * w[133] + w[15] * w[132] - (w[16] * w[199] + w[17] * w[198]) + (w[18] * w[255] + w[19] * w[254]) - w[20] * t288 + w[21] * t304;
  w[292] = t296 + w[21] * t305;
  w[293] = t297 + w[21] * t306;
  w[294] = t298 + w[21] * t307;
  w[295] = t299 + w[21] * t308;
  w[296] = t300 + w[21] * t309;
  w[297] = t301 + w[21] * t310;
  w[298] = w[14] * w[82] + w[15] * w[139] + in[1] * w[138] - w[17] * w[205] + w[19] * w[218] - w[20] * t295 + w[21] * t311;
  w[299] = w[15] * w[82] + in[1] * w[139] - w[20] * t277 + w[21] * t302;
  w[300] = in[0] * w[140];
  const double t323 = w[301] = w[8] * w[64];
  const double t324 = w[302] = w[8] * w[65];
  const double t325 = w[303] = w[8] * w[66];
  const double t326 = w[304] = w[8] * w[67];
  const double t327 = w[305] = w[8] * w[68];
  const double t328 = w[306] = w[8] * w[69];
  const double t329 = w[307] = w[26] * in[27];
  const double t330 = w[308] = w[26] * in[28] + w[27] * in[27];
  const double t331 = w[309] = w[26] * in[29] + w[27] * in[28] + w[28] * in[27];
  const double t332 = w[310] = w[27] * in[29] + w[28] * in[28] + w[29] * in[27];
  const double t333 = w[311] = w[28] * in[29] + w[29] * in[28];
  const double t334 = w[312] = w[29] * in[29];
  const double t335 = w[313] = -(in[3] * t334);
  const double t336 = w[314] = w[26] * w[54] - w[38] * w[42];
  const double t337 = w[315] = w[26] * w[55] + w[27] * w[54] - (w[38] * w[43] + w[39] * w[42]);
  const double t338 = w[316] = w[26] * w[56] + w[27] * w[55] + w[28] * w[54] - (w[38] * w[44] + w[39] * w[43] + w[40] * w[42]);
  const double t339 = w[317] = w[26] * w[57] + w[27] * w[56] + w[28] * w[55] + w[29] * w[54] - (w[38] * w[45] + w[39] * w[44] + w[40] * w[43] + w[41] * w[42]);
  const double t340 = w[318] = w[27] * w[57] + w[28] * w[56] + w[29] * w[55] - (w[39] * w[45] + w[40] * w[44] + w[41] * w[43]);
  const double t341 = w[319] = w[28] * w[57] + w[29] * w[56] - (w[40] * w[45] + w[41] * w[44]);
  const double t342 = w[320] = w[29] * w[57] - w[41] * w[45];
  const double t343 = w[321] = w[1] * t336;
  const double t344 = w[322] = w[1] * t337;
  const double t345 = w[323] = w[1] * t338;
  const double t346 = w[324] = w[1] * t339;
  const double t347 = w[325] = w[1] * t340;
  const double t348 = w[326] = w[1] * t341;
  const double t349 = w[327] = w[1] * t342;
  const double t350 = w[328] = w[9] * w[64] - w[24] * t329 + t343;
  const double t351 = w[329] = w[9] * w[65] + t323 - (w[24] * t330 + w[25] * t329) + t344;
  const double t352 = w[330] = w[9] * w[66] + t324 - (w[24] * t331 + w[25] * t330 + in[3] * t329) + t345;
  const double t353 = w[331] = w[9] * w[67] + t325 - (w[24] * t332 + w[25] * t331 + in[3] * t330) + t346;
  const double t354 = w[332] = w[9] * w[68] + t326 - (w[24] * t333 + w[25] * t332 + in[3] * t331) + t347;
  const double t355 = w[333] = w[9] * w[69] + t327 - (w[24] * t334 + w[25] * t333 + in[3] * t332) + t348;
  const double t356 = w[334] = t328 - (w[25] * t334 + in[3] * t333) + t349;
  const double t357 = w[335] = w[8] * w[70];
  const double t358 = w[336] = w[8] * w[71];
  const double t359 = w[337] = w[8] * w[72];
  const double t360 = w[338] = w[8] * w[73];
  const double t361 = w[339] = w[8] * w[74];
  const double t362 = w[340] = w[8] * w[75];
  const double t363 = w[341] = -(in[20] * w[42]);
  const double t364 = w[342] = -(in[20] * w[43] + in[21] * w[42]);
  const double t365 = w[343] = -(in[20] * w[44] + in[21] * w[43] + in[22] * w[42]);
  const double t366 = w[344] = -(in[20] * w[45] + in[21] * w[44] + in[22] * w[43]);
  const double t367 = w[345] = -(in[21] * w[45] + in[22] * w[44]);
  const double t368 = w[346] = -(in[22] * w[45]);
  const double t369 = w[347] = -(in[3] * t368);
  const double t370 = w[348] = in[13] * t336;
  const double t371 = w[349] = in[13] * t337;
  const double t372 = w[350] = in[13] * t338;
  const double t373 = w[351] = in[13] * t339;
  const double t374 = w[352] = in[13] * t340;
  const double t375 = w[353] = in[13] * t341;
  const double t376 = w[354] = in[13] * t342;
  const double t377 = w[355] = w[9] * w[70] - w[24] * t363 + t370;
  const double t378 = w[356] = w[9] * w[71] + t357 - (w[24] * t364 + w[25] * t363) + t371;
  const double t379 = w[357] = w[9] * w[72] + t358 - (w[24] * t365 + w[25] * t364 + in[3] * t363) + t372;
  const double t380 = w[358] = w[9] * w[73] + t359 - (w[24] * t366 + w[25] * t365 + in[3] * t364) + t373;
  const double t381 = w[359] = w[9] * w[74] + t360 - (w[24] * t367 + w[25] * t366 + in[3] * t365) + t374;
  const double t382 = w[360] = w[9] * w[75] + t361 - (w[24] * t368 + w[25] * t367 + in[3] * t366) + t375;
  const double t383 = w[361] = t362 - (w[25] * t368 + in[3] * t367) + t376;
  w[362] = w[7] * w[76] + w[1] * t350 - in[13] * t377;
  w[363] = w[7] * w[77] + w[8] * w[76] + w[1] * t351 - in[13] * t378;
  w[364] = w[7] * w[78] + w[8] * w[77] + w[1] * t352 - in[13] * t379;
  w[365] = w[7] * w[79] + w[8] * w[78] + w[1] * t353 - in[13] * t380;
  w[366] = w[7] * w[80] + w[8] * w[79] + w[1] * t354 - in[13] * t381;
  w[367] = w[7] * w[81] + w[8] * w[80] + w[1] * t355 - in[13] * t382;
  w[368] = w[7] * w[63] + w[8] * w[81] + w[1] * t356 - in[13] * t383;
  w[369] = w[8] * w[63] + w[1] * t335 - in[13] * t369;
  const double t392 = w[370] = w[8] * w[58];
  const double t393 = w[371] = w[8] * w[59];
  const double t394 = w[372] = w[8] * w[60];
  const double t395 = w[373] = w[8] * w[61];
  const double t396 = w[374] = w[8] * w[62];
  const double t397 = w[375] = w[9] * w[58] - in[13] * t329 + w[1] * t363;
  const double t398 = w[376] = w[9] * w[59] + t392 - in[13] * t330 + w[1] * t364;
  const double t399 = w[377] = w[9] * w[60] + t393 - in[13] * t331 + w[1] * t365;
  const double t400 = w[378] = w[9] * w[61] + t394 - in[13] * t332 + w[1] * t366;
  const double t401 = w[379] = w[9] * w[62] + t395 - in[13] * t333 + w[1] * t367;
  const double t402 = w[380] = t396 - in[13] * t334 + w[1] * t368;
  w[381] = -(in[2] * t402);
  const double t404 = w[382] = w[8] * w[83];
  const double t405 = w[383] = w[8] * w[84];
  const double t406 = w[384] = w[8] * w[85];
  const double t407 = w[385] = w[8] * w[86];
  const double t408 = w[386] = w[8] * w[87];
  const double t409 = w[387] = w[8] * w[88];
  const double t410 = w[388] = w[26] * w[50] - w[34] * w[42];
  const double t411 = w[389] = w[26] * w[51] + w[27] * w[50] - (w[34] * w[43] + w[35] * w[42]);
  const double t412 = w[390] = w[26] * w[52] + w[27] * w[51] + w[28] * w[50] - (w[34] * w[44] + w[35] * w[43] + w[36] * w[42]);
  const double t413 = w[391] = w[26] * w[53] + w[27] * w[52] + w[28] * w[51] + w[29] * w[50] - (w[34] * w[45] + w[35] * w[44] + w[36] * w[43] + w[37] * w[42]);
  const double t414 = w[392] = w[27] * w[53] + w[28] * w[52] + w[29] * w[51] - (w[35] * w[45] + w[36] * w[44] + w[37] * w[43]);
  const double t415 = w[393] = w[28] * w[53] + w[29] * w[52] - (w[36] * w[45] + w[37] * w[44]);
  const double t416 = w[394] = w[29] * w[53] - w[37] * w[45];
  const double t417 = w[395] = w[1] * t410;
  const double t418 = w[396] = w[1] * t411;
  const double t419 = w[397] = w[1] * t412;
  const double t420 = w[398] = w[1] * t413;
  const double t421 = w[399] = w[1] * t414;
  const double t422 = w[400] = w[1] * t415;
  const double t423 = w[401] = w[1] * t416;
  const double t424 = w[402] = w[9] * w[83] + t417;
  const double t425 = w[403] = w[9] * w[84] + t404 + t418;
  const double t426 = w[404] = w[9] * w[85] + t405 + t419;
  const double t427 = w[405] = w[9] * w[86] + t406 + t420;
  const double t428 = w[406] = w[9] * w[87] + t407 + t421;
  const double t429 = w[407] = w[9] * w[88] + t408 + t422;
  const double t430 = w[408] = t409 + t423;
  const double t431 = w[409] = w[8] * w[111];
  const double t432 = w[410] = w[8] * w[112];
  const double t433 = w[411] = w[8] * w[113];
  const double t434 = w[412] = w[8] * w[114];
  const double t435 = w[413] = w[8] * w[115];
  const double t436 = w[414] = w[8] * w[116];
  const double t437 = w[415] = in[13] * t410;
  const double t438 = w[416] = in[13] * t411;
  const double t439 = w[417] = in[13] * t412;
  const double t440 = w[418] = in[13] * t413;
  const double t441 = w[419] = in[13] * t414;
  const double t442 = w[420] = in[13] * t415;
  const double t443 = w[421] = in[13] * t416;
  const double t444 = w[422] = w[9] * w[111] + t437;
  const double t445 = w[423] = w[9] * w[112] + t431 + t438;
  const double t446 = w[424] = w[9] * w[113] + t432 + t439;
  const double t447 = w[425] = w[9] * w[114] + t433 + t440;
  const double t448 = w[426] = w[9] * w[115] + t434 + t441;
  const double t449 = w[427] = w[9] * w[116] + t435 + t442;
  const double t450 = w[428] = t436 + t443;
  w[429] = w[7] * w[206] - w[22] * t397 + w[1] * t424 - in[13] * t444;
  w[430] = w[7] * w[207] + w[8] * w[206] - (w[22] * t398 + w[23] * t397) + w[1] * t425 - in[13] * t445;
  w[431] = w[7] * w[208] + w[8] * w[207] - (w[22] * t399 + w[23] * t398 + in[2] * t397) + w[1] * t426 - in[13] * t446;
  w[432] = w[7] * w[209] + w[8] * w[208] - (w[22] * t400 + w[23] * t399 + in[2] * t398) + w[1] * t427 - in[13] * t447;
  w[433] = w[7] * w[210] + w[8] * w[209] - (w[22] * t401 + w[23] * t400 + in[2] * t399) + w[1] * t428 - in[13] * t448;
  w[434] = w[7] * w[211] + w[8] * w[210] - (w[22] * t402 + w[23] * t401 + in[2] * t400) + w[1] * t429 - in[13] * t449;
  w[435] = w[8] * w[211] - (w[23] * t402 + in[2] * t401) + w[1] * t430 - in[13] * t450;
  w[436] = -(in[2] * t335);
  const double t459 = w[437] = w[8] * w[90];
  const double t460 = w[438] = w[8] * w[91];
  const double t461 = w[439] = w[8] * w[92];
  const double t462 = w[440] = w[8] * w[93];
  w[441] = w[8] * w[94];
  w[442] = w[8] * w[95];
  w[443] = w[8] * w[96];
  w[444] = in[3] * t416;
  w[445] = w[9] * w[90] + w[24] * t410;
  w[446] = w[9] * w[91] + t459 + (w[24] * t411 + w[25] * t410);
  w[447] = w[9] * w[92] + t460 + (w[24] * t412 + w[25] * t411 + in[3] * t410);
  w[448] = w[9] * w[93] + t461 + (w[24] * t413 + w[25] * t412 + in[3] * t411);
  w[449] = w[9] * w[94] + t462 + (w[24] * t414 + w[25] * t413 + in[3] * t412);
}

[[gnu::noinline]] void tf_part2(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t472 = w[450] = w[9] * w[95] + w[441] + (w[24] * w[393] + w[25] * w[392] + in[3] * w[391]);
  const double t473 = w[451] = w[9] * w[96] + w[442] + (w[24] * w[394] + w[25] * w[393] + in[3] * w[392]);
  const double t474 = w[452] = w[443] + (w[25] * w[394] + in[3] * w[393]);
  const double t475 = w[453] = w[7] * w[104] - w[22] * w[328] - in[13] * w[445];
  const double t476 = w[454] = w[7] * w[105] + w[8] * w[104] - (w[22] * w[329] + w[23] * w[328]) - in[13] * w[446];
  const double t477 = w[455] = w[7] * w[106] + w[8] * w[105] - (w[22] * w[330] + w[23] * w[329] + in[2] * w[328]) - in[13] * w[447];
  const double t478 = w[456] = w[7] * w[107] + w[8] * w[106] - (w[22] * w[331] + w[23] * w[330] + in[2] * w[329]) - in[13] * w[448];
  const double t479 = w[457] = w[7] * w[108] + w[8] * w[107] - (w[22] * w[332] + w[23] * w[331] + in[2] * w[330]) - in[13] * w[449];
  const double t480 = w[458] = w[7] * w[109] + w[8] * w[108] - (w[22] * w[333] + w[23] * w[332] + in[2] * w[331]) - in[13] * t472;
  const double t481 = w[459] = w[7] * w[110] + w[8] * w[109] - (w[22] * w[334] + w[23] * w[333] + in[2] * w[332]) - in[13] * t473;
  const double t482 = w[460] = w[7] * w[89] + w[8] * w[110] - (w[22] * w[313] + w[23] * w[334] + in[2] * w[333]) - in[13] * t474;
  const double t483 = w[461] = w[8] * w[89] - (w[23] * w[313] + in[2] * w[334]) - in[13] * w[444];
  const double t484 = w[462] = -(in[2] * w[347]);
  const double t485 = w[463] = w[7] * w[125] - w[22] * w[355] - w[1] * w[445];
  const double t486 = w[464] = w[7] * w[126] + w[8] * w[125] - (w[22] * w[356] + w[23] * w[355]) - w[1] * w[446];
  const double t487 = w[465] = w[7] * w[127] + w[8] * w[126] - (w[22] * w[357] + w[23] * w[356] + in[2] * w[355]) - w[1] * w[447];
  const double t488 = w[466] = w[7] * w[128] + w[8] * w[127] - (w[22] * w[358] + w[23] * w[357] + in[2] * w[356]) - w[1] * w[448];
  const double t489 = w[467] = w[7] * w[129] + w[8] * w[128] - (w[22] * w[359] + w[23] * w[358] + in[2] * w[357]) - w[1] * w[449];
  const double t490 = w[468] = w[7] * w[130] + w[8] * w[129] - (w[22] * w[360] + w[23] * w[359] + in[2] * w[358]) - w[1] * t472;
  const double t491 = w[469] = w[7] * w[131] + w[8] * w[130] - (w[22] * w[361] + w[23] * w[360] + in[2] * w[359]) - w[1] * t473;
  const double t492 = w[470] = w[7] * w[117] + w[8] * w[131] - (w[22] * w[347] + w[23] * w[361] + in[2] * w[360]) - w[1] * t474;
  const double t493 = w[471] = w[8] * w[117] - (w[23] * w[347] + in[2] * w[361]) - w[1] * w[444];
  w[472] = w[12] * w[132] - w[16] * w[362] + w[18] * w[429] - w[20] * t475 + w[21] * t485;
  const double t495 = w[473] = w[12] * w[133] + w[13] * w[132] - (w[16] * w[363] + w[17] * w[362]) + (w[18] * w[430] + w[19] * w[429]) - w[20] * t476 + w[21] * t486;
  const double t496 = w[12] * w[134] + w[13] * w[133] - (w[16] * w[364] + w[17] * w[363]) + (w[18] * w[431] + w[19] * w[430]) - w[20] * t477 + w[21] * t487;
  const double t497 = w[12] * w[135] + w[13] * w[134] - (w[16] * w[365] + w[17] * w[364]) + (w[18] * w[432] + w[19] * w[431]) - w[20] * t478 + w[21] * t488;
  const double t498 = w[12] * w[136] + w[13] * w[135] - (w[16] * w[366] + w[17] * w[365]) + (w[18] * w[433] + w[19] * w[432]) - w[20] * t479 + w[21] * t489;
  const double t499 = w[12] * w[137] + w[13] * w[136] - (w[16] * w[367] + w[17] * w[366]) + (w[18] * w[434] + w[19] * w[433]) - w[20] * t480 + w[21] * t490;
  const double t500 = w[474] = w[12] * w[138] + w[13] * w[137] - (w[16] * w[368] + w[17] * w[367]) + (w[18] * w[435] + w[19] * w[434]) - w[20] * t481 + w[21] * t491;
  w[475] = w[12] * w[139] + w[13] * w[138] - (w[16] * w[369] + w[17] * w[368]) + (w[18] * w[381] + w[19] * w[435]) - w[20] * t482 + w[21] * t492;
  w[476] = w[12] * w[82] + w[13] * w[139] - w[17] * w[369] + w[19] * w[381] - w[20] * t483 + w[21] * t493;
  w[477] = w[13] * w[82] - w[20] * w[436] + w[21] * t484;
  w[478] = -(in[1] * w[369]);
  const double t505 = w[479] = w[16] * w[375];
  const double t506 = w[480] = w[16] * w[376] + w[17] * w[375];
  const double t507 = w[481] = w[16] * w[377] + w[17] * w[376];
  const double t508 = w[482] = w[16] * w[378] + w[17] * w[377];
  const double t509 = w[483] = w[16] * w[379] + w[17] * w[378];
  const double t510 = w[484] = w[16] * w[380] + w[17] * w[379];
  const double t511 = w[485] = w[17] * w[380];
  const double t512 = w[486] = w[8] * w[149];
  const double t513 = w[487] = w[8] * w[150];
  const double t514 = w[488] = w[8] * w[151];
  const double t515 = w[489] = w[8] * w[152];
  const double t516 = w[490] = w[8] * w[153];
  const double t517 = w[491] = w[8] * w[154];
  const double t518 = w[492] = w[26] * w[46] - w[30] * w[42];
  const double t519 = w[493] = w[26] * w[47] + w[27] * w[46] - (w[30] * w[43] + w[31] * w[42]);
  const double t520 = w[494] = w[26] * w[48] + w[27] * w[47] + w[28] * w[46] - (w[30] * w[44] + w[31] * w[43] + w[32] * w[42]);
  const double t521 = w[495] = w[26] * w[49] + w[27] * w[48] + w[28] * w[47] + w[29] * w[46] - (w[30] * w[45] + w[31] * w[44] + w[32] * w[43] + w[33] * w[42]);
  const double t522 = w[496] = w[27] * w[49] + w[28] * w[48] + w[29] * w[47] - (w[31] * w[45] + w[32] * w[44] + w[33] * w[43]);
  const double t523 = w[497] = w[28] * w[49] + w[29] * w[48] - (w[32] * w[45] + w[33] * w[44]);
  const double t524 = w[498] = w[29] * w[49] - w[33] * w[45];
  const double t525 = w[499] = w[1] * t518;
  const double t526 = w[500] = w[1] * t519;
  const double t527 = w[501] = w[1] * t520;
  const double t528 = w[502] = w[1] * t521;
  const double t529 = w[503] = w[1] * t522;
  const double t530 = w[504] = w[1] * t523;
  const double t531 = w[505] = w[1] * t524;
  const double t532 = w[506] = w[9] * w[149] - w[18] * w[307] + t525;
  const double t533 = w[507] = w[9] * w[150] + t512 - (w[18] * w[308] + w[19] * w[307]) + t526;
  const double t534 = w[508] = w[9] * w[151] + t513 - (w[18] * w[309] + w[19] * w[308]) + t527;
  const double t535 = w[509] = w[9] * w[152] + t514 - (w[18] * w[310] + w[19] * w[309]) + t528;
  const double t536 = w[510] = w[9] * w[153] + t515 - (w[18] * w[311] + w[19] * w[310]) + t529;
  const double t537 = w[511] = w[9] * w[154] + t516 - (w[18] * w[312] + w[19] * w[311]) + t530;
  const double t538 = w[512] = t517 - w[19] * w[312] + t531;
  const double t539 = w[513] = w[8] * w[177];
  const double t540 = w[514] = w[8] * w[178];
  const double t541 = w[515] = w[8] * w[179];
  const double t542 = w[516] = w[8] * w[180];
  const double t543 = w[517] = w[8] * w[181];
  const double t544 = w[518] = w[8] * w[182];
  const double t545 = w[519] = in[13] * t518;
  const double t546 = w[520] = in[13] * t519;
  const double t547 = w[521] = in[13] * t520;
  const double t548 = w[522] = in[13] * t521;
  const double t549 = w[523] = in[13] * t522;
  const double t550 = w[524] = in[13] * t523;
  const double t551 = w[525] = in[13] * t524;
  const double t552 = w[526] = w[9] * w[177] - w[18] * w[341] + t545;
  const double t553 = w[527] = w[9] * w[178] + t539 - (w[18] * w[342] + w[19] * w[341]) + t546;
  const double t554 = w[528] = w[9] * w[179] + t540 - (w[18] * w[343] + w[19] * w[342]) + t547;
  const double t555 = w[529] = w[9] * w[180] + t541 - (w[18] * w[344] + w[19] * w[343]) + t548;
  const double t556 = w[530] = w[9] * w[181] + t542 - (w[18] * w[345] + w[19] * w[344]) + t549;
  const double t557 = w[531] = w[9] * w[182] + t543 - (w[18] * w[346] + w[19] * w[345]) + t550;
  const double t558 = w[532] = t544 - w[19] * w[346] + t551;
  const double t559 = w[533] = w[7] * w[212] - t505 + w[1] * t532 - in[13] * t552;
  const double t560 = w[534] = w[7] * w[213] + w[8] * w[212] - t506 + w[1] * t533 - in[13] * t553;
  const double t561 = w[535] = w[7] * w[214] + w[8] * w[213] - t507 + w[1] * t534 - in[13] * t554;
  const double t562 = w[536] = w[7] * w[215] + w[8] * w[214] - t508 + w[1] * t535 - in[13] * t555;
  const double t563 = w[537] = w[7] * w[216] + w[8] * w[215] - t509 + w[1] * t536 - in[13] * t556;
  const double t564 = w[538] = w[7] * w[217] + w[8] * w[216] - t510 + w[1] * t537 - in[13] * t557;
  const double t565 = w[539] = w[8] * w[217] - t511 + w[1] * t538 - in[13] * t558;
  const double t566 = w[540] = w[16] * w[328];
  const double t567 = w[541] = w[16] * w[329] + w[17] * w[328];
  const double t568 = w[542] = w[16] * w[330] + w[17] * w[329];
  const double t569 = w[543] = w[16] * w[331] + w[17] * w[330];
  const double t570 = w[544] = w[16] * w[332] + w[17] * w[331];
  const double t571 = w[545] = w[16] * w[333] + w[17] * w[332];
  const double t572 = w[546] = w[16] * w[334] + w[17] * w[333];
  const double t573 = w[547] = w[16] * w[313] + w[17] * w[334];
  const double t574 = w[548] = w[17] * w[313];
  const double t575 = w[549] = w[8] * w[156];
  const double t576 = w[550] = w[8] * w[157];
  const double t577 = w[551] = w[8] * w[158];
  const double t578 = w[552] = w[8] * w[159];
  const double t579 = w[553] = w[8] * w[160];
  const double t580 = w[554] = w[8] * w[161];
  const double t581 = w[555] = w[8] * w[162];
  const double t582 = w[556] = in[3] * t524;
  const double t583 = w[557] = w[9] * w[156] - w[18] * w[314] + w[24] * t518;
  const double t584 = w[558] = w[9] * w[157] + t575 - (w[18] * w[315] + w[19] * w[314]) + (w[24] * t519 + w[25] * t518);
  const double t585 = w[559] = w[9] * w[158] + t576 - (w[18] * w[316] + w[19] * w[315]) + (w[24] * t520 + w[25] * t519 + in[3] * t518);
  const double t586 = w[560] = w[9] * w[159] + t577 - (w[18] * w[317] + w[19] * w[316]) + (w[24] * t521 + w[25] * t520 + in[3] * t519);
  const double t587 = w[561] = w[9] * w[160] + t578 - (w[18] * w[318] + w[19] * w[317]) + (w[24] * t522 + w[25] * t521 + in[3] * t520);
  const double t588 = w[562] = w[9] * w[161] + t579 - (w[18] * w[319] + w[19] * w[318]) + (w[24] * t523 + w[25] * t522 + in[3] * t521);
  const double t589 = w[563] = w[9] * w[162] + t580 - (w[18] * w[320] + w[19] * w[319]) + (w[24] * t524 + w[25] * t523 + in[3] * t522);
  const double t590 = w[564] = t581 - w[19] * w[320] + (w[25] * t524 + in[3] * t523);
  const double t591 = w[565] = w[7] * w[170] - t566 - in[13] * t583;
  const double t592 = w[566] = w[7] * w[171] + w[8] * w[170] - t567 - in[13] * t584;
  const double t593 = w[567] = w[7] * w[172] + w[8] * w[171] - t568 - in[13] * t585;
  const double t594 = w[568] = w[7] * w[173] + w[8] * w[172] - t569 - in[13] * t586;
  const double t595 = w[569] = w[7] * w[174] + w[8] * w[173] - t570 - in[13] * t587;
  const double t596 = w[570] = w[7] * w[175] + w[8] * w[174] - t571 - in[13] * t588;
  const double t597 = w[571] = w[7] * w[176] + w[8] * w[175] - t572 - in[13] * t589;
  const double t598 = w[572] = w[7] * w[155] + w[8] * w[176] - t573 - in[13] * t590;
  const double t599 = w[573] = w[8] * w[155] - t574 - in[13] * t582;
  const double t600 = w[12] * w[200] + w[13] * w[199] - (w[14] * w[364] + w[15] * w[363] + in[1] * w[362]) + (w[18] * t561 + w[19] * t560) - w[20] * t593;
  const double t601 = w[12] * w[201] + w[13] * w[200] - (w[14] * w[365] + w[15] * w[364] + in[1] * w[363]) + (w[18] * t562 + w[19] * t561) - w[20] * t594;
  const double t602 = w[12] * w[202] + w[13] * w[201] - (w[14] * w[366] + w[15] * w[365] + in[1] * w[364]) + (w[18] * t563 + w[19] * t562) - w[20] * t595;
  const double t603 = w[12] * w[203] + w[13] * w[202] - (w[14] * w[367] + w[15] * w[366] + in[1] * w[365]) + (w[18] * t564 + w[19] * t563) - w[20] * t596;
  const double t604 = w[12] * w[204] + w[13] * w[203] - (w[14] * w[368] + w[15] * w[367] + in[1] * w[366]) + (w[18] * t565 + w[19] * t564) - w[20] * t597;
  const double t605 = w[574] = w[16] * w[355];
  const double t606 = w[575] = w[16] * w[356] + w[17] * w[355];
  const double t607 = w[576] = w[16] * w[357] + w[17] * w[356];
  const double t608 = w[577] = w[16] * w[358] + w[17] * w[357];
  const double t609 = w[578] = w[16] * w[359] + w[17] * w[358];
  const double t610 = w[579] = w[16] * w[360] + w[17] * w[359];
  const double t611 = w[580] = w[16] * w[361] + w[17] * w[360];
  const double t612 = w[581] = w[16] * w[347] + w[17] * w[361];
  const double t613 = w[582] = w[17] * w[347];
  const double t614 = w[583] = w[7] * w[191] - t605 - w[1] * t583;
  const double t615 = w[584] = w[7] * w[192] + w[8] * w[191] - t606 - w[1] * t584;
  const double t616 = w[585] = w[7] * w[193] + w[8] * w[192] - t607 - w[1] * t585;
  const double t617 = w[586] = w[7] * w[194] + w[8] * w[193] - t608 - w[1] * t586;
  const double t618 = w[587] = w[7] * w[195] + w[8] * w[194] - t609 - w[1] * t587;
  const double t619 = w[588] = w[7] * w[196] + w[8] * w[195] - t610 - w[1] * t588;
  const double t620 = w[589] = w[7] * w[197] + w[8] * w[196] - t611 - w[1] * t589;
  const double t621 = w[590] = w[7] * w[183] + w[8] * w[197] - t612 - w[1] * t590;
  const double t622 = w[591] = w[8] * w[183] - t613 - w[1] * t582;
  w[592] = w[12] * w[198] - w[14] * w[362] + w[18] * t559 - w[20] * t591 + w[21] * t614;
  const double t624 = w[593] = w[12] * w[199] + w[13] * w[198] - (w[14] * w[363] + w[15] * w[362]) + (w[18] * t560 + w[19] * t559) - w[20] * t592 + w[21] * t615;
  const double t625 = t600 + w[21] * t616;
  const double t626 = t601 + w[21] * t617;
  const double t627 = t602 + w[21] * t618;
  const double t628 = t603 + w[21] * t619;
  const double t629 = w[594] = t604 + w[21] * t620;
  w[595] = w[12] * w[205] + w[13] * w[204] - (w[14] * w[369] + w[15] * w[368] + in[1] * w[367]) + w[19] * t565 - w[20] * t598 + w[21] * t621;
  w[596] = w[13] * w[205] - (w[15] * w[369] + in[1] * w[368]) - w[20] * t599 + w[21] * t622;
  w[597] = w[3] * w[292] + w[4] * w[291] + in[0] * w[290] - (w[5] * t496 + w[6] * t495) + (w[7] * t625 + w[8] * t624);
  w[598] = w[3] * w[293] + w[4] * w[292] + in[0] * w[291] - (w[5] * t497 + w[6] * t496) + (w[7] * t626 + w[8] * t625);
  w[599] = w[3] * w[294] + w[4] * w[293] + in[0] * w[292] - (w[5] * t498 + w[6] * t497) + (w[7] * t627 + w[8] * t626);
  w[600] = w[3] * w[295] + w[4] * w[294] + in[0] * w[293] - (w[5] * t499 + w[6] * t498) + (w[7] * t628 + w[8] * t627);
  w[601] = w[3] * w[296] + w[4] * w[295] + in[0] * w[294] - (w[5] * t500 + w[6] * t499) + (w[7] * t629 + w[8] * t628);
}

[[gnu::noinline]] void tf_part3(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t637 = w[3] * w[297] + w[4] * w[296] + in[0] * w[295] - (w[5] * w[475] + w[6] * w[474]) + (w[7] * w[595] + w[8] * w[594]);
  const double t638 = w[3] * w[298] + w[4] * w[297] + in[0] * w[296] - (w[5] * w[476] + w[6] * w[475]) + (w[7] * w[596] + w[8] * w[595]);
  w[602] = w[3] * w[299] + w[4] * w[298] + in[0] * w[297] - (w[5] * w[477] + w[6] * w[476]) + (w[7] * w[478] + w[8] * w[596]);
  const double t640 = w[603] = -(in[1] * w[381]);
  const double t641 = w[604] = in[2] * w[512];
  const double t642 = w[605] = w[8] * w[219];
  const double t643 = w[606] = w[8] * w[220];
  const double t644 = w[607] = w[8] * w[221];
  const double t645 = w[608] = w[8] * w[222];
  const double t646 = w[609] = w[8] * w[223];
  const double t647 = w[610] = w[8] * w[224];
  const double t648 = w[611] = w[8] * w[225];
  const double t649 = w[612] = w[9] * w[219] - w[18] * w[388];
  const double t650 = w[613] = w[9] * w[220] + t642 - (w[18] * w[389] + w[19] * w[388]);
  const double t651 = w[614] = w[9] * w[221] + t643 - (w[18] * w[390] + w[19] * w[389]);
  const double t652 = w[615] = w[9] * w[222] + t644 - (w[18] * w[391] + w[19] * w[390]);
  const double t653 = w[616] = w[9] * w[223] + t645 - (w[18] * w[392] + w[19] * w[391]);
  const double t654 = w[617] = w[9] * w[224] + t646 - (w[18] * w[393] + w[19] * w[392]);
  const double t655 = w[618] = w[9] * w[225] + t647 - (w[18] * w[394] + w[19] * w[393]);
  const double t656 = w[619] = t648 - w[19] * w[394];
  const double t657 = w[620] = w[7] * w[233] - w[16] * w[402] + w[22] * w[506] - in[13] * t649;
  const double t658 = w[621] = w[7] * w[234] + w[8] * w[233] - (w[16] * w[403] + w[17] * w[402]) + (w[22] * w[507] + w[23] * w[506]) - in[13] * t650;
  const double t659 = w[622] = w[7] * w[235] + w[8] * w[234] - (w[16] * w[404] + w[17] * w[403]) + (w[22] * w[508] + w[23] * w[507] + in[2] * w[506]) - in[13] * t651;
  const double t660 = w[623] = w[7] * w[236] + w[8] * w[235] - (w[16] * w[405] + w[17] * w[404]) + (w[22] * w[509] + w[23] * w[508] + in[2] * w[507]) - in[13] * t652;
  const double t661 = w[624] = w[7] * w[237] + w[8] * w[236] - (w[16] * w[406] + w[17] * w[405]) + (w[22] * w[510] + w[23] * w[509] + in[2] * w[508]) - in[13] * t653;
  const double t662 = w[625] = w[7] * w[238] + w[8] * w[237] - (w[16] * w[407] + w[17] * w[406]) + (w[22] * w[511] + w[23] * w[510] + in[2] * w[509]) - in[13] * t654;
  const double t663 = w[626] = w[7] * w[239] + w[8] * w[238] - (w[16] * w[408] + w[17] * w[407]) + (w[22] * w[512] + w[23] * w[511] + in[2] * w[510]) - in[13] * t655;
  const double t664 = w[627] = w[8] * w[239] - w[17] * w[408] + (w[23] * w[512] + in[2] * w[511]) - in[13] * t656;
  const double t665 = w[12] * w[256] + w[13] * w[255] - (w[14] * w[431] + w[15] * w[430] + in[1] * w[429]) + (w[16] * w[535] + w[17] * w[534]) - w[20] * t659;
  const double t666 = w[12] * w[257] + w[13] * w[256] - (w[14] * w[432] + w[15] * w[431] + in[1] * w[430]) + (w[16] * w[536] + w[17] * w[535]) - w[20] * t660;
  const double t667 = w[12] * w[258] + w[13] * w[257] - (w[14] * w[433] + w[15] * w[432] + in[1] * w[431]) + (w[16] * w[537] + w[17] * w[536]) - w[20] * t661;
  const double t668 = w[12] * w[259] + w[13] * w[258] - (w[14] * w[434] + w[15] * w[433] + in[1] * w[432]) + (w[16] * w[538] + w[17] * w[537]) - w[20] * t662;
  const double t669 = w[12] * w[260] + w[13] * w[259] - (w[14] * w[435] + w[15] * w[434] + in[1] * w[433]) + (w[16] * w[539] + w[17] * w[538]) - w[20] * t663;
  const double t670 = w[628] = in[2] * w[532];
  const double t671 = w[629] = w[7] * w[247] - w[16] * w[422] + w[22] * w[526] - w[1] * t649;
  const double t672 = w[630] = w[7] * w[248] + w[8] * w[247] - (w[16] * w[423] + w[17] * w[422]) + (w[22] * w[527] + w[23] * w[526]) - w[1] * t650;
  const double t673 = w[631] = w[7] * w[249] + w[8] * w[248] - (w[16] * w[424] + w[17] * w[423]) + (w[22] * w[528] + w[23] * w[527] + in[2] * w[526]) - w[1] * t651;
  const double t674 = w[632] = w[7] * w[250] + w[8] * w[249] - (w[16] * w[425] + w[17] * w[424]) + (w[22] * w[529] + w[23] * w[528] + in[2] * w[527]) - w[1] * t652;
  const double t675 = w[633] = w[7] * w[251] + w[8] * w[250] - (w[16] * w[426] + w[17] * w[425]) + (w[22] * w[530] + w[23] * w[529] + in[2] * w[528]) - w[1] * t653;
  const double t676 = w[634] = w[7] * w[252] + w[8] * w[251] - (w[16] * w[427] + w[17] * w[426]) + (w[22] * w[531] + w[23] * w[530] + in[2] * w[529]) - w[1] * t654;
  const double t677 = w[635] = w[7] * w[253] + w[8] * w[252] - (w[16] * w[428] + w[17] * w[427]) + (w[22] * w[532] + w[23] * w[531] + in[2] * w[530]) - w[1] * t655;
  const double t678 = w[636] = w[8] * w[253] - w[17] * w[428] + (w[23] * w[532] + in[2] * w[531]) - w[1] * t656;
  const double t679 = w[12] * w[254] - w[14] * w[429] + w[16] * w[533] - w[20] * t657 + w[21] * t671;
  const double t680 = w[12] * w[255] + w[13] * w[254] - (w[14] * w[430] + w[15] * w[429]) + (w[16] * w[534] + w[17] * w[533]) - w[20] * t658 + w[21] * t672;
  const double t681 = t665 + w[21] * t673;
  const double t682 = t666 + w[21] * t674;
  const double t683 = t667 + w[21] * t675;
  const double t684 = t668 + w[21] * t676;
  const double t685 = t669 + w[21] * t677;
  const double t686 = w[12] * w[218] + w[13] * w[260] - (w[14] * w[381] + w[15] * w[435] + in[1] * w[434]) + w[17] * w[539] - w[20] * t664 + w[21] * t678;
  const double t687 = w[637] = w[13] * w[218] - (w[15] * w[381] + in[1] * w[435]) - w[20] * t641 + w[21] * t670;
  const double t688 = w[3] * w[291] + w[4] * w[290] - (w[5] * w[473] + w[6] * w[472]) + (w[7] * w[593] + w[8] * w[592]) - (w[9] * t680 + w[8] * t679);
  const double t689 = w[3] * w[140] + w[4] * w[299] + in[0] * w[298] - w[6] * w[477] + w[8] * w[478] - w[8] * t640;
  const double t690 = w[12] * w[273] + w[13] * w[272] - (w[14] * w[455] + w[15] * w[454] + in[1] * w[453]) + (w[16] * w[567] + w[17] * w[566]);
  const double t691 = w[12] * w[274] + w[13] * w[273] - (w[14] * w[456] + w[15] * w[455] + in[1] * w[454]) + (w[16] * w[568] + w[17] * w[567]);
  const double t692 = w[12] * w[275] + w[13] * w[274] - (w[14] * w[457] + w[15] * w[456] + in[1] * w[455]) + (w[16] * w[569] + w[17] * w[568]);
  const double t693 = w[12] * w[276] + w[13] * w[275] - (w[14] * w[458] + w[15] * w[457] + in[1] * w[456]) + (w[16] * w[570] + w[17] * w[569]);
  const double t694 = w[12] * w[277] + w[13] * w[276] - (w[14] * w[459] + w[15] * w[458] + in[1] * w[457]) + (w[16] * w[571] + w[17] * w[570]);
  const double t695 = w[12] * w[278] + w[13] * w[277] - (w[14] * w[460] + w[15] * w[459] + in[1] * w[458]) + (w[16] * w[572] + w[17] * w[571]);
  const double t696 = w[12] * w[279] + w[13] * w[278] - (w[14] * w[461] + w[15] * w[460] + in[1] * w[459]) + (w[16] * w[573] + w[17] * w[572]);
  const double t697 = w[12] * w[272] + w[13] * w[271] - (w[14] * w[454] + w[15] * w[453]) + (w[16] * w[566] + w[17] * w[565]) - (w[18] * t658 + w[19] * t657);
  const double t698 = w[638] = in[2] * w[556];
  const double t699 = w[639] = w[7] * w[263] - w[16] * w[445] + w[22] * w[557];
  const double t700 = w[640] = w[7] * w[264] + w[8] * w[263] - (w[16] * w[446] + w[17] * w[445]) + (w[22] * w[558] + w[23] * w[557]);
  const double t701 = w[641] = w[7] * w[265] + w[8] * w[264] - (w[16] * w[447] + w[17] * w[446]) + (w[22] * w[559] + w[23] * w[558] + in[2] * w[557]);
  const double t702 = w[642] = w[7] * w[266] + w[8] * w[265] - (w[16] * w[448] + w[17] * w[447]) + (w[22] * w[560] + w[23] * w[559] + in[2] * w[558]);
  const double t703 = w[643] = w[7] * w[267] + w[8] * w[266] - (w[16] * w[449] + w[17] * w[448]) + (w[22] * w[561] + w[23] * w[560] + in[2] * w[559]);
  const double t704 = w[644] = w[7] * w[268] + w[8] * w[267] - (w[16] * w[450] + w[17] * w[449]) + (w[22] * w[562] + w[23] * w[561] + in[2] * w[560]);
  const double t705 = w[645] = w[7] * w[269] + w[8] * w[268] - (w[16] * w[451] + w[17] * w[450]) + (w[22] * w[563] + w[23] * w[562] + in[2] * w[561]);
  const double t706 = w[646] = w[7] * w[270] + w[8] * w[269] - (w[16] * w[452] + w[17] * w[451]) + (w[22] * w[564] + w[23] * w[563] + in[2] * w[562]);
  const double t707 = w[647] = w[7] * w[262] + w[8] * w[270] - (w[16] * w[444] + w[17] * w[452]) + (w[22] * w[556] + w[23] * w[564] + in[2] * w[563]);
  const double t708 = w[648] = w[8] * w[262] - w[17] * w[444] + (w[23] * w[556] + in[2] * w[564]);
  const double t709 = w[10] * (w[12] * w[271] - w[14] * w[453] + w[16] * w[565] - w[18] * t657 + w[21] * t699);
  w[649] = w[10] * (w[12] * w[261] + w[13] * w[279] - (w[14] * w[436] + w[15] * w[461] + in[1] * w[460]) + w[17] * w[573] - w[19] * t641 + w[21] * t708);
  const double t711 = w[597] - (w[9] * t681 + w[8] * t680) + w[10] * (t690 - (w[18] * t659 + w[19] * t658) + w[21] * t701);
  const double t712 = w[598] - (w[9] * t682 + w[8] * t681) + w[10] * (t691 - (w[18] * t660 + w[19] * t659) + w[21] * t702);
  const double t713 = w[599] - (w[9] * t683 + w[8] * t682) + w[10] * (t692 - (w[18] * t661 + w[19] * t660) + w[21] * t703);
  const double t714 = w[600] - (w[9] * t684 + w[8] * t683) + w[10] * (t693 - (w[18] * t662 + w[19] * t661) + w[21] * t704);
  const double t715 = w[601] - (w[9] * t685 + w[8] * t684) + w[10] * (t694 - (w[18] * t663 + w[19] * t662) + w[21] * t705);
  const double t716 = t637 - (w[9] * t686 + w[8] * t685) + w[10] * (t695 - (w[18] * t664 + w[19] * t663) + w[21] * t706);
  w[650] = t638 - (w[9] * t687 + w[8] * t686) + w[10] * (t696 - (w[18] * t641 + w[19] * t664) + w[21] * t707);
  w[651] = t689 + w[10] * (w[13] * w[261] - (w[15] * w[436] + in[1] * w[461]) + w[21] * t698);
  const double t719 = w[12] * w[283] + w[13] * w[282] - (w[14] * w[465] + w[15] * w[464] + in[1] * w[463]) + (w[16] * w[585] + w[17] * w[584]);
  const double t720 = w[12] * w[284] + w[13] * w[283] - (w[14] * w[466] + w[15] * w[465] + in[1] * w[464]) + (w[16] * w[586] + w[17] * w[585]);
  const double t721 = w[12] * w[285] + w[13] * w[284] - (w[14] * w[467] + w[15] * w[466] + in[1] * w[465]) + (w[16] * w[587] + w[17] * w[586]);
  const double t722 = w[12] * w[286] + w[13] * w[285] - (w[14] * w[468] + w[15] * w[467] + in[1] * w[466]) + (w[16] * w[588] + w[17] * w[587]);
  const double t723 = w[12] * w[287] + w[13] * w[286] - (w[14] * w[469] + w[15] * w[468] + in[1] * w[467]) + (w[16] * w[589] + w[17] * w[588]);
  const double t724 = w[12] * w[288] + w[13] * w[287] - (w[14] * w[470] + w[15] * w[469] + in[1] * w[468]) + (w[16] * w[590] + w[17] * w[589]);
  w[652] = w[12] * w[289] + w[13] * w[288] - (w[14] * w[471] + w[15] * w[470] + in[1] * w[469]) + (w[16] * w[591] + w[17] * w[590]);
  const double t726 = w[12] * w[282] + w[13] * w[281] - (w[14] * w[464] + w[15] * w[463]) + (w[16] * w[584] + w[17] * w[583]) - (w[18] * t672 + w[19] * t671);
  const double t727 = w[11] * (w[12] * w[281] - w[14] * w[463] + w[16] * w[583] - w[18] * t671 + w[20] * t699);
  w[653] = w[11] * (w[12] * w[280] + w[13] * w[289] - (w[14] * w[462] + w[15] * w[471] + in[1] * w[470]) + w[17] * w[591] - w[19] * t670 + w[20] * t708);
  w[654] = w[3] * w[290] - w[5] * w[472] + w[7] * w[592] - w[9] * t679 + t709 - t727;
  w[655] = t688 + w[10] * (t697 + w[21] * t700) - w[11] * (t726 + w[20] * t700);
  w[656] = t711 - w[11] * (t719 - (w[18] * t673 + w[19] * t672) + w[20] * t701);
  w[657] = t712 - w[11] * (t720 - (w[18] * t674 + w[19] * t673) + w[20] * t702);
  w[658] = t713 - w[11] * (t721 - (w[18] * t675 + w[19] * t674) + w[20] * t703);
  w[659] = t714 - w[11] * (t722 - (w[18] * t676 + w[19] * t675) + w[20] * t704);
  w[660] = t715 - w[11] * (t723 - (w[18] * t677 + w[19] * t676) + w[20] * t705);
  w[661] = t716 - w[11] * (t724 - (w[18] * t678 + w[19] * t677) + w[20] * t706);
}

[[gnu::noinline]] void tf_part4(const double* in, double* out, double* w) noexcept {
  (void)out;
  w[662] = w[650] - w[11] * (w[652] - (w[18] * w[628] + w[19] * w[636]) + w[20] * w[647]);
  w[663] = w[602] - (w[9] * w[603] + w[8] * w[637]) + w[649] - w[653];
  w[664] = w[651] - w[11] * (w[13] * w[280] - (w[15] * w[462] + in[1] * w[471]) + w[20] * w[638]);
  w[665] = w[4] * w[140] + in[0] * w[299] + w[10] * -(in[1] * w[436]) - w[11] * -(in[1] * w[462]);
  const double t741 = w[666] = w[141] - w[18] * w[206] + w[20] * w[104] - w[21] * w[125];
  const double t742 = w[667] = w[142] - (w[18] * w[207] + w[19] * w[206]) + w[20] * w[105] - w[21] * w[126];
  const double t743 = w[668] = w[143] - (w[18] * w[208] + w[19] * w[207]) + w[20] * w[106] - w[21] * w[127];
  const double t744 = w[669] = w[144] - (w[18] * w[209] + w[19] * w[208]) + w[20] * w[107] - w[21] * w[128];
  const double t745 = w[670] = w[145] - (w[18] * w[210] + w[19] * w[209]) + w[20] * w[108] - w[21] * w[129];
  const double t746 = w[671] = w[146] - (w[18] * w[211] + w[19] * w[210]) + w[20] * w[109] - w[21] * w[130];
  const double t747 = w[672] = w[147] - w[19] * w[211] + w[20] * w[110] - w[21] * w[131];
  const double t748 = w[673] = w[148] + w[20] * w[89] - w[21] * w[117];
  const double t749 = w[674] = in[1] * w[63];
  const double t750 = w[675] = w[14] * w[76] - w[18] * w[212] + w[20] * w[170] - w[21] * w[191];
  const double t751 = w[676] = w[14] * w[77] + w[15] * w[76] - (w[18] * w[213] + w[19] * w[212]) + w[20] * w[171] - w[21] * w[192];
  const double t752 = w[677] = w[14] * w[78] + w[15] * w[77] + in[1] * w[76] - (w[18] * w[214] + w[19] * w[213]) + w[20] * w[172] - w[21] * w[193];
  const double t753 = w[678] = w[14] * w[79] + w[15] * w[78] + in[1] * w[77] - (w[18] * w[215] + w[19] * w[214]) + w[20] * w[173] - w[21] * w[194];
  const double t754 = w[679] = w[14] * w[80] + w[15] * w[79] + in[1] * w[78] - (w[18] * w[216] + w[19] * w[215]) + w[20] * w[174] - w[21] * w[195];
  const double t755 = w[680] = w[14] * w[81] + w[15] * w[80] + in[1] * w[79] - (w[18] * w[217] + w[19] * w[216]) + w[20] * w[175] - w[21] * w[196];
  const double t756 = w[681] = w[14] * w[63] + w[15] * w[81] + in[1] * w[80] - w[19] * w[217] + w[20] * w[176] - w[21] * w[197];
  const double t757 = w[682] = w[15] * w[63] + in[1] * w[81] + w[20] * w[155] - w[21] * w[183];
  const double t758 = w[683] = in[1] * w[211];
  const double t759 = w[684] = w[14] * w[206] - w[16] * w[212] + w[20] * w[233] - w[21] * w[247];
  const double t760 = w[685] = w[14] * w[207] + w[15] * w[206] - (w[16] * w[213] + w[17] * w[212]) + w[20] * w[234] - w[21] * w[248];
  const double t761 = w[686] = w[14] * w[208] + w[15] * w[207] + in[1] * w[206] - (w[16] * w[214] + w[17] * w[213]) + w[20] * w[235] - w[21] * w[249];
  const double t762 = w[687] = w[14] * w[209] + w[15] * w[208] + in[1] * w[207] - (w[16] * w[215] + w[17] * w[214]) + w[20] * w[236] - w[21] * w[250];
  const double t763 = w[688] = w[14] * w[210] + w[15] * w[209] + in[1] * w[208] - (w[16] * w[216] + w[17] * w[215]) + w[20] * w[237] - w[21] * w[251];
  const double t764 = w[689] = w[14] * w[211] + w[15] * w[210] + in[1] * w[209] - (w[16] * w[217] + w[17] * w[216]) + w[20] * w[238] - w[21] * w[252];
  const double t765 = w[690] = w[15] * w[211] + in[1] * w[210] - w[17] * w[217] + w[20] * w[239] - w[21] * w[253];
  const double t766 = w[691] = in[1] * w[89];
  const double t767 = w[692] = w[14] * w[104] - w[16] * w[170] + w[18] * w[233] - w[21] * w[263];
  const double t768 = w[693] = w[14] * w[105] + w[15] * w[104] - (w[16] * w[171] + w[17] * w[170]) + (w[18] * w[234] + w[19] * w[233]) - w[21] * w[264];
  const double t769 = w[694] = w[14] * w[106] + w[15] * w[105] + in[1] * w[104] - (w[16] * w[172] + w[17] * w[171]) + (w[18] * w[235] + w[19] * w[234]) - w[21] * w[265];
  const double t770 = w[695] = w[14] * w[107] + w[15] * w[106] + in[1] * w[105] - (w[16] * w[173] + w[17] * w[172]) + (w[18] * w[236] + w[19] * w[235]) - w[21] * w[266];
  const double t771 = w[696] = w[14] * w[108] + w[15] * w[107] + in[1] * w[106] - (w[16] * w[174] + w[17] * w[173]) + (w[18] * w[237] + w[19] * w[236]) - w[21] * w[267];
  const double t772 = w[697] = w[14] * w[109] + w[15] * w[108] + in[1] * w[107] - (w[16] * w[175] + w[17] * w[174]) + (w[18] * w[238] + w[19] * w[237]) - w[21] * w[268];
  const double t773 = w[698] = w[14] * w[110] + w[15] * w[109] + in[1] * w[108] - (w[16] * w[176] + w[17] * w[175]) + (w[18] * w[239] + w[19] * w[238]) - w[21] * w[269];
  const double t774 = w[699] = w[14] * w[89] + w[15] * w[110] + in[1] * w[109] - (w[16] * w[155] + w[17] * w[176]) + w[19] * w[239] - w[21] * w[270];
  const double t775 = w[700] = w[15] * w[89] + in[1] * w[110] - w[17] * w[155] - w[21] * w[262];
  const double t776 = w[701] = in[1] * w[117];
  const double t777 = w[702] = w[14] * w[125] - w[16] * w[191] + w[18] * w[247] - w[20] * w[263];
  const double t778 = w[703] = w[14] * w[126] + w[15] * w[125] - (w[16] * w[192] + w[17] * w[191]) + (w[18] * w[248] + w[19] * w[247]) - w[20] * w[264];
  const double t779 = w[704] = w[14] * w[127] + w[15] * w[126] + in[1] * w[125] - (w[16] * w[193] + w[17] * w[192]) + (w[18] * w[249] + w[19] * w[248]) - w[20] * w[265];
  const double t780 = w[705] = w[14] * w[128] + w[15] * w[127] + in[1] * w[126] - (w[16] * w[194] + w[17] * w[193]) + (w[18] * w[250] + w[19] * w[249]) - w[20] * w[266];
  const double t781 = w[706] = w[14] * w[129] + w[15] * w[128] + in[1] * w[127] - (w[16] * w[195] + w[17] * w[194]) + (w[18] * w[251] + w[19] * w[250]) - w[20] * w[267];
  const double t782 = w[707] = w[14] * w[130] + w[15] * w[129] + in[1] * w[128] - (w[16] * w[196] + w[17] * w[195]) + (w[18] * w[252] + w[19] * w[251]) - w[20] * w[268];
  const double t783 = w[708] = w[14] * w[131] + w[15] * w[130] + in[1] * w[129] - (w[16] * w[197] + w[17] * w[196]) + (w[18] * w[253] + w[19] * w[252]) - w[20] * w[269];
  const double t784 = w[709] = w[14] * w[117] + w[15] * w[131] + in[1] * w[130] - (w[16] * w[183] + w[17] * w[197]) + w[19] * w[253] - w[20] * w[270];
  const double t785 = w[710] = w[15] * w[117] + in[1] * w[131] - w[17] * w[183] - w[20] * w[262];
  const double t786 = w[5] * t741 - w[7] * t750 + w[9] * t759 - w[10] * t767 + w[11] * t777;
  const double t787 = w[5] * t742 + w[6] * t741 - (w[7] * t751 + w[8] * t750) + (w[9] * t760 + w[8] * t759) - w[10] * t768 + w[11] * t778;
  const double t788 = w[5] * t743 + w[6] * t742 - (w[7] * t752 + w[8] * t751) + (w[9] * t761 + w[8] * t760) - w[10] * t769 + w[11] * t779;
  const double t789 = w[5] * t744 + w[6] * t743 - (w[7] * t753 + w[8] * t752) + (w[9] * t762 + w[8] * t761) - w[10] * t770 + w[11] * t780;
  const double t790 = w[5] * t745 + w[6] * t744 - (w[7] * t754 + w[8] * t753) + (w[9] * t763 + w[8] * t762) - w[10] * t771 + w[11] * t781;
  const double t791 = w[5] * t746 + w[6] * t745 - (w[7] * t755 + w[8] * t754) + (w[9] * t764 + w[8] * t763) - w[10] * t772 + w[11] * t782;
  const double t792 = w[5] * t747 + w[6] * t746 - (w[7] * t756 + w[8] * t755) + (w[9] * t765 + w[8] * t764) - w[10] * t773 + w[11] * t783;
  const double t793 = w[5] * t748 + w[6] * t747 - (w[7] * t757 + w[8] * t756) + (w[9] * t758 + w[8] * t765) - w[10] * t774 + w[11] * t784;
  const double t794 = w[6] * t748 - (w[7] * t749 + w[8] * t757) + w[8] * t758 - w[10] * t775 + w[11] * t785;
  const double t795 = -(w[8] * t749) - w[10] * t766 + w[11] * t776;
  w[711] = in[8] * t786;
  w[712] = in[8] * t787 + in[10] * t786;
  w[713] = in[8] * t788 + in[10] * t787;
  w[714] = in[8] * t789 + in[10] * t788;
  w[715] = in[8] * t790 + in[10] * t789;
  w[716] = in[8] * t791 + in[10] * t790;
  w[717] = in[8] * t792 + in[10] * t791;
  w[718] = in[8] * t793 + in[10] * t792;
  w[719] = in[8] * t794 + in[10] * t793;
  w[720] = in[8] * t795 + in[10] * t794;
  w[721] = in[10] * t795;
  const double t807 = w[722] = -(w[1] * w[64]) + in[13] * w[70];
  const double t808 = w[723] = -(w[1] * w[65]) + in[13] * w[71];
  const double t809 = w[724] = -(w[1] * w[66]) + in[13] * w[72];
  const double t810 = w[725] = -(w[1] * w[67]) + in[13] * w[73];
  const double t811 = w[726] = -(w[1] * w[68]) + in[13] * w[74];
  const double t812 = w[727] = -(w[1] * w[69]) + in[13] * w[75];
  const double t813 = w[728] = in[2] * w[62];
  const double t814 = w[729] = w[22] * w[58] - w[1] * w[83] + in[13] * w[111];
  const double t815 = w[730] = w[22] * w[59] + w[23] * w[58] - w[1] * w[84] + in[13] * w[112];
  const double t816 = w[731] = w[22] * w[60] + w[23] * w[59] + in[2] * w[58] - w[1] * w[85] + in[13] * w[113];
  const double t817 = w[732] = w[22] * w[61] + w[23] * w[60] + in[2] * w[59] - w[1] * w[86] + in[13] * w[114];
  const double t818 = w[733] = w[22] * w[62] + w[23] * w[61] + in[2] * w[60] - w[1] * w[87] + in[13] * w[115];
  const double t819 = w[734] = w[23] * w[62] + in[2] * w[61] - w[1] * w[88] + in[13] * w[116];
  const double t820 = w[735] = in[2] * w[69];
  const double t821 = w[736] = w[22] * w[64] + w[118];
  const double t822 = w[737] = w[22] * w[65] + w[23] * w[64] + w[119];
  const double t823 = w[738] = w[22] * w[66] + w[23] * w[65] + in[2] * w[64] + w[120];
  const double t824 = w[739] = w[22] * w[67] + w[23] * w[66] + in[2] * w[65] + w[121];
  const double t825 = w[740] = w[22] * w[68] + w[23] * w[67] + in[2] * w[66] + w[122];
  const double t826 = w[741] = w[22] * w[69] + w[23] * w[68] + in[2] * w[67] + w[123];
  const double t827 = w[742] = w[23] * w[69] + in[2] * w[68] + w[124];
  const double t828 = w[743] = in[2] * w[75];
  const double t829 = w[744] = w[22] * w[70] + w[97];
  const double t830 = w[745] = w[22] * w[71] + w[23] * w[70] + w[98];
  const double t831 = w[746] = w[22] * w[72] + w[23] * w[71] + in[2] * w[70] + w[99];
  const double t832 = w[747] = w[22] * w[73] + w[23] * w[72] + in[2] * w[71] + w[100];
  const double t833 = w[748] = w[22] * w[74] + w[23] * w[73] + in[2] * w[72] + w[101];
  const double t834 = w[749] = w[22] * w[75] + w[23] * w[74] + in[2] * w[73] + w[102];
  const double t835 = w[750] = w[23] * w[75] + in[2] * w[74] + w[103];
  w[751] = w[16] * t807 - w[18] * t814 + w[20] * t821 - w[21] * t829;
  w[752] = w[16] * t808 + w[17] * t807 - (w[18] * t815 + w[19] * t814) + w[20] * t822 - w[21] * t830;
  w[753] = w[16] * t809 + w[17] * t808 - (w[18] * t816 + w[19] * t815) + w[20] * t823 - w[21] * t831;
  w[754] = w[16] * t810 + w[17] * t809 - (w[18] * t817 + w[19] * t816) + w[20] * t824 - w[21] * t832;
  w[755] = w[16] * t811 + w[17] * t810 - (w[18] * t818 + w[19] * t817) + w[20] * t825 - w[21] * t833;
  w[756] = w[16] * t812 + w[17] * t811 - (w[18] * t819 + w[19] * t818) + w[20] * t826 - w[21] * t834;
  w[757] = w[17] * t812 - (w[18] * t813 + w[19] * t819) + w[20] * t827 - w[21] * t835;
  w[758] = -(w[19] * t813) + w[20] * t820 - w[21] * t828;
  w[759] = in[1] * t812;
  const double t845 = w[760] = w[16] * w[58] - w[1] * w[149] + in[13] * w[177];
  const double t846 = w[761] = w[16] * w[59] + w[17] * w[58] - w[1] * w[150] + in[13] * w[178];
  const double t847 = w[762] = w[16] * w[60] + w[17] * w[59] - w[1] * w[151] + in[13] * w[179];
  const double t848 = w[763] = w[16] * w[61] + w[17] * w[60] - w[1] * w[152] + in[13] * w[180];
  w[764] = w[16] * w[62] + w[17] * w[61] - w[1] * w[153] + in[13] * w[181];
  w[765] = w[17] * w[62] - w[1] * w[154] + in[13] * w[182];
  const double t851 = w[766] = w[16] * w[64] + w[184];
  const double t852 = w[767] = w[16] * w[65] + w[17] * w[64] + w[185];
  const double t853 = w[768] = w[16] * w[66] + w[17] * w[65] + w[186];
  const double t854 = w[769] = w[16] * w[67] + w[17] * w[66] + w[187];
  w[770] = w[16] * w[68] + w[17] * w[67] + w[188];
  w[771] = w[16] * w[69] + w[17] * w[68] + w[189];
  w[772] = w[17] * w[69] + w[190];
  const double t858 = w[773] = w[16] * w[70] + w[163];
  const double t859 = w[774] = w[16] * w[71] + w[17] * w[70] + w[164];
  const double t860 = w[775] = w[16] * w[72] + w[17] * w[71] + w[165];
  const double t861 = w[776] = w[16] * w[73] + w[17] * w[72] + w[166];
  w[777] = w[16] * w[74] + w[17] * w[73] + w[167];
  w[778] = w[16] * w[75] + w[17] * w[74] + w[168];
  w[779] = w[17] * w[75] + w[169];
  w[780] = w[14] * t807 - w[18] * t845 + w[20] * t851 - w[21] * t858;
  w[781] = w[14] * t808 + w[15] * t807 - (w[18] * t846 + w[19] * t845) + w[20] * t852 - w[21] * t859;
  w[782] = w[14] * t809 + w[15] * t808 + in[1] * t807 - (w[18] * t847 + w[19] * t846) + w[20] * t853 - w[21] * t860;
  w[783] = w[14] * t810 + w[15] * t809 + in[1] * t808 - (w[18] * t848 + w[19] * t847) + w[20] * t854 - w[21] * t861;
}

[[gnu::noinline]] void tf_part5(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t869 = w[784] = w[14] * w[726] + w[15] * w[725] + in[1] * w[724] - (w[18] * w[764] + w[19] * w[763]) + w[20] * w[770] - w[21] * w[777];
  const double t870 = w[785] = w[14] * w[727] + w[15] * w[726] + in[1] * w[725] - (w[18] * w[765] + w[19] * w[764]) + w[20] * w[771] - w[21] * w[778];
  const double t871 = w[786] = w[15] * w[727] + in[1] * w[726] - w[19] * w[765] + w[20] * w[772] - w[21] * w[779];
  const double t872 = w[787] = in[1] * w[728];
  const double t873 = w[788] = -(in[2] * w[154]);
  const double t874 = w[789] = w[16] * w[83] - w[22] * w[149] + w[240];
  const double t875 = w[790] = w[16] * w[84] + w[17] * w[83] - (w[22] * w[150] + w[23] * w[149]) + w[241];
  const double t876 = w[791] = w[16] * w[85] + w[17] * w[84] - (w[22] * w[151] + w[23] * w[150] + in[2] * w[149]) + w[242];
  const double t877 = w[792] = w[16] * w[86] + w[17] * w[85] - (w[22] * w[152] + w[23] * w[151] + in[2] * w[150]) + w[243];
  const double t878 = w[793] = w[16] * w[87] + w[17] * w[86] - (w[22] * w[153] + w[23] * w[152] + in[2] * w[151]) + w[244];
  const double t879 = w[794] = w[16] * w[88] + w[17] * w[87] - (w[22] * w[154] + w[23] * w[153] + in[2] * w[152]) + w[245];
  const double t880 = w[795] = w[17] * w[88] - (w[23] * w[154] + in[2] * w[153]) + w[246];
  const double t881 = w[796] = -(in[2] * w[182]);
  const double t882 = w[797] = w[16] * w[111] - w[22] * w[177] + w[226];
  const double t883 = w[798] = w[16] * w[112] + w[17] * w[111] - (w[22] * w[178] + w[23] * w[177]) + w[227];
  const double t884 = w[799] = w[16] * w[113] + w[17] * w[112] - (w[22] * w[179] + w[23] * w[178] + in[2] * w[177]) + w[228];
  const double t885 = w[800] = w[16] * w[114] + w[17] * w[113] - (w[22] * w[180] + w[23] * w[179] + in[2] * w[178]) + w[229];
  const double t886 = w[801] = w[16] * w[115] + w[17] * w[114] - (w[22] * w[181] + w[23] * w[180] + in[2] * w[179]) + w[230];
  const double t887 = w[802] = w[16] * w[116] + w[17] * w[115] - (w[22] * w[182] + w[23] * w[181] + in[2] * w[180]) + w[231];
  const double t888 = w[803] = w[17] * w[116] - (w[23] * w[182] + in[2] * w[181]) + w[232];
  const double t889 = w[804] = w[14] * w[729] - w[16] * w[760] + w[20] * t874 - w[21] * t882;
  const double t890 = w[805] = w[14] * w[730] + w[15] * w[729] - (w[16] * w[761] + w[17] * w[760]) + w[20] * t875 - w[21] * t883;
  const double t891 = w[806] = w[14] * w[731] + w[15] * w[730] + in[1] * w[729] - (w[16] * w[762] + w[17] * w[761]) + w[20] * t876 - w[21] * t884;
  const double t892 = w[807] = w[14] * w[732] + w[15] * w[731] + in[1] * w[730] - (w[16] * w[763] + w[17] * w[762]) + w[20] * t877 - w[21] * t885;
  const double t893 = w[808] = w[14] * w[733] + w[15] * w[732] + in[1] * w[731] - (w[16] * w[764] + w[17] * w[763]) + w[20] * t878 - w[21] * t886;
  const double t894 = w[809] = w[14] * w[734] + w[15] * w[733] + in[1] * w[732] - (w[16] * w[765] + w[17] * w[764]) + w[20] * t879 - w[21] * t887;
  const double t895 = w[810] = w[14] * w[728] + w[15] * w[734] + in[1] * w[733] - w[17] * w[765] + w[20] * t880 - w[21] * t888;
  const double t896 = w[811] = w[15] * w[728] + in[1] * w[734] + w[20] * t873 - w[21] * t881;
  const double t897 = w[812] = in[1] * w[735];
  const double t898 = w[813] = w[16] * w[90] - w[22] * w[156];
  const double t899 = w[814] = w[16] * w[91] + w[17] * w[90] - (w[22] * w[157] + w[23] * w[156]);
  const double t900 = w[815] = w[16] * w[92] + w[17] * w[91] - (w[22] * w[158] + w[23] * w[157] + in[2] * w[156]);
  const double t901 = w[816] = w[16] * w[93] + w[17] * w[92] - (w[22] * w[159] + w[23] * w[158] + in[2] * w[157]);
  const double t902 = w[817] = w[16] * w[94] + w[17] * w[93] - (w[22] * w[160] + w[23] * w[159] + in[2] * w[158]);
  const double t903 = w[818] = w[16] * w[95] + w[17] * w[94] - (w[22] * w[161] + w[23] * w[160] + in[2] * w[159]);
  const double t904 = w[819] = w[16] * w[96] + w[17] * w[95] - (w[22] * w[162] + w[23] * w[161] + in[2] * w[160]);
  const double t905 = w[820] = w[17] * w[96] - (w[23] * w[162] + in[2] * w[161]);
  const double t906 = w[821] = -(in[2] * w[162]);
  const double t907 = w[822] = w[14] * w[736] - w[16] * w[766] + w[18] * t874 - w[21] * t898;
  const double t908 = w[823] = w[14] * w[737] + w[15] * w[736] - (w[16] * w[767] + w[17] * w[766]) + (w[18] * t875 + w[19] * t874) - w[21] * t899;
  const double t909 = w[824] = w[14] * w[738] + w[15] * w[737] + in[1] * w[736] - (w[16] * w[768] + w[17] * w[767]) + (w[18] * t876 + w[19] * t875) - w[21] * t900;
  const double t910 = w[825] = w[14] * w[739] + w[15] * w[738] + in[1] * w[737] - (w[16] * w[769] + w[17] * w[768]) + (w[18] * t877 + w[19] * t876) - w[21] * t901;
  const double t911 = w[826] = w[14] * w[740] + w[15] * w[739] + in[1] * w[738] - (w[16] * w[770] + w[17] * w[769]) + (w[18] * t878 + w[19] * t877) - w[21] * t902;
  const double t912 = w[827] = w[14] * w[741] + w[15] * w[740] + in[1] * w[739] - (w[16] * w[771] + w[17] * w[770]) + (w[18] * t879 + w[19] * t878) - w[21] * t903;
  const double t913 = w[828] = w[14] * w[742] + w[15] * w[741] + in[1] * w[740] - (w[16] * w[772] + w[17] * w[771]) + (w[18] * t880 + w[19] * t879) - w[21] * t904;
  const double t914 = w[829] = w[14] * w[735] + w[15] * w[742] + in[1] * w[741] - w[17] * w[772] + (w[18] * t873 + w[19] * t880) - w[21] * t905;
  const double t915 = w[830] = w[15] * w[735] + in[1] * w[742] + w[19] * t873 - w[21] * t906;
  const double t916 = w[831] = in[1] * w[743];
  const double t917 = w[832] = w[14] * w[744] - w[16] * w[773] + w[18] * t882 - w[20] * t898;
  const double t918 = w[833] = w[14] * w[745] + w[15] * w[744] - (w[16] * w[774] + w[17] * w[773]) + (w[18] * t883 + w[19] * t882) - w[20] * t899;
  const double t919 = w[834] = w[14] * w[746] + w[15] * w[745] + in[1] * w[744] - (w[16] * w[775] + w[17] * w[774]) + (w[18] * t884 + w[19] * t883) - w[20] * t900;
  const double t920 = w[835] = w[14] * w[747] + w[15] * w[746] + in[1] * w[745] - (w[16] * w[776] + w[17] * w[775]) + (w[18] * t885 + w[19] * t884) - w[20] * t901;
  const double t921 = w[836] = w[14] * w[748] + w[15] * w[747] + in[1] * w[746] - (w[16] * w[777] + w[17] * w[776]) + (w[18] * t886 + w[19] * t885) - w[20] * t902;
  const double t922 = w[837] = w[14] * w[749] + w[15] * w[748] + in[1] * w[747] - (w[16] * w[778] + w[17] * w[777]) + (w[18] * t887 + w[19] * t886) - w[20] * t903;
  const double t923 = w[838] = w[14] * w[750] + w[15] * w[749] + in[1] * w[748] - (w[16] * w[779] + w[17] * w[778]) + (w[18] * t888 + w[19] * t887) - w[20] * t904;
  const double t924 = w[839] = w[14] * w[743] + w[15] * w[750] + in[1] * w[749] - w[17] * w[779] + (w[18] * t881 + w[19] * t888) - w[20] * t905;
  const double t925 = w[840] = w[15] * w[743] + in[1] * w[750] + w[19] * t881 - w[20] * t906;
  const double t926 = -(w[5] * w[751] - w[7] * w[780] + w[9] * t889 - w[10] * t907 + w[11] * t917);
  const double t927 = -(w[5] * w[752] + w[6] * w[751] - (w[7] * w[781] + w[8] * w[780]) + (w[9] * t890 + w[8] * t889) - w[10] * t908 + w[11] * t918);
  const double t928 = -(w[5] * w[753] + w[6] * w[752] - (w[7] * w[782] + w[8] * w[781]) + (w[9] * t891 + w[8] * t890) - w[10] * t909 + w[11] * t919);
  const double t929 = -(w[5] * w[754] + w[6] * w[753] - (w[7] * w[783] + w[8] * w[782]) + (w[9] * t892 + w[8] * t891) - w[10] * t910 + w[11] * t920);
  const double t930 = -(w[5] * w[755] + w[6] * w[754] - (w[7] * t869 + w[8] * w[783]) + (w[9] * t893 + w[8] * t892) - w[10] * t911 + w[11] * t921);
  const double t931 = -(w[5] * w[756] + w[6] * w[755] - (w[7] * t870 + w[8] * t869) + (w[9] * t894 + w[8] * t893) - w[10] * t912 + w[11] * t922);
  const double t932 = -(w[5] * w[757] + w[6] * w[756] - (w[7] * t871 + w[8] * t870) + (w[9] * t895 + w[8] * t894) - w[10] * t913 + w[11] * t923);
  const double t933 = -(w[5] * w[758] + w[6] * w[757] - (w[7] * w[759] + w[8] * t871) + (w[9] * t896 + w[8] * t895) - w[10] * t914 + w[11] * t924);
  const double t934 = -(w[6] * w[758] - w[8] * w[759] + (w[9] * t872 + w[8] * t896) - w[10] * t915 + w[11] * t925);
  const double t935 = -(w[8] * t872 - w[10] * t897 + w[11] * t916);
  w[841] = in[9] * t926;
  w[842] = in[9] * t927 + in[11] * t926;
  w[843] = in[9] * t928 + in[11] * t927;
  w[844] = in[9] * t929 + in[11] * t928;
  w[845] = in[9] * t930 + in[11] * t929;
  w[846] = in[9] * t931 + in[11] * t930;
  w[847] = in[9] * t932 + in[11] * t931;
  w[848] = in[9] * t933 + in[11] * t932;
  w[849] = in[9] * t934 + in[11] * t933;
  w[850] = in[9] * t935 + in[11] * t934;
  w[851] = in[11] * t935;
  w[852] = -(w[5] * w[132] - w[7] * w[198] + w[9] * w[254] - w[10] * w[271] + w[11] * w[281]);
  w[853] = -(w[5] * w[133] + w[6] * w[132] - (w[7] * w[199] + w[8] * w[198]) + (w[9] * w[255] + w[8] * w[254]) - w[10] * w[272] + w[11] * w[282]);
  w[854] = -(w[5] * w[134] + w[6] * w[133] - (w[7] * w[200] + w[8] * w[199]) + (w[9] * w[256] + w[8] * w[255]) - w[10] * w[273] + w[11] * w[283]);
  w[855] = -(w[5] * w[135] + w[6] * w[134] - (w[7] * w[201] + w[8] * w[200]) + (w[9] * w[257] + w[8] * w[256]) - w[10] * w[274] + w[11] * w[284]);
  w[856] = -(w[5] * w[136] + w[6] * w[135] - (w[7] * w[202] + w[8] * w[201]) + (w[9] * w[258] + w[8] * w[257]) - w[10] * w[275] + w[11] * w[285]);
  w[857] = -(w[5] * w[137] + w[6] * w[136] - (w[7] * w[203] + w[8] * w[202]) + (w[9] * w[259] + w[8] * w[258]) - w[10] * w[276] + w[11] * w[286]);
  w[858] = -(w[5] * w[138] + w[6] * w[137] - (w[7] * w[204] + w[8] * w[203]) + (w[9] * w[260] + w[8] * w[259]) - w[10] * w[277] + w[11] * w[287]);
  w[859] = -(w[5] * w[139] + w[6] * w[138] - (w[7] * w[205] + w[8] * w[204]) + (w[9] * w[218] + w[8] * w[260]) - w[10] * w[278] + w[11] * w[288]);
  w[860] = -(w[5] * w[82] + w[6] * w[139] - w[8] * w[205] + w[8] * w[218] - w[10] * w[279] + w[11] * w[289]);
  w[861] = -(w[6] * w[82] - w[10] * w[261] + w[11] * w[280]);
  w[862] = w[12] * w[76] - w[18] * w[375] + w[20] * w[328] - w[21] * w[355];
  w[863] = w[12] * w[77] + w[13] * w[76] - (w[18] * w[376] + w[19] * w[375]) + w[20] * w[329] - w[21] * w[356];
  w[864] = w[12] * w[78] + w[13] * w[77] - (w[18] * w[377] + w[19] * w[376]) + w[20] * w[330] - w[21] * w[357];
  w[865] = w[12] * w[79] + w[13] * w[78] - (w[18] * w[378] + w[19] * w[377]) + w[20] * w[331] - w[21] * w[358];
  w[866] = w[12] * w[80] + w[13] * w[79] - (w[18] * w[379] + w[19] * w[378]) + w[20] * w[332] - w[21] * w[359];
  w[867] = w[12] * w[81] + w[13] * w[80] - (w[18] * w[380] + w[19] * w[379]) + w[20] * w[333] - w[21] * w[360];
  w[868] = w[12] * w[63] + w[13] * w[81] - w[19] * w[380] + w[20] * w[334] - w[21] * w[361];
  w[869] = w[13] * w[63] + w[20] * w[313] - w[21] * w[347];
  w[870] = w[12] * w[206] - w[479] + w[20] * w[402] - w[21] * w[422];
  w[871] = w[12] * w[207] + w[13] * w[206] - w[480] + w[20] * w[403] - w[21] * w[423];
  w[872] = w[12] * w[208] + w[13] * w[207] - w[481] + w[20] * w[404] - w[21] * w[424];
  w[873] = w[12] * w[209] + w[13] * w[208] - w[482] + w[20] * w[405] - w[21] * w[425];
  w[874] = w[12] * w[210] + w[13] * w[209] - w[483] + w[20] * w[406] - w[21] * w[426];
  w[875] = w[12] * w[211] + w[13] * w[210] - w[484] + w[20] * w[407] - w[21] * w[427];
  w[876] = w[13] * w[211] - w[485] + w[20] * w[408] - w[21] * w[428];
  w[877] = w[12] * w[104] - w[540] + w[18] * w[402] - w[21] * w[445];
  w[878] = w[12] * w[105] + w[13] * w[104] - w[541] + (w[18] * w[403] + w[19] * w[402]) - w[21] * w[446];
}

[[gnu::noinline]] void tf_part6(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t974 = w[879] = w[12] * w[106] + w[13] * w[105] - w[542] + (w[18] * w[404] + w[19] * w[403]) - w[21] * w[447];
  const double t975 = w[880] = w[12] * w[107] + w[13] * w[106] - w[543] + (w[18] * w[405] + w[19] * w[404]) - w[21] * w[448];
  const double t976 = w[881] = w[12] * w[108] + w[13] * w[107] - w[544] + (w[18] * w[406] + w[19] * w[405]) - w[21] * w[449];
  const double t977 = w[882] = w[12] * w[109] + w[13] * w[108] - w[545] + (w[18] * w[407] + w[19] * w[406]) - w[21] * w[450];
  const double t978 = w[883] = w[12] * w[110] + w[13] * w[109] - w[546] + (w[18] * w[408] + w[19] * w[407]) - w[21] * w[451];
  const double t979 = w[884] = w[12] * w[89] + w[13] * w[110] - w[547] + w[19] * w[408] - w[21] * w[452];
  const double t980 = w[885] = w[13] * w[89] - w[548] - w[21] * w[444];
  const double t981 = w[3] * w[668] + w[4] * w[667] + in[0] * w[666] - (w[7] * w[864] + w[8] * w[863]) + (w[9] * w[872] + w[8] * w[871]) - w[10] * t974;
  const double t982 = w[3] * w[669] + w[4] * w[668] + in[0] * w[667] - (w[7] * w[865] + w[8] * w[864]) + (w[9] * w[873] + w[8] * w[872]) - w[10] * t975;
  const double t983 = w[3] * w[670] + w[4] * w[669] + in[0] * w[668] - (w[7] * w[866] + w[8] * w[865]) + (w[9] * w[874] + w[8] * w[873]) - w[10] * t976;
  const double t984 = w[3] * w[671] + w[4] * w[670] + in[0] * w[669] - (w[7] * w[867] + w[8] * w[866]) + (w[9] * w[875] + w[8] * w[874]) - w[10] * t977;
  const double t985 = w[3] * w[672] + w[4] * w[671] + in[0] * w[670] - (w[7] * w[868] + w[8] * w[867]) + (w[9] * w[876] + w[8] * w[875]) - w[10] * t978;
  const double t986 = w[886] = w[12] * w[125] - w[574] + w[18] * w[422] - w[20] * w[445];
  const double t987 = w[887] = w[12] * w[126] + w[13] * w[125] - w[575] + (w[18] * w[423] + w[19] * w[422]) - w[20] * w[446];
  const double t988 = w[888] = w[12] * w[127] + w[13] * w[126] - w[576] + (w[18] * w[424] + w[19] * w[423]) - w[20] * w[447];
  const double t989 = w[889] = w[12] * w[128] + w[13] * w[127] - w[577] + (w[18] * w[425] + w[19] * w[424]) - w[20] * w[448];
  const double t990 = w[890] = w[12] * w[129] + w[13] * w[128] - w[578] + (w[18] * w[426] + w[19] * w[425]) - w[20] * w[449];
  const double t991 = w[891] = w[12] * w[130] + w[13] * w[129] - w[579] + (w[18] * w[427] + w[19] * w[426]) - w[20] * w[450];
  const double t992 = w[892] = w[12] * w[131] + w[13] * w[130] - w[580] + (w[18] * w[428] + w[19] * w[427]) - w[20] * w[451];
  const double t993 = w[893] = w[12] * w[117] + w[13] * w[131] - w[581] + w[19] * w[428] - w[20] * w[452];
  const double t994 = w[894] = w[13] * w[117] - w[582] - w[20] * w[444];
  const double t995 = -(w[3] * w[666] - w[7] * w[862] + w[9] * w[870] - w[10] * w[877] + w[11] * t986);
  const double t996 = -(w[3] * w[667] + w[4] * w[666] - (w[7] * w[863] + w[8] * w[862]) + (w[9] * w[871] + w[8] * w[870]) - w[10] * w[878] + w[11] * t987);
  const double t997 = -(t981 + w[11] * t988);
  const double t998 = -(t982 + w[11] * t989);
  const double t999 = -(t983 + w[11] * t990);
  const double t1000 = -(t984 + w[11] * t991);
  const double t1001 = -(t985 + w[11] * t992);
  const double t1002 = -(w[3] * w[673] + w[4] * w[672] + in[0] * w[671] - (w[7] * w[869] + w[8] * w[868]) + w[8] * w[876] - w[10] * t979 + w[11] * t993);
  const double t1003 = -(w[4] * w[673] + in[0] * w[672] - w[8] * w[869] - w[10] * t980 + w[11] * t994);
  const double t1004 = -(in[0] * w[673]);
  w[895] = in[8] * t995;
  w[896] = in[8] * t996 + in[10] * t995;
  w[897] = in[8] * t997 + in[10] * t996;
  w[898] = in[8] * t998 + in[10] * t997;
  w[899] = in[8] * t999 + in[10] * t998;
  w[900] = in[8] * t1000 + in[10] * t999;
  w[901] = in[8] * t1001 + in[10] * t1000;
  w[902] = in[8] * t1002 + in[10] * t1001;
  w[903] = in[8] * t1003 + in[10] * t1002;
  w[904] = in[8] * t1004 + in[10] * t1003;
  w[905] = in[10] * t1004;
  w[906] = in[0] * w[758];
  const double t1017 = w[907] = w[7] * w[58] - w[1] * w[307] + in[13] * w[341];
  const double t1018 = w[908] = w[7] * w[59] + w[370] - w[1] * w[308] + in[13] * w[342];
  const double t1019 = w[909] = w[7] * w[60] + w[371] - w[1] * w[309] + in[13] * w[343];
  const double t1020 = w[910] = w[7] * w[61] + w[372] - w[1] * w[310] + in[13] * w[344];
  const double t1021 = w[911] = w[7] * w[62] + w[373] - w[1] * w[311] + in[13] * w[345];
  const double t1022 = w[912] = w[374] - w[1] * w[312] + in[13] * w[346];
  const double t1023 = w[913] = w[7] * w[64] + w[348];
  const double t1024 = w[914] = w[7] * w[65] + w[301] + w[349];
  const double t1025 = w[915] = w[7] * w[66] + w[302] + w[350];
  const double t1026 = w[916] = w[7] * w[67] + w[303] + w[351];
  const double t1027 = w[917] = w[7] * w[68] + w[304] + w[352];
  const double t1028 = w[918] = w[7] * w[69] + w[305] + w[353];
  const double t1029 = w[919] = w[306] + w[354];
  const double t1030 = w[920] = w[7] * w[70] + w[321];
  const double t1031 = w[921] = w[7] * w[71] + w[335] + w[322];
  const double t1032 = w[922] = w[7] * w[72] + w[336] + w[323];
  const double t1033 = w[923] = w[7] * w[73] + w[337] + w[324];
  const double t1034 = w[924] = w[7] * w[74] + w[338] + w[325];
  const double t1035 = w[925] = w[7] * w[75] + w[339] + w[326];
  const double t1036 = w[926] = w[340] + w[327];
  const double t1037 = w[927] = w[12] * w[722] - w[18] * t1017 + w[20] * t1023 - w[21] * t1030;
  const double t1038 = w[928] = w[12] * w[723] + w[13] * w[722] - (w[18] * t1018 + w[19] * t1017) + w[20] * t1024 - w[21] * t1031;
  const double t1039 = w[929] = w[12] * w[724] + w[13] * w[723] - (w[18] * t1019 + w[19] * t1018) + w[20] * t1025 - w[21] * t1032;
  const double t1040 = w[930] = w[12] * w[725] + w[13] * w[724] - (w[18] * t1020 + w[19] * t1019) + w[20] * t1026 - w[21] * t1033;
  const double t1041 = w[931] = w[12] * w[726] + w[13] * w[725] - (w[18] * t1021 + w[19] * t1020) + w[20] * t1027 - w[21] * t1034;
  const double t1042 = w[932] = w[12] * w[727] + w[13] * w[726] - (w[18] * t1022 + w[19] * t1021) + w[20] * t1028 - w[21] * t1035;
  const double t1043 = w[933] = w[13] * w[727] - w[19] * t1022 + w[20] * t1029 - w[21] * t1036;
  const double t1044 = w[934] = -(in[2] * w[312]);
  const double t1045 = w[935] = w[7] * w[83] - w[22] * w[307] + w[415];
  const double t1046 = w[936] = w[7] * w[84] + w[382] - (w[22] * w[308] + w[23] * w[307]) + w[416];
  const double t1047 = w[937] = w[7] * w[85] + w[383] - (w[22] * w[309] + w[23] * w[308] + in[2] * w[307]) + w[417];
  const double t1048 = w[938] = w[7] * w[86] + w[384] - (w[22] * w[310] + w[23] * w[309] + in[2] * w[308]) + w[418];
  const double t1049 = w[939] = w[7] * w[87] + w[385] - (w[22] * w[311] + w[23] * w[310] + in[2] * w[309]) + w[419];
  const double t1050 = w[940] = w[7] * w[88] + w[386] - (w[22] * w[312] + w[23] * w[311] + in[2] * w[310]) + w[420];
  const double t1051 = w[941] = w[387] - (w[23] * w[312] + in[2] * w[311]) + w[421];
  const double t1052 = w[942] = -(in[2] * w[346]);
  const double t1053 = w[943] = w[7] * w[111] - w[22] * w[341] + w[395];
  const double t1054 = w[944] = w[7] * w[112] + w[409] - (w[22] * w[342] + w[23] * w[341]) + w[396];
  const double t1055 = w[945] = w[7] * w[113] + w[410] - (w[22] * w[343] + w[23] * w[342] + in[2] * w[341]) + w[397];
  const double t1056 = w[946] = w[7] * w[114] + w[411] - (w[22] * w[344] + w[23] * w[343] + in[2] * w[342]) + w[398];
  const double t1057 = w[947] = w[7] * w[115] + w[412] - (w[22] * w[345] + w[23] * w[344] + in[2] * w[343]) + w[399];
  const double t1058 = w[948] = w[7] * w[116] + w[413] - (w[22] * w[346] + w[23] * w[345] + in[2] * w[344]) + w[400];
  const double t1059 = w[949] = w[414] - (w[23] * w[346] + in[2] * w[345]) + w[401];
  const double t1060 = w[950] = w[12] * w[729] - w[16] * t1017 + w[20] * t1045 - w[21] * t1053;
  const double t1061 = w[951] = w[12] * w[730] + w[13] * w[729] - (w[16] * t1018 + w[17] * t1017) + w[20] * t1046 - w[21] * t1054;
  const double t1062 = w[952] = w[12] * w[731] + w[13] * w[730] - (w[16] * t1019 + w[17] * t1018) + w[20] * t1047 - w[21] * t1055;
  const double t1063 = w[953] = w[12] * w[732] + w[13] * w[731] - (w[16] * t1020 + w[17] * t1019) + w[20] * t1048 - w[21] * t1056;
  const double t1064 = w[954] = w[12] * w[733] + w[13] * w[732] - (w[16] * t1021 + w[17] * t1020) + w[20] * t1049 - w[21] * t1057;
  const double t1065 = w[955] = w[12] * w[734] + w[13] * w[733] - (w[16] * t1022 + w[17] * t1021) + w[20] * t1050 - w[21] * t1058;
  const double t1066 = w[956] = w[12] * w[728] + w[13] * w[734] - w[17] * t1022 + w[20] * t1051 - w[21] * t1059;
  w[957] = w[13] * w[728] + w[20] * t1044 - w[21] * t1052;
  const double t1068 = w[958] = w[7] * w[90] - w[22] * w[314];
  const double t1069 = w[959] = w[7] * w[91] + w[437] - (w[22] * w[315] + w[23] * w[314]);
  const double t1070 = w[960] = w[7] * w[92] + w[438] - (w[22] * w[316] + w[23] * w[315] + in[2] * w[314]);
  const double t1071 = w[961] = w[7] * w[93] + w[439] - (w[22] * w[317] + w[23] * w[316] + in[2] * w[315]);
  const double t1072 = w[962] = w[7] * w[94] + w[440] - (w[22] * w[318] + w[23] * w[317] + in[2] * w[316]);
  const double t1073 = w[963] = w[7] * w[95] + w[441] - (w[22] * w[319] + w[23] * w[318] + in[2] * w[317]);
  const double t1074 = w[964] = w[7] * w[96] + w[442] - (w[22] * w[320] + w[23] * w[319] + in[2] * w[318]);
  const double t1075 = w[965] = w[443] - (w[23] * w[320] + in[2] * w[319]);
  const double t1076 = w[966] = -(in[2] * w[320]);
  const double t1077 = w[967] = w[12] * w[736] - w[16] * t1023 + w[18] * t1045 - w[21] * t1068;
  const double t1078 = w[968] = w[12] * w[737] + w[13] * w[736] - (w[16] * t1024 + w[17] * t1023) + (w[18] * t1046 + w[19] * t1045) - w[21] * t1069;
  const double t1079 = w[969] = w[12] * w[738] + w[13] * w[737] - (w[16] * t1025 + w[17] * t1024) + (w[18] * t1047 + w[19] * t1046) - w[21] * t1070;
  const double t1080 = w[970] = w[12] * w[739] + w[13] * w[738] - (w[16] * t1026 + w[17] * t1025) + (w[18] * t1048 + w[19] * t1047) - w[21] * t1071;
  const double t1081 = w[971] = w[12] * w[740] + w[13] * w[739] - (w[16] * t1027 + w[17] * t1026) + (w[18] * t1049 + w[19] * t1048) - w[21] * t1072;
  const double t1082 = w[972] = w[12] * w[741] + w[13] * w[740] - (w[16] * t1028 + w[17] * t1027) + (w[18] * t1050 + w[19] * t1049) - w[21] * t1073;
  const double t1083 = w[973] = w[12] * w[742] + w[13] * w[741] - (w[16] * t1029 + w[17] * t1028) + (w[18] * t1051 + w[19] * t1050) - w[21] * t1074;
  w[974] = w[12] * w[735] + w[13] * w[742] - w[17] * t1029 + (w[18] * t1044 + w[19] * t1051) - w[21] * t1075;
  w[975] = w[13] * w[735] + w[19] * t1044 - w[21] * t1076;
  const double t1086 = w[3] * w[753] + w[4] * w[752] + in[0] * w[751] - (w[7] * t1039 + w[8] * t1038) + (w[9] * t1062 + w[8] * t1061) - w[10] * t1079;
  const double t1087 = w[3] * w[754] + w[4] * w[753] + in[0] * w[752] - (w[7] * t1040 + w[8] * t1039) + (w[9] * t1063 + w[8] * t1062) - w[10] * t1080;
  const double t1088 = w[3] * w[755] + w[4] * w[754] + in[0] * w[753] - (w[7] * t1041 + w[8] * t1040) + (w[9] * t1064 + w[8] * t1063) - w[10] * t1081;
  const double t1089 = w[3] * w[756] + w[4] * w[755] + in[0] * w[754] - (w[7] * t1042 + w[8] * t1041) + (w[9] * t1065 + w[8] * t1064) - w[10] * t1082;
  w[976] = w[3] * w[757] + w[4] * w[756] + in[0] * w[755] - (w[7] * t1043 + w[8] * t1042) + (w[9] * t1066 + w[8] * t1065) - w[10] * t1083;
  const double t1091 = w[977] = w[12] * w[744] - w[16] * t1030 + w[18] * t1053 - w[20] * t1068;
  const double t1092 = w[978] = w[12] * w[745] + w[13] * w[744] - (w[16] * t1031 + w[17] * t1030) + (w[18] * t1054 + w[19] * t1053) - w[20] * t1069;
  const double t1093 = w[979] = w[12] * w[746] + w[13] * w[745] - (w[16] * t1032 + w[17] * t1031) + (w[18] * t1055 + w[19] * t1054) - w[20] * t1070;
  const double t1094 = w[980] = w[12] * w[747] + w[13] * w[746] - (w[16] * t1033 + w[17] * t1032) + (w[18] * t1056 + w[19] * t1055) - w[20] * t1071;
  const double t1095 = w[981] = w[12] * w[748] + w[13] * w[747] - (w[16] * t1034 + w[17] * t1033) + (w[18] * t1057 + w[19] * t1056) - w[20] * t1072;
  const double t1096 = w[982] = w[12] * w[749] + w[13] * w[748] - (w[16] * t1035 + w[17] * t1034) + (w[18] * t1058 + w[19] * t1057) - w[20] * t1073;
  w[983] = w[12] * w[750] + w[13] * w[749] - (w[16] * t1036 + w[17] * t1035) + (w[18] * t1059 + w[19] * t1058) - w[20] * t1074;
  w[984] = w[12] * w[743] + w[13] * w[750] - w[17] * t1036 + (w[18] * t1052 + w[19] * t1059) - w[20] * t1075;
  w[985] = w[13] * w[743] + w[19] * t1052 - w[20] * t1076;
  w[986] = w[3] * w[751] - w[7] * t1037 + w[9] * t1060 - w[10] * t1077 + w[11] * t1091;
  w[987] = w[3] * w[752] + w[4] * w[751] - (w[7] * t1038 + w[8] * t1037) + (w[9] * t1061 + w[8] * t1060) - w[10] * t1078 + w[11] * t1092;
  w[988] = t1086 + w[11] * t1093;
  w[989] = t1087 + w[11] * t1094;
  w[990] = t1088 + w[11] * t1095;
  w[991] = t1089 + w[11] * t1096;
}

[[gnu::noinline]] void tf_part7(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1106 = w[976] + w[11] * w[983];
  const double t1107 = w[3] * w[758] + w[4] * w[757] + in[0] * w[756] - w[8] * w[933] + (w[9] * w[957] + w[8] * w[956]) - w[10] * w[974] + w[11] * w[984];
  const double t1108 = w[4] * w[758] + in[0] * w[757] + w[8] * w[957] - w[10] * w[975] + w[11] * w[985];
  w[992] = in[9] * w[986];
  w[993] = in[9] * w[987] + in[11] * w[986];
  w[994] = in[9] * w[988] + in[11] * w[987];
  w[995] = in[9] * w[989] + in[11] * w[988];
  w[996] = in[9] * w[990] + in[11] * w[989];
  w[997] = in[9] * w[991] + in[11] * w[990];
  w[998] = in[9] * t1106 + in[11] * w[991];
  w[999] = in[9] * t1107 + in[11] * t1106;
  w[1000] = in[9] * t1108 + in[11] * t1107;
  w[1001] = in[9] * w[906] + in[11] * t1108;
  w[1002] = in[11] * w[906];
  w[1003] = in[0] * w[82];
  const double t1121 = w[3] * w[134] + w[4] * w[133] + in[0] * w[132] - (w[7] * w[364] + w[8] * w[363]) + (w[9] * w[431] + w[8] * w[430]) - w[10] * w[455];
  const double t1122 = w[3] * w[135] + w[4] * w[134] + in[0] * w[133] - (w[7] * w[365] + w[8] * w[364]) + (w[9] * w[432] + w[8] * w[431]) - w[10] * w[456];
  const double t1123 = w[3] * w[136] + w[4] * w[135] + in[0] * w[134] - (w[7] * w[366] + w[8] * w[365]) + (w[9] * w[433] + w[8] * w[432]) - w[10] * w[457];
  const double t1124 = w[3] * w[137] + w[4] * w[136] + in[0] * w[135] - (w[7] * w[367] + w[8] * w[366]) + (w[9] * w[434] + w[8] * w[433]) - w[10] * w[458];
  const double t1125 = w[3] * w[138] + w[4] * w[137] + in[0] * w[136] - (w[7] * w[368] + w[8] * w[367]) + (w[9] * w[435] + w[8] * w[434]) - w[10] * w[459];
  const double t1126 = w[3] * w[139] + w[4] * w[138] + in[0] * w[137] - (w[7] * w[369] + w[8] * w[368]) + (w[9] * w[381] + w[8] * w[435]) - w[10] * w[460];
  w[1004] = w[3] * w[132] - w[7] * w[362] + w[9] * w[429] - w[10] * w[453] + w[11] * w[463];
  w[1005] = w[3] * w[133] + w[4] * w[132] - (w[7] * w[363] + w[8] * w[362]) + (w[9] * w[430] + w[8] * w[429]) - w[10] * w[454] + w[11] * w[464];
  w[1006] = t1121 + w[11] * w[465];
  w[1007] = t1122 + w[11] * w[466];
  w[1008] = t1123 + w[11] * w[467];
  w[1009] = t1124 + w[11] * w[468];
  w[1010] = t1125 + w[11] * w[469];
  w[1011] = t1126 + w[11] * w[470];
  w[1012] = w[3] * w[82] + w[4] * w[139] + in[0] * w[138] - w[8] * w[369] + w[8] * w[381] - w[10] * w[461] + w[11] * w[471];
  w[1013] = w[4] * w[82] + in[0] * w[139] - w[10] * w[436] + w[11] * w[462];
  const double t1137 = in[0] * w[674];
  const double t1138 = w[1014] = -(in[1] * w[380]);
  const double t1139 = w[1015] = w[12] * w[212] - w[14] * w[375] + w[20] * w[506] - w[21] * w[526];
  const double t1140 = w[1016] = w[12] * w[213] + w[13] * w[212] - (w[14] * w[376] + w[15] * w[375]) + w[20] * w[507] - w[21] * w[527];
  const double t1141 = w[1017] = w[12] * w[214] + w[13] * w[213] - (w[14] * w[377] + w[15] * w[376] + in[1] * w[375]) + w[20] * w[508] - w[21] * w[528];
  const double t1142 = w[1018] = w[12] * w[215] + w[13] * w[214] - (w[14] * w[378] + w[15] * w[377] + in[1] * w[376]) + w[20] * w[509] - w[21] * w[529];
  const double t1143 = w[1019] = w[12] * w[216] + w[13] * w[215] - (w[14] * w[379] + w[15] * w[378] + in[1] * w[377]) + w[20] * w[510] - w[21] * w[530];
  const double t1144 = w[1020] = w[12] * w[217] + w[13] * w[216] - (w[14] * w[380] + w[15] * w[379] + in[1] * w[378]) + w[20] * w[511] - w[21] * w[531];
  const double t1145 = w[1021] = w[13] * w[217] - (w[15] * w[380] + in[1] * w[379]) + w[20] * w[512] - w[21] * w[532];
  const double t1146 = w[1022] = w[8] * t1139;
  const double t1147 = w[1023] = w[8] * t1140;
  const double t1148 = w[1024] = w[8] * t1141;
  const double t1149 = w[1025] = w[8] * t1142;
  const double t1150 = w[1026] = w[8] * t1143;
  const double t1151 = w[1027] = w[8] * t1144;
  const double t1152 = w[1028] = w[8] * t1145;
  const double t1153 = w[1029] = w[8] * t1138;
  const double t1154 = w[1030] = -(in[1] * w[313]);
  const double t1155 = w[1031] = w[12] * w[170] - w[14] * w[328] + w[18] * w[506] - w[21] * w[557];
  const double t1156 = w[1032] = w[12] * w[171] + w[13] * w[170] - (w[14] * w[329] + w[15] * w[328]) + (w[18] * w[507] + w[19] * w[506]) - w[21] * w[558];
  const double t1157 = w[1033] = w[12] * w[172] + w[13] * w[171] - (w[14] * w[330] + w[15] * w[329] + in[1] * w[328]) + (w[18] * w[508] + w[19] * w[507]) - w[21] * w[559];
  const double t1158 = w[1034] = w[12] * w[173] + w[13] * w[172] - (w[14] * w[331] + w[15] * w[330] + in[1] * w[329]) + (w[18] * w[509] + w[19] * w[508]) - w[21] * w[560];
  const double t1159 = w[1035] = w[12] * w[174] + w[13] * w[173] - (w[14] * w[332] + w[15] * w[331] + in[1] * w[330]) + (w[18] * w[510] + w[19] * w[509]) - w[21] * w[561];
  const double t1160 = w[1036] = w[12] * w[175] + w[13] * w[174] - (w[14] * w[333] + w[15] * w[332] + in[1] * w[331]) + (w[18] * w[511] + w[19] * w[510]) - w[21] * w[562];
  const double t1161 = w[1037] = w[12] * w[176] + w[13] * w[175] - (w[14] * w[334] + w[15] * w[333] + in[1] * w[332]) + (w[18] * w[512] + w[19] * w[511]) - w[21] * w[563];
  const double t1162 = w[1038] = w[12] * w[155] + w[13] * w[176] - (w[14] * w[313] + w[15] * w[334] + in[1] * w[333]) + w[19] * w[512] - w[21] * w[564];
  const double t1163 = w[1039] = w[13] * w[155] - (w[15] * w[313] + in[1] * w[334]) - w[21] * w[556];
  const double t1164 = w[1040] = -(in[1] * w[347]);
  const double t1165 = w[1041] = w[12] * w[191] - w[14] * w[355] + w[18] * w[526] - w[20] * w[557];
  const double t1166 = w[1042] = w[12] * w[192] + w[13] * w[191] - (w[14] * w[356] + w[15] * w[355]) + (w[18] * w[527] + w[19] * w[526]) - w[20] * w[558];
  const double t1167 = w[1043] = w[12] * w[193] + w[13] * w[192] - (w[14] * w[357] + w[15] * w[356] + in[1] * w[355]) + (w[18] * w[528] + w[19] * w[527]) - w[20] * w[559];
  const double t1168 = w[1044] = w[12] * w[194] + w[13] * w[193] - (w[14] * w[358] + w[15] * w[357] + in[1] * w[356]) + (w[18] * w[529] + w[19] * w[528]) - w[20] * w[560];
  const double t1169 = w[1045] = w[12] * w[195] + w[13] * w[194] - (w[14] * w[359] + w[15] * w[358] + in[1] * w[357]) + (w[18] * w[530] + w[19] * w[529]) - w[20] * w[561];
  const double t1170 = w[1046] = w[12] * w[196] + w[13] * w[195] - (w[14] * w[360] + w[15] * w[359] + in[1] * w[358]) + (w[18] * w[531] + w[19] * w[530]) - w[20] * w[562];
  const double t1171 = w[1047] = w[12] * w[197] + w[13] * w[196] - (w[14] * w[361] + w[15] * w[360] + in[1] * w[359]) + (w[18] * w[532] + w[19] * w[531]) - w[20] * w[563];
  const double t1172 = w[1048] = w[12] * w[183] + w[13] * w[197] - (w[14] * w[347] + w[15] * w[361] + in[1] * w[360]) + w[19] * w[532] - w[20] * w[564];
  const double t1173 = w[1049] = w[13] * w[183] - (w[15] * w[347] + in[1] * w[361]) - w[20] * w[556];
  const double t1174 = w[3] * w[675] - w[5] * w[862] + w[9] * t1139 - w[10] * t1155 + w[11] * t1165;
  const double t1175 = w[3] * w[676] + w[4] * w[675] - (w[5] * w[863] + w[6] * w[862]) + (w[9] * t1140 + t1146) - w[10] * t1156 + w[11] * t1166;
  const double t1176 = w[3] * w[677] + w[4] * w[676] + in[0] * w[675] - (w[5] * w[864] + w[6] * w[863]) + (w[9] * t1141 + t1147) - w[10] * t1157 + w[11] * t1167;
  const double t1177 = w[3] * w[678] + w[4] * w[677] + in[0] * w[676] - (w[5] * w[865] + w[6] * w[864]) + (w[9] * t1142 + t1148) - w[10] * t1158 + w[11] * t1168;
  const double t1178 = w[3] * w[679] + w[4] * w[678] + in[0] * w[677] - (w[5] * w[866] + w[6] * w[865]) + (w[9] * t1143 + t1149) - w[10] * t1159 + w[11] * t1169;
  const double t1179 = w[3] * w[680] + w[4] * w[679] + in[0] * w[678] - (w[5] * w[867] + w[6] * w[866]) + (w[9] * t1144 + t1150) - w[10] * t1160 + w[11] * t1170;
  const double t1180 = w[3] * w[681] + w[4] * w[680] + in[0] * w[679] - (w[5] * w[868] + w[6] * w[867]) + (w[9] * t1145 + t1151) - w[10] * t1161 + w[11] * t1171;
  const double t1181 = w[3] * w[682] + w[4] * w[681] + in[0] * w[680] - (w[5] * w[869] + w[6] * w[868]) + (w[9] * t1138 + t1152) - w[10] * t1162 + w[11] * t1172;
  const double t1182 = w[3] * w[674] + w[4] * w[682] + in[0] * w[681] - w[6] * w[869] + t1153 - w[10] * t1163 + w[11] * t1173;
  const double t1183 = w[4] * w[674] + in[0] * w[682] - w[10] * t1154 + w[11] * t1164;
  w[1050] = in[8] * t1174;
  w[1051] = in[8] * t1175 + in[10] * t1174;
  w[1052] = in[8] * t1176 + in[10] * t1175;
  w[1053] = in[8] * t1177 + in[10] * t1176;
  w[1054] = in[8] * t1178 + in[10] * t1177;
  w[1055] = in[8] * t1179 + in[10] * t1178;
  w[1056] = in[8] * t1180 + in[10] * t1179;
  w[1057] = in[8] * t1181 + in[10] * t1180;
  w[1058] = in[8] * t1182 + in[10] * t1181;
  w[1059] = in[8] * t1183 + in[10] * t1182;
  w[1060] = in[8] * t1137 + in[10] * t1183;
  w[1061] = in[10] * t1137;
  const double t1196 = w[1062] = -(in[1] * w[912]);
  const double t1197 = w[1063] = w[7] * w[149] - w[16] * w[307] + w[519];
  const double t1198 = w[1064] = w[7] * w[150] + w[486] - (w[16] * w[308] + w[17] * w[307]) + w[520];
  const double t1199 = w[1065] = w[7] * w[151] + w[487] - (w[16] * w[309] + w[17] * w[308]) + w[521];
  const double t1200 = w[1066] = w[7] * w[152] + w[488] - (w[16] * w[310] + w[17] * w[309]) + w[522];
  const double t1201 = w[1067] = w[7] * w[153] + w[489] - (w[16] * w[311] + w[17] * w[310]) + w[523];
  const double t1202 = w[1068] = w[7] * w[154] + w[490] - (w[16] * w[312] + w[17] * w[311]) + w[524];
  const double t1203 = w[1069] = w[491] - w[17] * w[312] + w[525];
  const double t1204 = w[1070] = w[7] * w[177] - w[16] * w[341] + w[499];
  const double t1205 = w[1071] = w[7] * w[178] + w[513] - (w[16] * w[342] + w[17] * w[341]) + w[500];
  const double t1206 = w[1072] = w[7] * w[179] + w[514] - (w[16] * w[343] + w[17] * w[342]) + w[501];
  const double t1207 = w[1073] = w[7] * w[180] + w[515] - (w[16] * w[344] + w[17] * w[343]) + w[502];
  const double t1208 = w[1074] = w[7] * w[181] + w[516] - (w[16] * w[345] + w[17] * w[344]) + w[503];
  const double t1209 = w[1075] = w[7] * w[182] + w[517] - (w[16] * w[346] + w[17] * w[345]) + w[504];
  const double t1210 = w[1076] = w[518] - w[17] * w[346] + w[505];
  const double t1211 = w[1077] = w[12] * w[760] - w[14] * w[907] + w[20] * t1197 - w[21] * t1204;
  const double t1212 = w[1078] = w[12] * w[761] + w[13] * w[760] - (w[14] * w[908] + w[15] * w[907]) + w[20] * t1198 - w[21] * t1205;
  const double t1213 = w[1079] = w[12] * w[762] + w[13] * w[761] - (w[14] * w[909] + w[15] * w[908] + in[1] * w[907]) + w[20] * t1199 - w[21] * t1206;
  const double t1214 = w[1080] = w[12] * w[763] + w[13] * w[762] - (w[14] * w[910] + w[15] * w[909] + in[1] * w[908]) + w[20] * t1200 - w[21] * t1207;
  const double t1215 = w[1081] = w[12] * w[764] + w[13] * w[763] - (w[14] * w[911] + w[15] * w[910] + in[1] * w[909]) + w[20] * t1201 - w[21] * t1208;
  const double t1216 = w[1082] = w[12] * w[765] + w[13] * w[764] - (w[14] * w[912] + w[15] * w[911] + in[1] * w[910]) + w[20] * t1202 - w[21] * t1209;
  const double t1217 = w[1083] = w[13] * w[765] - (w[15] * w[912] + in[1] * w[911]) + w[20] * t1203 - w[21] * t1210;
  w[1084] = w[8] * t1211;
  w[1085] = w[8] * t1212;
  w[1086] = w[8] * t1213;
  w[1087] = w[8] * t1214;
  w[1088] = w[8] * t1215;
  w[1089] = w[8] * t1216;
  w[1090] = w[8] * t1217;
  w[1091] = w[8] * t1196;
  w[1092] = -(in[1] * w[919]);
  const double t1227 = w[1093] = w[7] * w[156] - w[16] * w[314];
  const double t1228 = w[1094] = w[7] * w[157] + w[549] - (w[16] * w[315] + w[17] * w[314]);
  const double t1229 = w[1095] = w[7] * w[158] + w[550] - (w[16] * w[316] + w[17] * w[315]);
  const double t1230 = w[1096] = w[7] * w[159] + w[551] - (w[16] * w[317] + w[17] * w[316]);
  const double t1231 = w[1097] = w[7] * w[160] + w[552] - (w[16] * w[318] + w[17] * w[317]);
  const double t1232 = w[1098] = w[7] * w[161] + w[553] - (w[16] * w[319] + w[17] * w[318]);
  w[1099] = w[7] * w[162] + w[554] - (w[16] * w[320] + w[17] * w[319]);
  w[1100] = w[555] - w[17] * w[320];
  w[1101] = w[12] * w[766] - w[14] * w[913] + w[18] * t1197 - w[21] * t1227;
  w[1102] = w[12] * w[767] + w[13] * w[766] - (w[14] * w[914] + w[15] * w[913]) + (w[18] * t1198 + w[19] * t1197) - w[21] * t1228;
  w[1103] = w[12] * w[768] + w[13] * w[767] - (w[14] * w[915] + w[15] * w[914] + in[1] * w[913]) + (w[18] * t1199 + w[19] * t1198) - w[21] * t1229;
  w[1104] = w[12] * w[769] + w[13] * w[768] - (w[14] * w[916] + w[15] * w[915] + in[1] * w[914]) + (w[18] * t1200 + w[19] * t1199) - w[21] * t1230;
  w[1105] = w[12] * w[770] + w[13] * w[769] - (w[14] * w[917] + w[15] * w[916] + in[1] * w[915]) + (w[18] * t1201 + w[19] * t1200) - w[21] * t1231;
  w[1106] = w[12] * w[771] + w[13] * w[770] - (w[14] * w[918] + w[15] * w[917] + in[1] * w[916]) + (w[18] * t1202 + w[19] * t1201) - w[21] * t1232;
}

[[gnu::noinline]] void tf_part8(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1241 = w[1107] = w[12] * w[772] + w[13] * w[771] - (w[14] * w[919] + w[15] * w[918] + in[1] * w[917]) + (w[18] * w[1069] + w[19] * w[1068]) - w[21] * w[1099];
  const double t1242 = w[1108] = w[13] * w[772] - (w[15] * w[919] + in[1] * w[918]) + w[19] * w[1069] - w[21] * w[1100];
  const double t1243 = w[1109] = -(in[1] * w[926]);
  const double t1244 = w[1110] = w[12] * w[773] - w[14] * w[920] + w[18] * w[1070] - w[20] * w[1093];
  const double t1245 = w[1111] = w[12] * w[774] + w[13] * w[773] - (w[14] * w[921] + w[15] * w[920]) + (w[18] * w[1071] + w[19] * w[1070]) - w[20] * w[1094];
  const double t1246 = w[1112] = w[12] * w[775] + w[13] * w[774] - (w[14] * w[922] + w[15] * w[921] + in[1] * w[920]) + (w[18] * w[1072] + w[19] * w[1071]) - w[20] * w[1095];
  const double t1247 = w[1113] = w[12] * w[776] + w[13] * w[775] - (w[14] * w[923] + w[15] * w[922] + in[1] * w[921]) + (w[18] * w[1073] + w[19] * w[1072]) - w[20] * w[1096];
  const double t1248 = w[1114] = w[12] * w[777] + w[13] * w[776] - (w[14] * w[924] + w[15] * w[923] + in[1] * w[922]) + (w[18] * w[1074] + w[19] * w[1073]) - w[20] * w[1097];
  const double t1249 = w[1115] = w[12] * w[778] + w[13] * w[777] - (w[14] * w[925] + w[15] * w[924] + in[1] * w[923]) + (w[18] * w[1075] + w[19] * w[1074]) - w[20] * w[1098];
  const double t1250 = w[1116] = w[12] * w[779] + w[13] * w[778] - (w[14] * w[926] + w[15] * w[925] + in[1] * w[924]) + (w[18] * w[1076] + w[19] * w[1075]) - w[20] * w[1099];
  const double t1251 = w[1117] = w[13] * w[779] - (w[15] * w[926] + in[1] * w[925]) + w[19] * w[1076] - w[20] * w[1100];
  const double t1252 = w[3] * w[782] + w[4] * w[781] + in[0] * w[780] - (w[5] * w[929] + w[6] * w[928]) + (w[9] * w[1079] + w[1085]) - w[10] * w[1103] + w[11] * t1246;
  const double t1253 = w[3] * w[783] + w[4] * w[782] + in[0] * w[781] - (w[5] * w[930] + w[6] * w[929]) + (w[9] * w[1080] + w[1086]) - w[10] * w[1104] + w[11] * t1247;
  const double t1254 = w[3] * w[784] + w[4] * w[783] + in[0] * w[782] - (w[5] * w[931] + w[6] * w[930]) + (w[9] * w[1081] + w[1087]) - w[10] * w[1105] + w[11] * t1248;
  const double t1255 = w[3] * w[785] + w[4] * w[784] + in[0] * w[783] - (w[5] * w[932] + w[6] * w[931]) + (w[9] * w[1082] + w[1088]) - w[10] * w[1106] + w[11] * t1249;
  const double t1256 = w[3] * w[786] + w[4] * w[785] + in[0] * w[784] - (w[5] * w[933] + w[6] * w[932]) + (w[9] * w[1083] + w[1089]) - w[10] * t1241 + w[11] * t1250;
  const double t1257 = -(w[3] * w[780] - w[5] * w[927] + w[9] * w[1077] - w[10] * w[1101] + w[11] * t1244);
  const double t1258 = -(w[3] * w[781] + w[4] * w[780] - (w[5] * w[928] + w[6] * w[927]) + (w[9] * w[1078] + w[1084]) - w[10] * w[1102] + w[11] * t1245);
  const double t1259 = -t1252;
  const double t1260 = -t1253;
  const double t1261 = -t1254;
  const double t1262 = -t1255;
  const double t1263 = -t1256;
  const double t1264 = -(w[3] * w[759] + w[4] * w[786] + in[0] * w[785] - w[6] * w[933] + (w[9] * w[1062] + w[1090]) - w[10] * t1242 + w[11] * t1251);
  const double t1265 = -(w[4] * w[759] + in[0] * w[786] + w[1091] - w[10] * w[1092] + w[11] * t1243);
  const double t1266 = -(in[0] * w[759]);
  w[1118] = in[9] * t1257;
  w[1119] = in[9] * t1258 + in[11] * t1257;
  w[1120] = in[9] * t1259 + in[11] * t1258;
  w[1121] = in[9] * t1260 + in[11] * t1259;
  w[1122] = in[9] * t1261 + in[11] * t1260;
  w[1123] = in[9] * t1262 + in[11] * t1261;
  w[1124] = in[9] * t1263 + in[11] * t1262;
  w[1125] = in[9] * t1264 + in[11] * t1263;
  w[1126] = in[9] * t1265 + in[11] * t1264;
  w[1127] = in[9] * t1266 + in[11] * t1265;
  w[1128] = in[11] * t1266;
  w[1129] = in[0] * w[205];
  const double t1279 = w[1130] = w[8] * w[533];
  const double t1280 = w[1131] = w[8] * w[534];
  const double t1281 = w[1132] = w[8] * w[535];
  const double t1282 = w[1133] = w[8] * w[536];
  const double t1283 = w[1134] = w[8] * w[537];
  const double t1284 = w[1135] = w[8] * w[538];
  const double t1285 = w[1136] = w[8] * w[539];
  w[1137] = w[3] * w[198] - w[5] * w[362] + w[9] * w[533] - w[10] * w[565] + w[11] * w[583];
  w[1138] = w[3] * w[199] + w[4] * w[198] - (w[5] * w[363] + w[6] * w[362]) + (w[9] * w[534] + t1279) - w[10] * w[566] + w[11] * w[584];
  w[1139] = w[3] * w[200] + w[4] * w[199] + in[0] * w[198] - (w[5] * w[364] + w[6] * w[363]) + (w[9] * w[535] + t1280) - w[10] * w[567] + w[11] * w[585];
  w[1140] = w[3] * w[201] + w[4] * w[200] + in[0] * w[199] - (w[5] * w[365] + w[6] * w[364]) + (w[9] * w[536] + t1281) - w[10] * w[568] + w[11] * w[586];
  w[1141] = w[3] * w[202] + w[4] * w[201] + in[0] * w[200] - (w[5] * w[366] + w[6] * w[365]) + (w[9] * w[537] + t1282) - w[10] * w[569] + w[11] * w[587];
  w[1142] = w[3] * w[203] + w[4] * w[202] + in[0] * w[201] - (w[5] * w[367] + w[6] * w[366]) + (w[9] * w[538] + t1283) - w[10] * w[570] + w[11] * w[588];
  w[1143] = w[3] * w[204] + w[4] * w[203] + in[0] * w[202] - (w[5] * w[368] + w[6] * w[367]) + (w[9] * w[539] + t1284) - w[10] * w[571] + w[11] * w[589];
  w[1144] = w[3] * w[205] + w[4] * w[204] + in[0] * w[203] - (w[5] * w[369] + w[6] * w[368]) + t1285 - w[10] * w[572] + w[11] * w[590];
  w[1145] = w[4] * w[205] + in[0] * w[204] - w[6] * w[369] - w[10] * w[573] + w[11] * w[591];
  const double t1295 = w[1146] = -(in[1] * w[408]);
  const double t1296 = w[1147] = w[12] * w[233] - w[14] * w[402] + w[16] * w[506] - w[21] * w[612];
  const double t1297 = w[1148] = w[12] * w[234] + w[13] * w[233] - (w[14] * w[403] + w[15] * w[402]) + (w[16] * w[507] + w[17] * w[506]) - w[21] * w[613];
  const double t1298 = w[1149] = w[12] * w[235] + w[13] * w[234] - (w[14] * w[404] + w[15] * w[403] + in[1] * w[402]) + (w[16] * w[508] + w[17] * w[507]) - w[21] * w[614];
  const double t1299 = w[1150] = w[12] * w[236] + w[13] * w[235] - (w[14] * w[405] + w[15] * w[404] + in[1] * w[403]) + (w[16] * w[509] + w[17] * w[508]) - w[21] * w[615];
  const double t1300 = w[1151] = w[12] * w[237] + w[13] * w[236] - (w[14] * w[406] + w[15] * w[405] + in[1] * w[404]) + (w[16] * w[510] + w[17] * w[509]) - w[21] * w[616];
  const double t1301 = w[1152] = w[12] * w[238] + w[13] * w[237] - (w[14] * w[407] + w[15] * w[406] + in[1] * w[405]) + (w[16] * w[511] + w[17] * w[510]) - w[21] * w[617];
  const double t1302 = w[1153] = w[12] * w[239] + w[13] * w[238] - (w[14] * w[408] + w[15] * w[407] + in[1] * w[406]) + (w[16] * w[512] + w[17] * w[511]) - w[21] * w[618];
  const double t1303 = w[1154] = w[13] * w[239] - (w[15] * w[408] + in[1] * w[407]) + w[17] * w[512] - w[21] * w[619];
  const double t1304 = w[1155] = -(in[1] * w[428]);
  const double t1305 = w[1156] = w[12] * w[247] - w[14] * w[422] + w[16] * w[526] - w[20] * w[612];
  const double t1306 = w[1157] = w[12] * w[248] + w[13] * w[247] - (w[14] * w[423] + w[15] * w[422]) + (w[16] * w[527] + w[17] * w[526]) - w[20] * w[613];
  const double t1307 = w[1158] = w[12] * w[249] + w[13] * w[248] - (w[14] * w[424] + w[15] * w[423] + in[1] * w[422]) + (w[16] * w[528] + w[17] * w[527]) - w[20] * w[614];
  const double t1308 = w[1159] = w[12] * w[250] + w[13] * w[249] - (w[14] * w[425] + w[15] * w[424] + in[1] * w[423]) + (w[16] * w[529] + w[17] * w[528]) - w[20] * w[615];
  const double t1309 = w[1160] = w[12] * w[251] + w[13] * w[250] - (w[14] * w[426] + w[15] * w[425] + in[1] * w[424]) + (w[16] * w[530] + w[17] * w[529]) - w[20] * w[616];
  const double t1310 = w[1161] = w[12] * w[252] + w[13] * w[251] - (w[14] * w[427] + w[15] * w[426] + in[1] * w[425]) + (w[16] * w[531] + w[17] * w[530]) - w[20] * w[617];
  const double t1311 = w[1162] = w[12] * w[253] + w[13] * w[252] - (w[14] * w[428] + w[15] * w[427] + in[1] * w[426]) + (w[16] * w[532] + w[17] * w[531]) - w[20] * w[618];
  const double t1312 = w[1163] = w[13] * w[253] - (w[15] * w[428] + in[1] * w[427]) + w[17] * w[532] - w[20] * w[619];
  const double t1313 = w[3] * w[686] + w[4] * w[685] + in[0] * w[684] - (w[5] * w[872] + w[6] * w[871]) + (w[7] * w[1017] + w[1023]) - w[10] * t1298 + w[11] * t1307;
  const double t1314 = w[3] * w[687] + w[4] * w[686] + in[0] * w[685] - (w[5] * w[873] + w[6] * w[872]) + (w[7] * w[1018] + w[1024]) - w[10] * t1299 + w[11] * t1308;
  const double t1315 = w[3] * w[688] + w[4] * w[687] + in[0] * w[686] - (w[5] * w[874] + w[6] * w[873]) + (w[7] * w[1019] + w[1025]) - w[10] * t1300 + w[11] * t1309;
  const double t1316 = w[3] * w[689] + w[4] * w[688] + in[0] * w[687] - (w[5] * w[875] + w[6] * w[874]) + (w[7] * w[1020] + w[1026]) - w[10] * t1301 + w[11] * t1310;
  const double t1317 = w[3] * w[690] + w[4] * w[689] + in[0] * w[688] - (w[5] * w[876] + w[6] * w[875]) + (w[7] * w[1021] + w[1027]) - w[10] * t1302 + w[11] * t1311;
  const double t1318 = -(w[3] * w[684] - w[5] * w[870] + w[7] * w[1015] - w[10] * t1296 + w[11] * t1305);
  const double t1319 = -(w[3] * w[685] + w[4] * w[684] - (w[5] * w[871] + w[6] * w[870]) + (w[7] * w[1016] + w[1022]) - w[10] * t1297 + w[11] * t1306);
  const double t1320 = -t1313;
  const double t1321 = -t1314;
  const double t1322 = -t1315;
  const double t1323 = -t1316;
  const double t1324 = -t1317;
  const double t1325 = -(w[3] * w[683] + w[4] * w[690] + in[0] * w[689] - w[6] * w[876] + (w[7] * w[1014] + w[1028]) - w[10] * t1303 + w[11] * t1312);
  const double t1326 = -(w[4] * w[683] + in[0] * w[690] + w[1029] - w[10] * t1295 + w[11] * t1304);
  const double t1327 = -(in[0] * w[683]);
  w[1164] = in[8] * t1318;
  w[1165] = in[8] * t1319 + in[10] * t1318;
  w[1166] = in[8] * t1320 + in[10] * t1319;
  w[1167] = in[8] * t1321 + in[10] * t1320;
  w[1168] = in[8] * t1322 + in[10] * t1321;
  w[1169] = in[8] * t1323 + in[10] * t1322;
  w[1170] = in[8] * t1324 + in[10] * t1323;
  w[1171] = in[8] * t1325 + in[10] * t1324;
  w[1172] = in[8] * t1326 + in[10] * t1325;
  w[1173] = in[8] * t1327 + in[10] * t1326;
  w[1174] = in[10] * t1327;
  w[1175] = in[0] * w[787];
  w[1176] = -(in[1] * w[934]);
  w[1177] = in[2] * w[498];
  const double t1342 = w[1178] = w[7] * w[219] - w[16] * w[388] + w[22] * w[492];
  const double t1343 = w[1179] = w[7] * w[220] + w[605] - (w[16] * w[389] + w[17] * w[388]) + (w[22] * w[493] + w[23] * w[492]);
  const double t1344 = w[1180] = w[7] * w[221] + w[606] - (w[16] * w[390] + w[17] * w[389]) + (w[22] * w[494] + w[23] * w[493] + in[2] * w[492]);
  const double t1345 = w[1181] = w[7] * w[222] + w[607] - (w[16] * w[391] + w[17] * w[390]) + (w[22] * w[495] + w[23] * w[494] + in[2] * w[493]);
  const double t1346 = w[1182] = w[7] * w[223] + w[608] - (w[16] * w[392] + w[17] * w[391]) + (w[22] * w[496] + w[23] * w[495] + in[2] * w[494]);
  const double t1347 = w[1183] = w[7] * w[224] + w[609] - (w[16] * w[393] + w[17] * w[392]) + (w[22] * w[497] + w[23] * w[496] + in[2] * w[495]);
  const double t1348 = w[1184] = w[7] * w[225] + w[610] - (w[16] * w[394] + w[17] * w[393]) + (w[22] * w[498] + w[23] * w[497] + in[2] * w[496]);
  const double t1349 = w[1185] = w[611] - w[17] * w[394] + (w[23] * w[498] + in[2] * w[497]);
  w[1186] = w[12] * w[789] - w[14] * w[935] + w[16] * w[1063] - w[21] * t1342;
  w[1187] = w[12] * w[790] + w[13] * w[789] - (w[14] * w[936] + w[15] * w[935]) + (w[16] * w[1064] + w[17] * w[1063]) - w[21] * t1343;
  w[1188] = w[12] * w[791] + w[13] * w[790] - (w[14] * w[937] + w[15] * w[936] + in[1] * w[935]) + (w[16] * w[1065] + w[17] * w[1064]) - w[21] * t1344;
  w[1189] = w[12] * w[792] + w[13] * w[791] - (w[14] * w[938] + w[15] * w[937] + in[1] * w[936]) + (w[16] * w[1066] + w[17] * w[1065]) - w[21] * t1345;
  w[1190] = w[12] * w[793] + w[13] * w[792] - (w[14] * w[939] + w[15] * w[938] + in[1] * w[937]) + (w[16] * w[1067] + w[17] * w[1066]) - w[21] * t1346;
  w[1191] = w[12] * w[794] + w[13] * w[793] - (w[14] * w[940] + w[15] * w[939] + in[1] * w[938]) + (w[16] * w[1068] + w[17] * w[1067]) - w[21] * t1347;
  w[1192] = w[12] * w[795] + w[13] * w[794] - (w[14] * w[941] + w[15] * w[940] + in[1] * w[939]) + (w[16] * w[1069] + w[17] * w[1068]) - w[21] * t1348;
  w[1193] = w[12] * w[788] + w[13] * w[795] - (w[14] * w[934] + w[15] * w[941] + in[1] * w[940]) + w[17] * w[1069] - w[21] * t1349;
}

[[gnu::noinline]] void tf_part9(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1358 = w[1194] = w[13] * w[788] - (w[15] * w[934] + in[1] * w[941]) - w[21] * w[1177];
  const double t1359 = w[1195] = -(in[1] * w[942]);
  const double t1360 = w[1196] = w[12] * w[797] - w[14] * w[943] + w[16] * w[1070] - w[20] * w[1178];
  const double t1361 = w[1197] = w[12] * w[798] + w[13] * w[797] - (w[14] * w[944] + w[15] * w[943]) + (w[16] * w[1071] + w[17] * w[1070]) - w[20] * w[1179];
  const double t1362 = w[1198] = w[12] * w[799] + w[13] * w[798] - (w[14] * w[945] + w[15] * w[944] + in[1] * w[943]) + (w[16] * w[1072] + w[17] * w[1071]) - w[20] * w[1180];
  const double t1363 = w[1199] = w[12] * w[800] + w[13] * w[799] - (w[14] * w[946] + w[15] * w[945] + in[1] * w[944]) + (w[16] * w[1073] + w[17] * w[1072]) - w[20] * w[1181];
  const double t1364 = w[1200] = w[12] * w[801] + w[13] * w[800] - (w[14] * w[947] + w[15] * w[946] + in[1] * w[945]) + (w[16] * w[1074] + w[17] * w[1073]) - w[20] * w[1182];
  const double t1365 = w[1201] = w[12] * w[802] + w[13] * w[801] - (w[14] * w[948] + w[15] * w[947] + in[1] * w[946]) + (w[16] * w[1075] + w[17] * w[1074]) - w[20] * w[1183];
  const double t1366 = w[1202] = w[12] * w[803] + w[13] * w[802] - (w[14] * w[949] + w[15] * w[948] + in[1] * w[947]) + (w[16] * w[1076] + w[17] * w[1075]) - w[20] * w[1184];
  const double t1367 = w[1203] = w[12] * w[796] + w[13] * w[803] - (w[14] * w[942] + w[15] * w[949] + in[1] * w[948]) + w[17] * w[1076] - w[20] * w[1185];
  const double t1368 = w[1204] = w[13] * w[796] - (w[15] * w[942] + in[1] * w[949]) - w[20] * w[1177];
  const double t1369 = w[3] * w[804] - w[5] * w[950] + w[7] * w[1077] - w[10] * w[1186] + w[11] * t1360;
  const double t1370 = w[3] * w[805] + w[4] * w[804] - (w[5] * w[951] + w[6] * w[950]) + (w[7] * w[1078] + w[1084]) - w[10] * w[1187] + w[11] * t1361;
  const double t1371 = w[3] * w[806] + w[4] * w[805] + in[0] * w[804] - (w[5] * w[952] + w[6] * w[951]) + (w[7] * w[1079] + w[1085]) - w[10] * w[1188] + w[11] * t1362;
  const double t1372 = w[3] * w[807] + w[4] * w[806] + in[0] * w[805] - (w[5] * w[953] + w[6] * w[952]) + (w[7] * w[1080] + w[1086]) - w[10] * w[1189] + w[11] * t1363;
  const double t1373 = w[3] * w[808] + w[4] * w[807] + in[0] * w[806] - (w[5] * w[954] + w[6] * w[953]) + (w[7] * w[1081] + w[1087]) - w[10] * w[1190] + w[11] * t1364;
  const double t1374 = w[3] * w[809] + w[4] * w[808] + in[0] * w[807] - (w[5] * w[955] + w[6] * w[954]) + (w[7] * w[1082] + w[1088]) - w[10] * w[1191] + w[11] * t1365;
  const double t1375 = w[3] * w[810] + w[4] * w[809] + in[0] * w[808] - (w[5] * w[956] + w[6] * w[955]) + (w[7] * w[1083] + w[1089]) - w[10] * w[1192] + w[11] * t1366;
  const double t1376 = w[3] * w[811] + w[4] * w[810] + in[0] * w[809] - (w[5] * w[957] + w[6] * w[956]) + (w[7] * w[1062] + w[1090]) - w[10] * w[1193] + w[11] * t1367;
  const double t1377 = w[3] * w[787] + w[4] * w[811] + in[0] * w[810] - w[6] * w[957] + w[1091] - w[10] * t1358 + w[11] * t1368;
  const double t1378 = w[4] * w[787] + in[0] * w[811] - w[10] * w[1176] + w[11] * t1359;
  w[1205] = in[9] * t1369;
  w[1206] = in[9] * t1370 + in[11] * t1369;
  w[1207] = in[9] * t1371 + in[11] * t1370;
  w[1208] = in[9] * t1372 + in[11] * t1371;
  w[1209] = in[9] * t1373 + in[11] * t1372;
  w[1210] = in[9] * t1374 + in[11] * t1373;
  w[1211] = in[9] * t1375 + in[11] * t1374;
  w[1212] = in[9] * t1376 + in[11] * t1375;
  w[1213] = in[9] * t1377 + in[11] * t1376;
  w[1214] = in[9] * t1378 + in[11] * t1377;
  w[1215] = in[9] * w[1175] + in[11] * t1378;
  w[1216] = in[11] * w[1175];
  w[1217] = in[0] * w[218];
  w[1218] = w[3] * w[254] - w[5] * w[429] + w[7] * w[533] - w[10] * w[620] + w[11] * w[629];
  w[1219] = w[3] * w[255] + w[4] * w[254] - (w[5] * w[430] + w[6] * w[429]) + (w[7] * w[534] + w[1130]) - w[10] * w[621] + w[11] * w[630];
  w[1220] = w[3] * w[256] + w[4] * w[255] + in[0] * w[254] - (w[5] * w[431] + w[6] * w[430]) + (w[7] * w[535] + w[1131]) - w[10] * w[622] + w[11] * w[631];
  w[1221] = w[3] * w[257] + w[4] * w[256] + in[0] * w[255] - (w[5] * w[432] + w[6] * w[431]) + (w[7] * w[536] + w[1132]) - w[10] * w[623] + w[11] * w[632];
  w[1222] = w[3] * w[258] + w[4] * w[257] + in[0] * w[256] - (w[5] * w[433] + w[6] * w[432]) + (w[7] * w[537] + w[1133]) - w[10] * w[624] + w[11] * w[633];
  w[1223] = w[3] * w[259] + w[4] * w[258] + in[0] * w[257] - (w[5] * w[434] + w[6] * w[433]) + (w[7] * w[538] + w[1134]) - w[10] * w[625] + w[11] * w[634];
  w[1224] = w[3] * w[260] + w[4] * w[259] + in[0] * w[258] - (w[5] * w[435] + w[6] * w[434]) + (w[7] * w[539] + w[1135]) - w[10] * w[626] + w[11] * w[635];
  w[1225] = w[3] * w[218] + w[4] * w[260] + in[0] * w[259] - (w[5] * w[381] + w[6] * w[435]) + w[1136] - w[10] * w[627] + w[11] * w[636];
  w[1226] = w[4] * w[218] + in[0] * w[260] - w[6] * w[381] - w[10] * w[604] + w[11] * w[628];
  const double t1401 = in[0] * w[691];
  const double t1402 = w[3] * w[694] + w[4] * w[693] + in[0] * w[692] - (w[5] * w[879] + w[6] * w[878]) + (w[7] * w[1033] + w[8] * w[1032]);
  const double t1403 = w[3] * w[695] + w[4] * w[694] + in[0] * w[693] - (w[5] * w[880] + w[6] * w[879]) + (w[7] * w[1034] + w[8] * w[1033]);
  const double t1404 = w[3] * w[696] + w[4] * w[695] + in[0] * w[694] - (w[5] * w[881] + w[6] * w[880]) + (w[7] * w[1035] + w[8] * w[1034]);
  const double t1405 = w[3] * w[697] + w[4] * w[696] + in[0] * w[695] - (w[5] * w[882] + w[6] * w[881]) + (w[7] * w[1036] + w[8] * w[1035]);
  const double t1406 = w[3] * w[698] + w[4] * w[697] + in[0] * w[696] - (w[5] * w[883] + w[6] * w[882]) + (w[7] * w[1037] + w[8] * w[1036]);
  const double t1407 = w[3] * w[699] + w[4] * w[698] + in[0] * w[697] - (w[5] * w[884] + w[6] * w[883]) + (w[7] * w[1038] + w[8] * w[1037]);
  const double t1408 = w[3] * w[700] + w[4] * w[699] + in[0] * w[698] - (w[5] * w[885] + w[6] * w[884]) + (w[7] * w[1039] + w[8] * w[1038]);
  const double t1409 = w[3] * w[693] + w[4] * w[692] - (w[5] * w[878] + w[6] * w[877]) + (w[7] * w[1032] + w[8] * w[1031]) - (w[9] * w[1148] + w[8] * w[1147]);
  const double t1410 = w[1227] = -(in[1] * w[444]);
  const double t1411 = w[12] * w[265] + w[13] * w[264] - (w[14] * w[447] + w[15] * w[446] + in[1] * w[445]) + (w[16] * w[559] + w[17] * w[558]);
  const double t1412 = w[12] * w[266] + w[13] * w[265] - (w[14] * w[448] + w[15] * w[447] + in[1] * w[446]) + (w[16] * w[560] + w[17] * w[559]);
  const double t1413 = w[12] * w[267] + w[13] * w[266] - (w[14] * w[449] + w[15] * w[448] + in[1] * w[447]) + (w[16] * w[561] + w[17] * w[560]);
  const double t1414 = w[12] * w[268] + w[13] * w[267] - (w[14] * w[450] + w[15] * w[449] + in[1] * w[448]) + (w[16] * w[562] + w[17] * w[561]);
  const double t1415 = w[12] * w[269] + w[13] * w[268] - (w[14] * w[451] + w[15] * w[450] + in[1] * w[449]) + (w[16] * w[563] + w[17] * w[562]);
  const double t1416 = w[12] * w[270] + w[13] * w[269] - (w[14] * w[452] + w[15] * w[451] + in[1] * w[450]) + (w[16] * w[564] + w[17] * w[563]);
  const double t1417 = w[1228] = w[13] * w[262] - (w[15] * w[444] + in[1] * w[452]) + w[17] * w[556];
  const double t1418 = w[1229] = w[12] * w[263] - w[14] * w[445] + w[16] * w[557] - w[18] * w[612];
  const double t1419 = w[1230] = w[12] * w[264] + w[13] * w[263] - (w[14] * w[446] + w[15] * w[445]) + (w[16] * w[558] + w[17] * w[557]) - (w[18] * w[613] + w[19] * w[612]);
  const double t1420 = w[1231] = t1411 - (w[18] * w[614] + w[19] * w[613]);
  const double t1421 = w[1232] = t1412 - (w[18] * w[615] + w[19] * w[614]);
  const double t1422 = w[1233] = t1413 - (w[18] * w[616] + w[19] * w[615]);
  const double t1423 = w[1234] = t1414 - (w[18] * w[617] + w[19] * w[616]);
  const double t1424 = w[1235] = t1415 - (w[18] * w[618] + w[19] * w[617]);
  const double t1425 = w[1236] = t1416 - (w[18] * w[619] + w[19] * w[618]);
  const double t1426 = w[1237] = w[12] * w[262] + w[13] * w[270] - (w[14] * w[444] + w[15] * w[452] + in[1] * w[451]) + (w[16] * w[556] + w[17] * w[564]) - w[19] * w[619];
  const double t1427 = w[3] * w[692] - w[5] * w[877] + w[7] * w[1031] - w[9] * w[1147] + w[11] * t1418;
  const double t1428 = t1409 + w[11] * t1419;
  const double t1429 = t1402 - (w[9] * w[1149] + w[8] * w[1148]) + w[11] * t1420;
  const double t1430 = t1403 - (w[9] * w[1150] + w[8] * w[1149]) + w[11] * t1421;
  const double t1431 = t1404 - (w[9] * w[1151] + w[8] * w[1150]) + w[11] * t1422;
  const double t1432 = t1405 - (w[9] * w[1152] + w[8] * w[1151]) + w[11] * t1423;
  const double t1433 = t1406 - (w[9] * w[1153] + w[8] * w[1152]) + w[11] * t1424;
  const double t1434 = t1407 - (w[9] * w[1154] + w[8] * w[1153]) + w[11] * t1425;
  const double t1435 = t1408 - (w[9] * w[1146] + w[8] * w[1154]) + w[11] * t1426;
  const double t1436 = w[3] * w[691] + w[4] * w[700] + in[0] * w[699] - w[6] * w[885] + (w[7] * w[1030] + w[8] * w[1039]) - w[8] * w[1146] + w[11] * t1417;
  const double t1437 = w[4] * w[691] + in[0] * w[700] + w[8] * w[1030] + w[11] * t1410;
  w[1238] = in[8] * t1427;
  w[1239] = in[8] * t1428 + in[10] * t1427;
  w[1240] = in[8] * t1429 + in[10] * t1428;
  w[1241] = in[8] * t1430 + in[10] * t1429;
  w[1242] = in[8] * t1431 + in[10] * t1430;
  w[1243] = in[8] * t1432 + in[10] * t1431;
  w[1244] = in[8] * t1433 + in[10] * t1432;
  w[1245] = in[8] * t1434 + in[10] * t1433;
  w[1246] = in[8] * t1435 + in[10] * t1434;
  w[1247] = in[8] * t1436 + in[10] * t1435;
  w[1248] = in[8] * t1437 + in[10] * t1436;
  w[1249] = in[8] * t1401 + in[10] * t1437;
  w[1250] = in[10] * t1401;
  w[1251] = w[3] * w[824] + w[4] * w[823] + in[0] * w[822] - (w[5] * w[969] + w[6] * w[968]) + (w[7] * w[1103] + w[8] * w[1102]);
  w[1252] = w[3] * w[825] + w[4] * w[824] + in[0] * w[823] - (w[5] * w[970] + w[6] * w[969]) + (w[7] * w[1104] + w[8] * w[1103]);
  w[1253] = w[3] * w[826] + w[4] * w[825] + in[0] * w[824] - (w[5] * w[971] + w[6] * w[970]) + (w[7] * w[1105] + w[8] * w[1104]);
  w[1254] = w[3] * w[827] + w[4] * w[826] + in[0] * w[825] - (w[5] * w[972] + w[6] * w[971]) + (w[7] * w[1106] + w[8] * w[1105]);
  w[1255] = w[3] * w[828] + w[4] * w[827] + in[0] * w[826] - (w[5] * w[973] + w[6] * w[972]) + (w[7] * w[1107] + w[8] * w[1106]);
  w[1256] = w[3] * w[829] + w[4] * w[828] + in[0] * w[827] - (w[5] * w[974] + w[6] * w[973]) + (w[7] * w[1108] + w[8] * w[1107]);
  w[1257] = w[3] * w[830] + w[4] * w[829] + in[0] * w[828] - (w[5] * w[975] + w[6] * w[974]) + (w[7] * w[1092] + w[8] * w[1108]);
  w[1258] = w[3] * w[823] + w[4] * w[822] - (w[5] * w[968] + w[6] * w[967]) + (w[7] * w[1102] + w[8] * w[1101]) - (w[9] * w[1187] + w[8] * w[1186]);
  w[1259] = -(in[1] * w[966]);
  const double t1460 = w[12] * w[815] + w[13] * w[814] - (w[14] * w[960] + w[15] * w[959] + in[1] * w[958]) + (w[16] * w[1095] + w[17] * w[1094]);
  w[1260] = w[12] * w[816] + w[13] * w[815] - (w[14] * w[961] + w[15] * w[960] + in[1] * w[959]) + (w[16] * w[1096] + w[17] * w[1095]);
  w[1261] = w[12] * w[817] + w[13] * w[816] - (w[14] * w[962] + w[15] * w[961] + in[1] * w[960]) + (w[16] * w[1097] + w[17] * w[1096]);
  w[1262] = w[12] * w[818] + w[13] * w[817] - (w[14] * w[963] + w[15] * w[962] + in[1] * w[961]) + (w[16] * w[1098] + w[17] * w[1097]);
  w[1263] = w[12] * w[819] + w[13] * w[818] - (w[14] * w[964] + w[15] * w[963] + in[1] * w[962]) + (w[16] * w[1099] + w[17] * w[1098]);
  w[1264] = w[12] * w[820] + w[13] * w[819] - (w[14] * w[965] + w[15] * w[964] + in[1] * w[963]) + (w[16] * w[1100] + w[17] * w[1099]);
  w[1265] = w[12] * w[813] - w[14] * w[958] + w[16] * w[1093] - w[18] * w[1178];
  w[1266] = w[12] * w[814] + w[13] * w[813] - (w[14] * w[959] + w[15] * w[958]) + (w[16] * w[1094] + w[17] * w[1093]) - (w[18] * w[1179] + w[19] * w[1178]);
  w[1267] = t1460 - (w[18] * w[1180] + w[19] * w[1179]);
}

[[gnu::noinline]] void tf_part10(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t1469 = w[1260] - (w[18] * w[1181] + w[19] * w[1180]);
  const double t1470 = w[1261] - (w[18] * w[1182] + w[19] * w[1181]);
  const double t1471 = w[1262] - (w[18] * w[1183] + w[19] * w[1182]);
  const double t1472 = w[1263] - (w[18] * w[1184] + w[19] * w[1183]);
  const double t1473 = w[1264] - (w[18] * w[1185] + w[19] * w[1184]);
  const double t1474 = w[12] * w[821] + w[13] * w[820] - (w[14] * w[966] + w[15] * w[965] + in[1] * w[964]) + w[17] * w[1100] - (w[18] * w[1177] + w[19] * w[1185]);
  const double t1475 = w[13] * w[821] - (w[15] * w[966] + in[1] * w[965]) - w[19] * w[1177];
  const double t1476 = -(w[3] * w[822] - w[5] * w[967] + w[7] * w[1101] - w[9] * w[1186] + w[11] * w[1265]);
  const double t1477 = -(w[1258] + w[11] * w[1266]);
  const double t1478 = -(w[1251] - (w[9] * w[1188] + w[8] * w[1187]) + w[11] * w[1267]);
  const double t1479 = -(w[1252] - (w[9] * w[1189] + w[8] * w[1188]) + w[11] * t1469);
  const double t1480 = -(w[1253] - (w[9] * w[1190] + w[8] * w[1189]) + w[11] * t1470);
  const double t1481 = -(w[1254] - (w[9] * w[1191] + w[8] * w[1190]) + w[11] * t1471);
  const double t1482 = -(w[1255] - (w[9] * w[1192] + w[8] * w[1191]) + w[11] * t1472);
  const double t1483 = -(w[1256] - (w[9] * w[1193] + w[8] * w[1192]) + w[11] * t1473);
  const double t1484 = -(w[1257] - (w[9] * w[1194] + w[8] * w[1193]) + w[11] * t1474);
  const double t1485 = -(w[3] * w[812] + w[4] * w[830] + in[0] * w[829] - w[6] * w[975] + w[8] * w[1092] - (w[9] * w[1176] + w[8] * w[1194]) + w[11] * t1475);
  const double t1486 = -(w[4] * w[812] + in[0] * w[830] - w[8] * w[1176] + w[11] * w[1259]);
  const double t1487 = -(in[0] * w[812]);
  w[1268] = in[9] * t1476;
  w[1269] = in[9] * t1477 + in[11] * t1476;
  w[1270] = in[9] * t1478 + in[11] * t1477;
  w[1271] = in[9] * t1479 + in[11] * t1478;
  w[1272] = in[9] * t1480 + in[11] * t1479;
  w[1273] = in[9] * t1481 + in[11] * t1480;
  w[1274] = in[9] * t1482 + in[11] * t1481;
  w[1275] = in[9] * t1483 + in[11] * t1482;
  w[1276] = in[9] * t1484 + in[11] * t1483;
  w[1277] = in[9] * t1485 + in[11] * t1484;
  w[1278] = in[9] * t1486 + in[11] * t1485;
  w[1279] = in[9] * t1487 + in[11] * t1486;
  w[1280] = in[11] * t1487;
  const double t1501 = w[3] * w[273] + w[4] * w[272] + in[0] * w[271] - (w[5] * w[455] + w[6] * w[454]) + (w[7] * w[567] + w[8] * w[566]);
  const double t1502 = w[3] * w[274] + w[4] * w[273] + in[0] * w[272] - (w[5] * w[456] + w[6] * w[455]) + (w[7] * w[568] + w[8] * w[567]);
  const double t1503 = w[3] * w[275] + w[4] * w[274] + in[0] * w[273] - (w[5] * w[457] + w[6] * w[456]) + (w[7] * w[569] + w[8] * w[568]);
  const double t1504 = w[3] * w[276] + w[4] * w[275] + in[0] * w[274] - (w[5] * w[458] + w[6] * w[457]) + (w[7] * w[570] + w[8] * w[569]);
  const double t1505 = w[3] * w[277] + w[4] * w[276] + in[0] * w[275] - (w[5] * w[459] + w[6] * w[458]) + (w[7] * w[571] + w[8] * w[570]);
  const double t1506 = w[3] * w[278] + w[4] * w[277] + in[0] * w[276] - (w[5] * w[460] + w[6] * w[459]) + (w[7] * w[572] + w[8] * w[571]);
  const double t1507 = w[3] * w[279] + w[4] * w[278] + in[0] * w[277] - (w[5] * w[461] + w[6] * w[460]) + (w[7] * w[573] + w[8] * w[572]);
  const double t1508 = w[3] * w[272] + w[4] * w[271] - (w[5] * w[454] + w[6] * w[453]) + (w[7] * w[566] + w[8] * w[565]) - (w[9] * w[621] + w[8] * w[620]);
  w[1281] = -(w[3] * w[271] - w[5] * w[453] + w[7] * w[565] - w[9] * w[620] + w[11] * w[639]);
  w[1282] = -(t1508 + w[11] * w[640]);
  w[1283] = -(t1501 - (w[9] * w[622] + w[8] * w[621]) + w[11] * w[641]);
  w[1284] = -(t1502 - (w[9] * w[623] + w[8] * w[622]) + w[11] * w[642]);
  w[1285] = -(t1503 - (w[9] * w[624] + w[8] * w[623]) + w[11] * w[643]);
  w[1286] = -(t1504 - (w[9] * w[625] + w[8] * w[624]) + w[11] * w[644]);
  w[1287] = -(t1505 - (w[9] * w[626] + w[8] * w[625]) + w[11] * w[645]);
  w[1288] = -(t1506 - (w[9] * w[627] + w[8] * w[626]) + w[11] * w[646]);
  w[1289] = -(t1507 - (w[9] * w[604] + w[8] * w[627]) + w[11] * w[647]);
  w[1290] = -(w[3] * w[261] + w[4] * w[279] + in[0] * w[278] - (w[5] * w[436] + w[6] * w[461]) + w[8] * w[573] - w[8] * w[604] + w[11] * w[648]);
  w[1291] = -(w[4] * w[261] + in[0] * w[279] - w[6] * w[436] + w[11] * w[638]);
  w[1292] = -(in[0] * w[261]);
  const double t1521 = w[3] * w[704] + w[4] * w[703] + in[0] * w[702] - (w[5] * w[888] + w[6] * w[887]) + (w[7] * w[1043] + w[8] * w[1042]);
  const double t1522 = w[3] * w[705] + w[4] * w[704] + in[0] * w[703] - (w[5] * w[889] + w[6] * w[888]) + (w[7] * w[1044] + w[8] * w[1043]);
  const double t1523 = w[3] * w[706] + w[4] * w[705] + in[0] * w[704] - (w[5] * w[890] + w[6] * w[889]) + (w[7] * w[1045] + w[8] * w[1044]);
  const double t1524 = w[3] * w[707] + w[4] * w[706] + in[0] * w[705] - (w[5] * w[891] + w[6] * w[890]) + (w[7] * w[1046] + w[8] * w[1045]);
  const double t1525 = w[3] * w[708] + w[4] * w[707] + in[0] * w[706] - (w[5] * w[892] + w[6] * w[891]) + (w[7] * w[1047] + w[8] * w[1046]);
  const double t1526 = w[3] * w[709] + w[4] * w[708] + in[0] * w[707] - (w[5] * w[893] + w[6] * w[892]) + (w[7] * w[1048] + w[8] * w[1047]);
  const double t1527 = w[3] * w[710] + w[4] * w[709] + in[0] * w[708] - (w[5] * w[894] + w[6] * w[893]) + (w[7] * w[1049] + w[8] * w[1048]);
  const double t1528 = w[3] * w[703] + w[4] * w[702] - (w[5] * w[887] + w[6] * w[886]) + (w[7] * w[1042] + w[8] * w[1041]) - (w[9] * w[1157] + w[8] * w[1156]);
  const double t1529 = -(w[3] * w[702] - w[5] * w[886] + w[7] * w[1041] - w[9] * w[1156] + w[10] * w[1229]);
  const double t1530 = -(t1528 + w[10] * w[1230]);
  const double t1531 = -(t1521 - (w[9] * w[1158] + w[8] * w[1157]) + w[10] * w[1231]);
  const double t1532 = -(t1522 - (w[9] * w[1159] + w[8] * w[1158]) + w[10] * w[1232]);
  const double t1533 = -(t1523 - (w[9] * w[1160] + w[8] * w[1159]) + w[10] * w[1233]);
  const double t1534 = -(t1524 - (w[9] * w[1161] + w[8] * w[1160]) + w[10] * w[1234]);
  const double t1535 = -(t1525 - (w[9] * w[1162] + w[8] * w[1161]) + w[10] * w[1235]);
  const double t1536 = -(t1526 - (w[9] * w[1163] + w[8] * w[1162]) + w[10] * w[1236]);
  const double t1537 = -(t1527 - (w[9] * w[1155] + w[8] * w[1163]) + w[10] * w[1237]);
  const double t1538 = -(w[3] * w[701] + w[4] * w[710] + in[0] * w[709] - w[6] * w[894] + (w[7] * w[1040] + w[8] * w[1049]) - w[8] * w[1155] + w[10] * w[1228]);
  const double t1539 = -(w[4] * w[701] + in[0] * w[710] + w[8] * w[1040] + w[10] * w[1227]);
  const double t1540 = -(in[0] * w[701]);
  w[1293] = in[8] * t1529;
  w[1294] = in[8] * t1530 + in[10] * t1529;
  w[1295] = in[8] * t1531 + in[10] * t1530;
  w[1296] = in[8] * t1532 + in[10] * t1531;
  w[1297] = in[8] * t1533 + in[10] * t1532;
  w[1298] = in[8] * t1534 + in[10] * t1533;
  w[1299] = in[8] * t1535 + in[10] * t1534;
  w[1300] = in[8] * t1536 + in[10] * t1535;
  w[1301] = in[8] * t1537 + in[10] * t1536;
  w[1302] = in[8] * t1538 + in[10] * t1537;
  w[1303] = in[8] * t1539 + in[10] * t1538;
  w[1304] = in[8] * t1540 + in[10] * t1539;
  w[1305] = in[10] * t1540;
  const double t1554 = in[0] * w[831];
  const double t1555 = w[3] * w[834] + w[4] * w[833] + in[0] * w[832] - (w[5] * w[979] + w[6] * w[978]) + (w[7] * w[1112] + w[8] * w[1111]);
  const double t1556 = w[3] * w[835] + w[4] * w[834] + in[0] * w[833] - (w[5] * w[980] + w[6] * w[979]) + (w[7] * w[1113] + w[8] * w[1112]);
  const double t1557 = w[3] * w[836] + w[4] * w[835] + in[0] * w[834] - (w[5] * w[981] + w[6] * w[980]) + (w[7] * w[1114] + w[8] * w[1113]);
  const double t1558 = w[3] * w[837] + w[4] * w[836] + in[0] * w[835] - (w[5] * w[982] + w[6] * w[981]) + (w[7] * w[1115] + w[8] * w[1114]);
  const double t1559 = w[3] * w[838] + w[4] * w[837] + in[0] * w[836] - (w[5] * w[983] + w[6] * w[982]) + (w[7] * w[1116] + w[8] * w[1115]);
  const double t1560 = w[3] * w[839] + w[4] * w[838] + in[0] * w[837] - (w[5] * w[984] + w[6] * w[983]) + (w[7] * w[1117] + w[8] * w[1116]);
  const double t1561 = w[3] * w[840] + w[4] * w[839] + in[0] * w[838] - (w[5] * w[985] + w[6] * w[984]) + (w[7] * w[1109] + w[8] * w[1117]);
  const double t1562 = w[3] * w[833] + w[4] * w[832] - (w[5] * w[978] + w[6] * w[977]) + (w[7] * w[1111] + w[8] * w[1110]) - (w[9] * w[1197] + w[8] * w[1196]);
  const double t1563 = w[3] * w[832] - w[5] * w[977] + w[7] * w[1110] - w[9] * w[1196] + w[10] * w[1265];
  const double t1564 = t1562 + w[10] * w[1266];
  const double t1565 = t1555 - (w[9] * w[1198] + w[8] * w[1197]) + w[10] * w[1267];
  const double t1566 = t1556 - (w[9] * w[1199] + w[8] * w[1198]) + w[10] * t1469;
  const double t1567 = t1557 - (w[9] * w[1200] + w[8] * w[1199]) + w[10] * t1470;
  const double t1568 = t1558 - (w[9] * w[1201] + w[8] * w[1200]) + w[10] * t1471;
  const double t1569 = t1559 - (w[9] * w[1202] + w[8] * w[1201]) + w[10] * t1472;
  const double t1570 = t1560 - (w[9] * w[1203] + w[8] * w[1202]) + w[10] * t1473;
  const double t1571 = t1561 - (w[9] * w[1204] + w[8] * w[1203]) + w[10] * t1474;
  const double t1572 = w[3] * w[831] + w[4] * w[840] + in[0] * w[839] - w[6] * w[985] + w[8] * w[1109] - (w[9] * w[1195] + w[8] * w[1204]) + w[10] * t1475;
  const double t1573 = w[4] * w[831] + in[0] * w[840] - w[8] * w[1195] + w[10] * w[1259];
  w[1306] = in[9] * t1563;
  w[1307] = in[9] * t1564 + in[11] * t1563;
  w[1308] = in[9] * t1565 + in[11] * t1564;
  w[1309] = in[9] * t1566 + in[11] * t1565;
  w[1310] = in[9] * t1567 + in[11] * t1566;
  w[1311] = in[9] * t1568 + in[11] * t1567;
  w[1312] = in[9] * t1569 + in[11] * t1568;
  w[1313] = in[9] * t1570 + in[11] * t1569;
  w[1314] = in[9] * t1571 + in[11] * t1570;
  w[1315] = in[9] * t1572 + in[11] * t1571;
  w[1316] = in[9] * t1573 + in[11] * t1572;
  w[1317] = in[9] * t1554 + in[11] * t1573;
  w[1318] = in[11] * t1554;
  w[1319] = in[0] * w[280];
  const double t1588 = w[3] * w[283] + w[4] * w[282] + in[0] * w[281] - (w[5] * w[465] + w[6] * w[464]) + (w[7] * w[585] + w[8] * w[584]);
  const double t1589 = w[3] * w[284] + w[4] * w[283] + in[0] * w[282] - (w[5] * w[466] + w[6] * w[465]) + (w[7] * w[586] + w[8] * w[585]);
  const double t1590 = w[3] * w[285] + w[4] * w[284] + in[0] * w[283] - (w[5] * w[467] + w[6] * w[466]) + (w[7] * w[587] + w[8] * w[586]);
  const double t1591 = w[3] * w[286] + w[4] * w[285] + in[0] * w[284] - (w[5] * w[468] + w[6] * w[467]) + (w[7] * w[588] + w[8] * w[587]);
  const double t1592 = w[3] * w[287] + w[4] * w[286] + in[0] * w[285] - (w[5] * w[469] + w[6] * w[468]) + (w[7] * w[589] + w[8] * w[588]);
  const double t1593 = w[3] * w[288] + w[4] * w[287] + in[0] * w[286] - (w[5] * w[470] + w[6] * w[469]) + (w[7] * w[590] + w[8] * w[589]);
  const double t1594 = w[3] * w[289] + w[4] * w[288] + in[0] * w[287] - (w[5] * w[471] + w[6] * w[470]) + (w[7] * w[591] + w[8] * w[590]);
  const double t1595 = w[3] * w[282] + w[4] * w[281] - (w[5] * w[464] + w[6] * w[463]) + (w[7] * w[584] + w[8] * w[583]) - (w[9] * w[630] + w[8] * w[629]);
  w[1320] = w[3] * w[281] - w[5] * w[463] + w[7] * w[583] - w[9] * w[629] + w[10] * w[639];
  w[1321] = t1595 + w[10] * w[640];
  w[1322] = t1588 - (w[9] * w[631] + w[8] * w[630]) + w[10] * w[641];
  w[1323] = t1589 - (w[9] * w[632] + w[8] * w[631]) + w[10] * w[642];
  w[1324] = t1590 - (w[9] * w[633] + w[8] * w[632]) + w[10] * w[643];
  w[1325] = t1591 - (w[9] * w[634] + w[8] * w[633]) + w[10] * w[644];
  w[1326] = t1592 - (w[9] * w[635] + w[8] * w[634]) + w[10] * w[645];
  w[1327] = t1593 - (w[9] * w[636] + w[8] * w[635]) + w[10] * w[646];
  w[1328] = t1594 - (w[9] * w[628] + w[8] * w[636]) + w[10] * w[647];
  w[1329] = w[3] * w[280] + w[4] * w[289] + in[0] * w[288] - (w[5] * w[462] + w[6] * w[471]) + w[8] * w[591] - w[8] * w[628] + w[10] * w[648];
  w[1330] = w[4] * w[280] + in[0] * w[289] - w[6] * w[462] + w[10] * w[638];
  w[1331] = w[711] * -1.0;
  w[1332] = w[712] * -1.0;
  w[1333] = w[713] * -1.0;
  w[1334] = w[714] * -1.0;
  w[1335] = w[715] * -1.0;
  w[1336] = w[716] * -1.0;
  w[1337] = w[717] * -1.0;
  w[1338] = w[718] * -1.0;
  w[1339] = w[719] * -1.0;
  w[1340] = w[720] * -1.0;
  w[1341] = w[721] * -1.0;
}

[[gnu::noinline]] void tf_part11(const double* in, double* out, double* w) noexcept {
  const double t1618 = w[1331] + w[895] * w[0] + w[1050];
  const double t1619 = w[1332] + w[896] * w[0] + w[1051];
  const double t1620 = w[1333] + w[897] * w[0] + w[1052];
  const double t1621 = w[1334] + w[898] * w[0] + w[1053];
  const double t1622 = w[1335] + w[899] * w[0] + w[1054];
  const double t1623 = w[1336] + w[900] * w[0] + w[1055];
  const double t1624 = w[1337] + w[901] * w[0] + w[1056];
  const double t1625 = w[1338] + w[902] * w[0] + w[1057];
  const double t1626 = w[1339] + w[903] * w[0] + w[1058];
  const double t1627 = w[1340] + w[904] * w[0] + w[1059];
  const double t1628 = w[1341] + w[905] * w[0] + w[1060];
  const double t1629 = w[1331] + w[895] * in[5] + w[1164];
  const double t1630 = w[1332] + w[896] * in[5] + w[1165];
  const double t1631 = w[1333] + w[897] * in[5] + w[1166];
  const double t1632 = w[1334] + w[898] * in[5] + w[1167];
  const double t1633 = w[1335] + w[899] * in[5] + w[1168];
  const double t1634 = w[1336] + w[900] * in[5] + w[1169];
  const double t1635 = w[1337] + w[901] * in[5] + w[1170];
  const double t1636 = w[1338] + w[902] * in[5] + w[1171];
  const double t1637 = w[1339] + w[903] * in[5] + w[1172];
  const double t1638 = w[1340] + w[904] * in[5] + w[1173];
  const double t1639 = w[1341] + w[905] * in[5] + w[1174];
  const double t1640 = w[654] - w[1050];
  const double t1641 = w[655] - w[1051];
  const double t1642 = w[656] - w[1052];
  const double t1643 = w[657] - w[1053];
  const double t1644 = w[658] - w[1054];
  const double t1645 = w[659] - w[1055];
  const double t1646 = w[660] - w[1056];
  const double t1647 = w[661] - w[1057];
  const double t1648 = w[662] - w[1058];
  const double t1649 = w[663] - w[1059];
  const double t1650 = w[664] - w[1060];
  const double t1651 = w[665] - w[1061];
  const double t1652 = -w[1164];
  const double t1653 = -w[1165];
  const double t1654 = -w[1166];
  const double t1655 = -w[1167];
  const double t1656 = -w[1168];
  const double t1657 = -w[1169];
  const double t1658 = -w[1170];
  const double t1659 = -w[1171];
  const double t1660 = -w[1172];
  const double t1661 = -w[1173];
  const double t1662 = -w[1174];
  const double t1663 = w[841] * -1.0;
  const double t1664 = w[842] * -1.0;
  const double t1665 = w[843] * -1.0;
  const double t1666 = w[844] * -1.0;
  const double t1667 = w[845] * -1.0;
  const double t1668 = w[846] * -1.0;
  const double t1669 = w[847] * -1.0;
  const double t1670 = w[848] * -1.0;
  const double t1671 = w[849] * -1.0;
  const double t1672 = w[850] * -1.0;
  const double t1673 = w[851] * -1.0;
  const double t1674 = t1663 + w[992] * w[0] + w[1118];
  const double t1675 = t1664 + w[993] * w[0] + w[1119];
  const double t1676 = t1665 + w[994] * w[0] + w[1120];
  const double t1677 = t1666 + w[995] * w[0] + w[1121];
  const double t1678 = t1667 + w[996] * w[0] + w[1122];
  const double t1679 = t1668 + w[997] * w[0] + w[1123];
  const double t1680 = t1669 + w[998] * w[0] + w[1124];
  const double t1681 = t1670 + w[999] * w[0] + w[1125];
  const double t1682 = t1671 + w[1000] * w[0] + w[1126];
  const double t1683 = t1672 + w[1001] * w[0] + w[1127];
  const double t1684 = t1673 + w[1002] * w[0] + w[1128];
  const double t1685 = t1663 + w[992] * in[5] + w[1205];
  const double t1686 = t1664 + w[993] * in[5] + w[1206];
  const double t1687 = t1665 + w[994] * in[5] + w[1207];
  const double t1688 = t1666 + w[995] * in[5] + w[1208];
  const double t1689 = t1667 + w[996] * in[5] + w[1209];
  const double t1690 = t1668 + w[997] * in[5] + w[1210];
  const double t1691 = t1669 + w[998] * in[5] + w[1211];
  const double t1692 = t1670 + w[999] * in[5] + w[1212];
  const double t1693 = t1671 + w[1000] * in[5] + w[1213];
  const double t1694 = t1672 + w[1001] * in[5] + w[1214];
  const double t1695 = t1673 + w[1002] * in[5] + w[1215];
  const double t1696 = -w[1118];
  const double t1697 = -w[1119];
  const double t1698 = -w[1120];
  const double t1699 = -w[1121];
  const double t1700 = -w[1122];
  const double t1701 = -w[1123];
  const double t1702 = -w[1124];
  const double t1703 = -w[1125];
  const double t1704 = -w[1126];
  const double t1705 = -w[1127];
  const double t1706 = -w[1128];
  const double t1707 = w[654] - w[1205];
  const double t1708 = w[655] - w[1206];
  const double t1709 = w[656] - w[1207];
  const double t1710 = w[657] - w[1208];
  const double t1711 = w[658] - w[1209];
  const double t1712 = w[659] - w[1210];
  const double t1713 = w[660] - w[1211];
  const double t1714 = w[661] - w[1212];
  const double t1715 = w[662] - w[1213];
  const double t1716 = w[663] - w[1214];
  const double t1717 = w[664] - w[1215];
  const double t1718 = w[665] - w[1216];
  const double t1719 = w[852] * -1.0;
  const double t1720 = w[853] * -1.0;
  const double t1721 = w[854] * -1.0;
  const double t1722 = w[855] * -1.0;
  const double t1723 = w[856] * -1.0;
  const double t1724 = w[857] * -1.0;
  const double t1725 = w[858] * -1.0;
  const double t1726 = w[859] * -1.0;
  const double t1727 = w[860] * -1.0;
  const double t1728 = w[861] * -1.0;
  const double t1729 = w[1003] * w[0];
  const double t1730 = t1719 + w[1004] * w[0] + -w[1137];
  const double t1731 = t1720 + w[1005] * w[0] + -w[1138];
  const double t1732 = t1721 + w[1006] * w[0] + -w[1139];
  const double t1733 = t1722 + w[1007] * w[0] + -w[1140];
  const double t1734 = t1723 + w[1008] * w[0] + -w[1141];
  const double t1735 = t1724 + w[1009] * w[0] + -w[1142];
  const double t1736 = t1725 + w[1010] * w[0] + -w[1143];
  const double t1737 = t1726 + w[1011] * w[0] + -w[1144];
  const double t1738 = t1727 + w[1012] * w[0] + -w[1145];
  const double t1739 = t1728 + w[1013] * w[0] + -w[1129];
  const double t1740 = w[1003] * in[5];
  const double t1741 = t1719 + w[1004] * in[5] + w[1218];
  const double t1742 = t1720 + w[1005] * in[5] + w[1219];
  const double t1743 = t1721 + w[1006] * in[5] + w[1220];
  const double t1744 = t1722 + w[1007] * in[5] + w[1221];
  const double t1745 = t1723 + w[1008] * in[5] + w[1222];
  const double t1746 = t1724 + w[1009] * in[5] + w[1223];
  const double t1747 = t1725 + w[1010] * in[5] + w[1224];
  const double t1748 = t1726 + w[1011] * in[5] + w[1225];
  const double t1749 = t1727 + w[1012] * in[5] + w[1226];
  const double t1750 = t1728 + w[1013] * in[5] + w[1217];
  const double t1751 = -w[1218];
  const double t1752 = -w[1219];
  const double t1753 = -w[1220];
  const double t1754 = -w[1221];
  const double t1755 = -w[1222];
  const double t1756 = -w[1223];
  const double t1757 = -w[1224];
  const double t1758 = -w[1225];
  const double t1759 = -w[1226];
  const double t1760 = -w[1217];
  out[0] = w[654];
  out[1] = w[655];
  out[2] = w[656];
  out[3] = w[657];
  out[4] = w[658];
  out[5] = w[659];
  out[6] = w[660];
  out[7] = w[661];
  out[8] = w[662];
  out[9] = w[663];
  out[10] = w[664];
  out[11] = w[665];
  out[12] = w[300];
  out[13] = w[711];
  out[14] = w[712];
  out[15] = w[713];
  out[16] = w[714];
  out[17] = w[715];
  out[18] = w[716];
  out[19] = w[717];
  out[20] = w[718];
  out[21] = w[719];
  out[22] = w[720];
  out[23] = w[721];
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = w[841];
  out[28] = w[842];
  out[29] = w[843];
  out[30] = w[844];
  out[31] = w[845];
  out[32] = w[846];
  out[33] = w[847];
  out[34] = w[848];
  out[35] = w[849];
  out[36] = w[850];
  out[37] = w[851];
  out[38] = 0.0;
  out[39] = 0.0;
  out[40] = 0.0;
  out[41] = w[852];
  out[42] = w[853];
  out[43] = w[854];
  out[44] = w[855];
  out[45] = w[856];
  out[46] = w[857];
  out[47] = w[858];
  out[48] = w[859];
  out[49] = w[860];
  out[50] = w[861];
  out[51] = 0.0;
  out[52] = 0.0;
  out[53] = 0.0;
  out[54] = 0.0;
  out[55] = w[895];
  out[56] = w[896];
  out[57] = w[897];
  out[58] = w[898];
  out[59] = w[899];
  out[60] = w[900];
  out[61] = w[901];
  out[62] = w[902];
  out[63] = w[903];
  out[64] = w[904];
  out[65] = w[905];
  out[66] = 0.0;
  out[67] = 0.0;
  out[68] = 0.0;
  out[69] = w[992];
  out[70] = w[993];
  out[71] = w[994];
  out[72] = w[995];
  out[73] = w[996];
  out[74] = w[997];
  out[75] = w[998];
  out[76] = w[999];
  out[77] = w[1000];
  out[78] = w[1001];
  out[79] = w[1002];
  out[80] = 0.0;
  out[81] = 0.0;
  out[82] = 0.0;
  out[83] = w[1004];
  out[84] = w[1005];
  out[85] = w[1006];
  out[86] = w[1007];
  out[87] = w[1008];
  out[88] = w[1009];
  out[89] = w[1010];
  out[90] = w[1011];
  out[91] = w[1012];
  out[92] = w[1013];
  out[93] = w[1003];
  out[94] = 0.0;
  out[95] = 0.0;
  out[96] = 0.0;
  out[97] = 0.0;
  out[98] = 0.0;
  out[99] = w[711];
  out[100] = w[712];
  out[101] = w[713];
  out[102] = w[714];
  out[103] = w[715];
  out[104] = w[716];
  out[105] = w[717];
  out[106] = w[718];
  out[107] = w[719];
  out[108] = w[720];
  out[109] = w[721];
  out[110] = 0.0;
  out[111] = 0.0;
  out[112] = 0.0;
  out[113] = w[841];
  out[114] = w[842];
  out[115] = w[843];
  out[116] = w[844];
  out[117] = w[845];
  out[118] = w[846];
  out[119] = w[847];
  out[120] = w[848];
  out[121] = w[849];
  out[122] = w[850];
  out[123] = w[851];
  out[124] = 0.0;
  out[125] = 0.0;
  out[126] = 0.0;
  out[127] = w[852];
  out[128] = w[853];
  out[129] = w[854];
  out[130] = w[855];
  out[131] = w[856];
  out[132] = w[857];
  out[133] = w[858];
  out[134] = w[859];
  out[135] = w[860];
  out[136] = w[861];
  out[137] = 0.0;
  out[138] = 0.0;
  out[139] = t1618;
  out[140] = t1619;
  out[141] = t1620;
  out[142] = t1621;
  out[143] = t1622;
  out[144] = t1623;
  out[145] = t1624;
  out[146] = t1625;
  out[147] = t1626;
  out[148] = t1627;
  out[149] = t1628;
  out[150] = w[1061];
  out[151] = 0.0;
  out[152] = 0.0;
  out[153] = t1674;
  out[154] = t1675;
  out[155] = t1676;
  out[156] = t1677;
  out[157] = t1678;
  out[158] = t1679;
  out[159] = t1680;
  out[160] = t1681;
  out[161] = t1682;
  out[162] = t1683;
  out[163] = t1684;
  out[164] = 0.0;
  out[165] = 0.0;
  out[166] = 0.0;
  out[167] = t1730;
  out[168] = t1731;
  out[169] = t1732;
  out[170] = t1733;
  out[171] = t1734;
  out[172] = t1735;
  out[173] = t1736;
  out[174] = t1737;
  out[175] = t1738;
  out[176] = t1739;
  out[177] = t1729;
  out[178] = 0.0;
  out[179] = 0.0;
  out[180] = 0.0;
  out[181] = t1629;
  out[182] = t1630;
  out[183] = t1631;
  out[184] = t1632;
  out[185] = t1633;
  out[186] = t1634;
  out[187] = t1635;
  out[188] = t1636;
  out[189] = t1637;
  out[190] = t1638;
  out[191] = t1639;
  out[192] = 0.0;
  out[193] = 0.0;
  out[194] = 0.0;
  out[195] = t1685;
  out[196] = t1686;
  out[197] = t1687;
  out[198] = t1688;
  out[199] = t1689;
  out[200] = t1690;
  out[201] = t1691;
  out[202] = t1692;
  out[203] = t1693;
  out[204] = t1694;
  out[205] = t1695;
  out[206] = w[1216];
  out[207] = 0.0;
  out[208] = 0.0;
  out[209] = t1741;
  out[210] = t1742;
  out[211] = t1743;
  out[212] = t1744;
  out[213] = t1745;
  out[214] = t1746;
  out[215] = t1747;
  out[216] = t1748;
  out[217] = t1749;
  out[218] = t1750;
  out[219] = t1740;
  out[220] = 0.0;
  out[221] = 0.0;
  out[222] = 0.0;
  out[223] = in[6] * t1618 + w[1238] * w[1] + w[1293] * in[13];
  out[224] = in[6] * t1619 + w[2] * t1618 + w[1239] * w[1] + w[1294] * in[13];
  out[225] = in[6] * t1620 + w[2] * t1619 + w[1240] * w[1] + w[1295] * in[13];
  out[226] = in[6] * t1621 + w[2] * t1620 + w[1241] * w[1] + w[1296] * in[13];
  out[227] = in[6] * t1622 + w[2] * t1621 + w[1242] * w[1] + w[1297] * in[13];
  out[228] = in[6] * t1623 + w[2] * t1622 + w[1243] * w[1] + w[1298] * in[13];
  out[229] = in[6] * t1624 + w[2] * t1623 + w[1244] * w[1] + w[1299] * in[13];
  out[230] = in[6] * t1625 + w[2] * t1624 + w[1245] * w[1] + w[1300] * in[13];
  out[231] = in[6] * t1626 + w[2] * t1625 + w[1246] * w[1] + w[1301] * in[13];
  out[232] = in[6] * t1627 + w[2] * t1626 + w[1247] * w[1] + w[1302] * in[13];
  out[233] = in[6] * t1628 + w[2] * t1627 + w[1248] * w[1] + w[1303] * in[13];
  out[234] = in[6] * w[1061] + w[2] * t1628 + w[1249] * w[1] + w[1304] * in[13];
  out[235] = w[2] * w[1061] + w[1250] * w[1] + w[1305] * in[13];
  out[236] = 0.0;
  out[237] = in[6] * t1674 + w[1268] * w[1] + w[1306] * in[13];
  out[238] = in[6] * t1675 + w[2] * t1674 + w[1269] * w[1] + w[1307] * in[13];
  out[239] = in[6] * t1676 + w[2] * t1675 + w[1270] * w[1] + w[1308] * in[13];
  out[240] = in[6] * t1677 + w[2] * t1676 + w[1271] * w[1] + w[1309] * in[13];
  out[241] = in[6] * t1678 + w[2] * t1677 + w[1272] * w[1] + w[1310] * in[13];
  out[242] = in[6] * t1679 + w[2] * t1678 + w[1273] * w[1] + w[1311] * in[13];
  out[243] = in[6] * t1680 + w[2] * t1679 + w[1274] * w[1] + w[1312] * in[13];
  out[244] = in[6] * t1681 + w[2] * t1680 + w[1275] * w[1] + w[1313] * in[13];
  out[245] = in[6] * t1682 + w[2] * t1681 + w[1276] * w[1] + w[1314] * in[13];
  out[246] = in[6] * t1683 + w[2] * t1682 + w[1277] * w[1] + w[1315] * in[13];
  out[247] = in[6] * t1684 + w[2] * t1683 + w[1278] * w[1] + w[1316] * in[13];
  out[248] = w[2] * t1684 + w[1279] * w[1] + w[1317] * in[13];
  out[249] = w[1280] * w[1] + w[1318] * in[13];
  out[250] = 0.0;
  out[251] = in[6] * t1730 + w[1281] * w[1] + w[1320] * in[13];
  out[252] = in[6] * t1731 + w[2] * t1730 + w[1282] * w[1] + w[1321] * in[13];
  out[253] = in[6] * t1732 + w[2] * t1731 + w[1283] * w[1] + w[1322] * in[13];
  out[254] = in[6] * t1733 + w[2] * t1732 + w[1284] * w[1] + w[1323] * in[13];
  out[255] = in[6] * t1734 + w[2] * t1733 + w[1285] * w[1] + w[1324] * in[13];
  out[256] = in[6] * t1735 + w[2] * t1734 + w[1286] * w[1] + w[1325] * in[13];
  out[257] = in[6] * t1736 + w[2] * t1735 + w[1287] * w[1] + w[1326] * in[13];
  out[258] = in[6] * t1737 + w[2] * t1736 + w[1288] * w[1] + w[1327] * in[13];
  out[259] = in[6] * t1738 + w[2] * t1737 + w[1289] * w[1] + w[1328] * in[13];
  out[260] = in[6] * t1739 + w[2] * t1738 + w[1290] * w[1] + w[1329] * in[13];
  out[261] = in[6] * t1729 + w[2] * t1739 + w[1291] * w[1] + w[1330] * in[13];
  out[262] = w[2] * t1729 + w[1292] * w[1] + w[1319] * in[13];
  out[263] = 0.0;
  out[264] = 0.0;
  out[265] = in[7] * t1629 + w[1238] * in[13] + w[1293] * w[1];
  out[266] = in[7] * t1630 + w[2] * t1629 + w[1239] * in[13] + w[1294] * w[1];
  out[267] = in[7] * t1631 + w[2] * t1630 + w[1240] * in[13] + w[1295] * w[1];
  out[268] = in[7] * t1632 + w[2] * t1631 + w[1241] * in[13] + w[1296] * w[1];
  out[269] = in[7] * t1633 + w[2] * t1632 + w[1242] * in[13] + w[1297] * w[1];
  out[270] = in[7] * t1634 + w[2] * t1633 + w[1243] * in[13] + w[1298] * w[1];
  out[271] = in[7] * t1635 + w[2] * t1634 + w[1244] * in[13] + w[1299] * w[1];
  out[272] = in[7] * t1636 + w[2] * t1635 + w[1245] * in[13] + w[1300] * w[1];
  out[273] = in[7] * t1637 + w[2] * t1636 + w[1246] * in[13] + w[1301] * w[1];
  out[274] = in[7] * t1638 + w[2] * t1637 + w[1247] * in[13] + w[1302] * w[1];
  out[275] = in[7] * t1639 + w[2] * t1638 + w[1248] * in[13] + w[1303] * w[1];
  out[276] = w[2] * t1639 + w[1249] * in[13] + w[1304] * w[1];
  out[277] = w[1250] * in[13] + w[1305] * w[1];
  out[278] = 0.0;
  out[279] = in[7] * t1685 + w[1268] * in[13] + w[1306] * w[1];
  out[280] = in[7] * t1686 + w[2] * t1685 + w[1269] * in[13] + w[1307] * w[1];
  out[281] = in[7] * t1687 + w[2] * t1686 + w[1270] * in[13] + w[1308] * w[1];
  out[282] = in[7] * t1688 + w[2] * t1687 + w[1271] * in[13] + w[1309] * w[1];
  out[283] = in[7] * t1689 + w[2] * t1688 + w[1272] * in[13] + w[1310] * w[1];
  out[284] = in[7] * t1690 + w[2] * t1689 + w[1273] * in[13] + w[1311] * w[1];
  out[285] = in[7] * t1691 + w[2] * t1690 + w[1274] * in[13] + w[1312] * w[1];
  out[286] = in[7] * t1692 + w[2] * t1691 + w[1275] * in[13] + w[1313] * w[1];
  out[287] = in[7] * t1693 + w[2] * t1692 + w[1276] * in[13] + w[1314] * w[1];
  out[288] = in[7] * t1694 + w[2] * t1693 + w[1277] * in[13] + w[1315] * w[1];
  out[289] = in[7] * t1695 + w[2] * t1694 + w[1278] * in[13] + w[1316] * w[1];
  out[290] = in[7] * w[1216] + w[2] * t1695 + w[1279] * in[13] + w[1317] * w[1];
  out[291] = w[2] * w[1216] + w[1280] * in[13] + w[1318] * w[1];
  out[292] = 0.0;
  out[293] = in[7] * t1741 + w[1281] * in[13] + w[1320] * w[1];
  out[294] = in[7] * t1742 + w[2] * t1741 + w[1282] * in[13] + w[1321] * w[1];
  out[295] = in[7] * t1743 + w[2] * t1742 + w[1283] * in[13] + w[1322] * w[1];
  out[296] = in[7] * t1744 + w[2] * t1743 + w[1284] * in[13] + w[1323] * w[1];
  out[297] = in[7] * t1745 + w[2] * t1744 + w[1285] * in[13] + w[1324] * w[1];
  out[298] = in[7] * t1746 + w[2] * t1745 + w[1286] * in[13] + w[1325] * w[1];
  out[299] = in[7] * t1747 + w[2] * t1746 + w[1287] * in[13] + w[1326] * w[1];
  out[300] = in[7] * t1748 + w[2] * t1747 + w[1288] * in[13] + w[1327] * w[1];
  out[301] = in[7] * t1749 + w[2] * t1748 + w[1289] * in[13] + w[1328] * w[1];
  out[302] = in[7] * t1750 + w[2] * t1749 + w[1290] * in[13] + w[1329] * w[1];
  out[303] = in[7] * t1740 + w[2] * t1750 + w[1291] * in[13] + w[1330] * w[1];
  out[304] = w[2] * t1740 + w[1292] * in[13] + w[1319] * w[1];
  out[305] = 0.0;
  out[306] = 0.0;
  out[307] = in[8] * t1640;
  out[308] = in[8] * t1641 + in[10] * t1640;
  out[309] = in[8] * t1642 + in[10] * t1641;
  out[310] = in[8] * t1643 + in[10] * t1642;
  out[311] = in[8] * t1644 + in[10] * t1643;
  out[312] = in[8] * t1645 + in[10] * t1644;
  out[313] = in[8] * t1646 + in[10] * t1645;
  out[314] = in[8] * t1647 + in[10] * t1646;
  out[315] = in[8] * t1648 + in[10] * t1647;
  out[316] = in[8] * t1649 + in[10] * t1648;
  out[317] = in[8] * t1650 + in[10] * t1649;
  out[318] = in[8] * t1651 + in[10] * t1650;
  out[319] = in[8] * w[300] + in[10] * t1651;
  out[320] = in[10] * w[300];
  out[321] = in[8] * t1696;
  out[322] = in[8] * t1697 + in[10] * t1696;
  out[323] = in[8] * t1698 + in[10] * t1697;
  out[324] = in[8] * t1699 + in[10] * t1698;
  out[325] = in[8] * t1700 + in[10] * t1699;
  out[326] = in[8] * t1701 + in[10] * t1700;
  out[327] = in[8] * t1702 + in[10] * t1701;
  out[328] = in[8] * t1703 + in[10] * t1702;
  out[329] = in[8] * t1704 + in[10] * t1703;
  out[330] = in[8] * t1705 + in[10] * t1704;
  out[331] = in[8] * t1706 + in[10] * t1705;
  out[332] = in[10] * t1706;
  out[333] = 0.0;
  out[334] = 0.0;
  out[335] = in[8] * w[1137];
  out[336] = in[8] * w[1138] + in[10] * w[1137];
  out[337] = in[8] * w[1139] + in[10] * w[1138];
  out[338] = in[8] * w[1140] + in[10] * w[1139];
  out[339] = in[8] * w[1141] + in[10] * w[1140];
  out[340] = in[8] * w[1142] + in[10] * w[1141];
  out[341] = in[8] * w[1143] + in[10] * w[1142];
  out[342] = in[8] * w[1144] + in[10] * w[1143];
  out[343] = in[8] * w[1145] + in[10] * w[1144];
  out[344] = in[8] * w[1129] + in[10] * w[1145];
  out[345] = in[10] * w[1129];
  out[346] = 0.0;
  out[347] = 0.0;
  out[348] = 0.0;
  out[349] = in[9] * t1652;
  out[350] = in[9] * t1653 + in[11] * t1652;
  out[351] = in[9] * t1654 + in[11] * t1653;
  out[352] = in[9] * t1655 + in[11] * t1654;
  out[353] = in[9] * t1656 + in[11] * t1655;
  out[354] = in[9] * t1657 + in[11] * t1656;
  out[355] = in[9] * t1658 + in[11] * t1657;
  out[356] = in[9] * t1659 + in[11] * t1658;
  out[357] = in[9] * t1660 + in[11] * t1659;
  out[358] = in[9] * t1661 + in[11] * t1660;
  out[359] = in[9] * t1662 + in[11] * t1661;
  out[360] = in[11] * t1662;
  out[361] = 0.0;
  out[362] = 0.0;
  out[363] = in[9] * t1707;
  out[364] = in[9] * t1708 + in[11] * t1707;
  out[365] = in[9] * t1709 + in[11] * t1708;
  out[366] = in[9] * t1710 + in[11] * t1709;
  out[367] = in[9] * t1711 + in[11] * t1710;
  out[368] = in[9] * t1712 + in[11] * t1711;
  out[369] = in[9] * t1713 + in[11] * t1712;
  out[370] = in[9] * t1714 + in[11] * t1713;
  out[371] = in[9] * t1715 + in[11] * t1714;
  out[372] = in[9] * t1716 + in[11] * t1715;
  out[373] = in[9] * t1717 + in[11] * t1716;
  out[374] = in[9] * t1718 + in[11] * t1717;
  out[375] = in[9] * w[300] + in[11] * t1718;
  out[376] = in[11] * w[300];
  out[377] = in[9] * t1751;
  out[378] = in[9] * t1752 + in[11] * t1751;
  out[379] = in[9] * t1753 + in[11] * t1752;
  out[380] = in[9] * t1754 + in[11] * t1753;
  out[381] = in[9] * t1755 + in[11] * t1754;
  out[382] = in[9] * t1756 + in[11] * t1755;
  out[383] = in[9] * t1757 + in[11] * t1756;
  out[384] = in[9] * t1758 + in[11] * t1757;
  out[385] = in[9] * t1759 + in[11] * t1758;
  out[386] = in[9] * t1760 + in[11] * t1759;
  out[387] = in[11] * t1760;
  out[388] = 0.0;
  out[389] = 0.0;
  out[390] = 0.0;
}

}  // namespace
}  // namespace hisnet::generated::half_car_p3q2

extern "C" void hisnet_half_car_p3q2_tf(const double* in, double* out) noexcept {
  double w[1342];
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
  hisnet::generated::half_car_p3q2::tf_part11(in, out, w);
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
