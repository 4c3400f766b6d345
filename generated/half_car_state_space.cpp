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

extern "C" {
int hisnet_half_car_state_space_abi_version() noexcept;
const char* hisnet_half_car_state_space_spec_hash() noexcept;
const char* hisnet_half_car_state_space_metadata() noexcept;
void hisnet_half_car_state_space_mechanical(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_jacobian(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_without_inertance(const double* in, double* out) noexcept;
void hisnet_half_car_state_space_mechanical_without_inertance_jacobian(const double* in, double* out) noexcept;
}  // extern "C"

namespace hisnet::generated::half_car_state_space {
namespace {

constexpr char kSpecHash[] = "fnv1a64:6c3a30951325dc47";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.2.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:6c3a30951325dc47\",\"symbol_prefix\":\"hisnet_half_car_state_space_\",\"functions\":["
    "{\"name\":\"mechanical\",\"symbol\":\"hisnet_half_car_state_space_mechanical\",\"num_inputs\":22,\"num_outputs\":248,\"operations\":1118,\"inputs\":[\"m_s\",\"I_r\",\"m_uL\",\"m_uR\",\"l_L\",\"l_R\",\"k_L\",\"k_R\",\"k_tL\",\"k_tR\",\"c_tL\",\"c_tR\",\"A_u\",\"A_l\",\"R_u\",\"R_l\",\"A_g0\",\"A_g1\",\"A_g2\",\"B_g0\",\"B_g1\",\"B_g2\"],\"outputs\":[\"A[0][0]\",\"A[0][1]\",\"A[0][2]\",\"A[0][3]\",\"A[0][4]\",\"A[0][5]\",\"A[0][6]\",\"A[0][7]\",\"A[1][0]\",\"A[1][1]\",\"A[1][2]\",\"A[1][3]\",\"A[1][4]\",\"A[1][5]\",\"A[1][6]\",\"A[1][7]\",\"A[2][0]\",\"A[2][1]\",\"A[2][2]\",\"A[2][3]\",\"A[2][4]\",\"A[2][5]\",\"A[2][6]\",\"A[2][7]\",\"A[3][0]\",\"A[3][1]\",\"A[3][2]\",\"A[3][3]\",\"A[3][4]\",\"A[3][5]\",\"A[3][6]\",\"A[3][7]\",\"A[4][0]\",\"A[4][1]\",\"A[4][2]\",\"A[4][3]\",\"A[4][4]\",\"A[4][5]\",\"A[4][6]\",\"A[4][7]\",\"A[5][0]\",\"A[5][1]\",\"A[5][2]\",\"A[5][3]\",\"A[5][4]\",\"A[5][5]\",\"A[5][6]\",\"A[5][7]\",\"A[6][0]\",\"A[6][1]\",\"A[6][2]\",\"A[6][3]\",\"A[6][4]\",\"A[6][5]\",\"A[6][6]\",\"A[6][7]\",\"A[7][0]\",\"A[7][1]\",\"A[7][2]\",\"A[7][3]\",\"A[7][4]\",\"A[7][5]\",\"A[7][6]\",\"A[7][7]\",\"B[0][0]\",\"B[0][1]\",\"B[0][2]\",\"B[1][0]\",\"B[1][1]\",\"B[1][2]\",\"B[2][0]\",\"B[2][1]\",\"B[2][2]\",\"B[3][0]\",\"B[3][1]\",\"B[3][2]\",\"B[4][0]\",\"B[4][1]\",\"B[4][2]\",\"B[5][0]\",\"B[5][1]\",\"B[5][2]\",\"B[6][0]\",\"B[6][1]\",\"B[6][2]\",\"B[7][0]\",\"B[7][1]\",\"B[7][2]\",\"C[0][0]\",\"C[0][1]\",\"C[0][2]\",\"C[0][3]\",\"C[0][4]\",\"C[0][5]\",\"C[0][6]\",\"C[0][7]\",\"C[1][0]\",\"C[1][1]\",\"C[1][2]\",\"C[1][3]\",\"C[1][4]\",\"C[1][5]\",\"C[1][6]\",\"C[1][7]\",\"C[2][0]\",\"C[2][1]\",\"C[2][2]\",\"C[2][3]\",\"C[2][4]\",\"C[2][5]\",\"C[2][6]\",\"C[2][7]\",\"C[3][0]\",\"C[3][1]\",\"C[3][2]\",\"C[3][3]\",\"C[3][4]\",\"C[3][5]\",\"C[3][6]\",\"C[3][7]\",\"C[4][0]\",\"C[4][1]\",\"C[4][2]\",\"C[4][3]\",\"C[4][4]\",\"C[4][5]\",\"C[4][6]\",\"C[4][7]\",\"C[5][0]\",\"C[5][1]\",\"C[5][2]\",\"C[5][3]\",\"C[5][4]\",\"C[5][5]\",\"C[5][6]\",\"C[5][7]\",\"C[6][0]\",\"C[6][1]\",\"C[6][2]\",\"C[6][3]\",\"C[6][4]\",\"C[6][5]\",\"C[6][6]\",\"C[6][7]\",\"C[7][0]\",\"C[7][1]\",\"C[7][2]\",\"C[7][3]\",\"C[7][4]\",\"C[7][5]\",\"C[7][6]\",\"C[7][7]\",\"C[8][0]\",\"C[8][1]\",\"C[8][2]\",\"C[8][3]\",\"C[8][4]\",\"C[8][5]\",\"C[8][6]\",\"C[8][7]\",\"D[0][0]\",\"D[0][1]\",\"D[0][2]\",\"D[1][0]\",\"D[1][1]\",\"D[1][2]\",\"D[2][0]\",\"D[2][1]\",\"D[2][2]\",\"D[3][0]\",\"D[3][1]\",\"D[3][2]\",\"D[4][0]\",\"D[4][1]\",\"D[4][2]\",\"D[5][0]\",\"D[5][1]\",\"D[5][2]\",\"D[6][0]\",\"D[6][1]\",\"D[6][2]\",\"D[7][0]\",\"D[7][1]\",\"D[7][2]\",\"D[8][0]\",\"D[8][1]\",\"D[8][2]\",\"D1[0][0]\",\"D1[0][1]\",\"D1[0][2]\",\"D1[1][0]\",\"D1[1][1]\",\"D1[1][2]\",\"D1[2][0]\",\"D1[2][1]\",\"D1[2][2]\",\"D1[3][0]\",\"D1[3][1]\",\"D1[3][2]\",\"D1[4][0]\",\"D1[4][1]\",\"D1[4][2]\",\"D1[5][0]\",\"D1[5][1]\",\"D1[5][2]\",\"D1[6][0]\",\"D1[6][1]\",\"D1[6][2]\",\"D1[7][0]\",\"D1[7][1]\",\"D1[7][2]\",\"D1[8][0]\",\"D1[8][1]\",\"D1[8][2]\",\"xi[0][0]\",\"xi[0][1]\",\"xi[0][2]\",\"xi[0][3]\",\"xi[1][0]\",\"xi[1][1]\",\"xi[1][2]\",\"xi[1][3]\",\"coupling[0][0]\",\"coupling[0][1]\",\"coupling[0][2]\",\"coupling[0][3]\",\"coupling[1][0]\",\"coupling[1][1]\",\"coupling[1][2]\",\"coupling[1][3]\",\"output[0][0]\",\"output[0][1]\",\"output[0][2]\",\"output[0][3]\",\"output[0][4]\",\"output[0][5]\",\"output[0][6]\",\"output[0][7]\",\"output[0][8]\",\"output[1][0]\",\"output[1][1]\",\"output[1][2]\",\"output[1][3]\",\"output[1][4]\",\"output[1][5]\",\"output[1][6]\",\"output[1][7]\",\"output[1][8]\"],\"jacobian\":{\"symbol\":\"hisnet_half_car_state_space_mechanical_jacobian\",\"num_outputs\":1488,\"operations\":3443,\"inputs\":[\"A_g0\",\"A_g1\",\"A_g2\",\"B_g0\",\"B_g1\",\"B_g2\"]}}"
    ",{\"name\":\"mechanical_without_inertance\",\"symbol\":\"hisnet_half_car_state_space_mechanical_without_inertance\",\"num_inputs\":22,\"num_outputs\":248,\"operations\":394,\"inputs\":[\"m_s\",\"I_r\",\"m_uL\",\"m_uR\",\"l_L\",\"l_R\",\"k_L\",\"k_R\",\"k_tL\",\"k_tR\",\"c_tL\",\"c_tR\",\"A_u\",\"A_l\",\"R_u\",\"R_l\",\"A_g0\",\"A_g1\",\"A_g2\",\"B_g0\",\"B_g1\",\"B_g2\"],\"outputs\":[\"A[0][0]\",\"A[0][1]\",\"A[0][2]\",\"A[0][3]\",\"A[0][4]\",\"A[0][5]\",\"A[0][6]\",\"A[0][7]\",\"A[1][0]\",\"A[1][1]\",\"A[1][2]\",\"A[1][3]\",\"A[1][4]\",\"A[1][5]\",\"A[1][6]\",\"A[1][7]\",\"A[2][0]\",\"A[2][1]\",\"A[2][2]\",\"A[2][3]\",\"A[2][4]\",\"A[2][5]\",\"A[2][6]\",\"A[2][7]\",\"A[3][0]\",\"A[3][1]\",\"A[3][2]\",\"A[3][3]\",\"A[3][4]\",\"A[3][5]\",\"A[3][6]\",\"A[3][7]\",\"A[4][0]\",\"A[4][1]\",\"A[4][2]\",\"A[4][3]\",\"A[4][4]\",\"A[4][5]\",\"A[4][6]\",\"A[4][7]\",\"A[5][0]\",\"A[5][1]\",\"A[5][2]\",\"A[5][3]\",\"A[5][4]\",\"A[5][5]\",\"A[5][6]\",\"A[5][7]\",\"A[6][0]\",\"A[6][1]\",\"A[6][2]\",\"A[6][3]\",\"A[6][4]\",\"A[6][5]\",\"A[6][6]\",\"A[6][7]\",\"A[7][0]\",\"A[7][1]\",\"A[7][2]\",\"A[7][3]\",\"A[7][4]\",\"A[7][5]\",\"A[7][6]\",\"A[7][7]\",\"B[0][0]\",\"B[0][1]\",\"B[0][2]\",\"B[1][0]\",\"B[1][1]\",\"B[1][2]\",\"B[2][0]\",\"B[2][1]\",\"B[2][2]\",\"B[3][0]\",\"B[3][1]\",\"B[3][2]\",\"B[4][0]\",\"B[4][1]\",\"B[4][2]\",\"B[5][0]\",\"B[5][1]\",\"B[5][2]\",\"B[6][0]\",\"B[6][1]\",\"B[6][2]\",\"B[7][0]\",\"B[7][1]\",\"B[7][2]\",\"C[0][0]\",\"C[0][1]\",\"C[0][2]\",\"C[0][3]\",\"C[0][4]\",\"C[0][5]\",\"C[0][6]\",\"C[0][7]\",\"C[1][0]\",\"C[1][1]\",\"C[1][2]\",\"C[1][3]\",\"C[1][4]\",\"C[1][5]\",\"C[1][6]\",\"C[1][7]\",\"C[2][0]\",\"C[2][1]\",\"C[2][2]\",\"C[2][3]\",\"C[2][4]\",\"C[2][5]\",\"C[2][6]\",\"C[2][7]\",\"C[3][0]\",\"C[3][1]\",\"C[3][2]\",\"C[3][3]\",\"C[3][4]\",\"C[3][5]\",\"C[3][6]\",\"C[3][7]\",\"C[4][0]\",\"C[4][1]\",\"C[4][2]\",\"C[4][3]\",\"C[4][4]\",\"C[4][5]\",\"C[4][6]\",\"C[4][7]\",\"C[5][0]\",\"C[5][1]\",\"C[5][2]\",\"C[5][3]\",\"C[5][4]\",\"C[5][5]\",\"C[5][6]\",\"C[5][7]\",\"C[6][0]\",\"C[6][1]\",\"C[6][2]\",\"C[6][3]\",\"C[6][4]\",\"C[6][5]\",\"C[6][6]\",\"C[6][7]\",\"C[7][0]\",\"C[7][1]\",\"C[7][2]\",\"C[7][3]\",\"C[7][4]\",\"C[7][5]\",\"C[7][6]\",\"C[7][7]\",\"C[8][0]\",\"C[8][1]\",\"C[8][2]\",\"C[8][3]\",\"C[8][4]\",\"C[8][5]\",\"C[8][6]\",\"C[8][7]\",\"D[0][0]\",\"D[0][1]\",\"D[0][2]\",\"D[1][0]\",\"D[1][1]\",\"D[1][2]\",\"D[2][0]\",\"D[2][1]\",\"D[2][2]\",\"D[3][0]\",\"D[3][1]\",\"D[3][2]\",\"D[4][0]\",\"D[4][1]\",\"D[4][2]\",\"D[5][0]\",\"D[5][1]\",\"D[5][2]\",\"D[6][0]\",\"D[6][1]\",\"D[6][2]\",\"D[7][0]\",\"D[7][1]\",\"D[7][2]\",\"D[8][0]\",\"D[8][1]\",\"D[8][2]\",\"D1[0][0]\",\"D1[0][1]\",\"D1[0][2]\",\"D1[1][0]\",\"D1[1][1]\",\"D1[1][2]\",\"D1[2][0]\",\"D1[2][1]\",\"D1[2][2]\",\"D1[3][0]\",\"D1[3][1]\",\"D1[3][2]\",\"D1[4][0]\",\"D1[4][1]\",\"D1[4][2]\",\"D1[5][0]\",\"D1[5][1]\",\"D1[5][2]\",\"D1[6][0]\",\"D1[6][1]\",\"D1[6][2]\",\"D1[7][0]\",\"D1[7][1]\",\"D1[7][2]\",\"D1[8][0]\",\"D1[8][1]\",\"D1[8][2]\",\"xi[0][0]\",\"xi[0][1]\",\"xi[0][2]\",\"xi[0][3]\",\"xi[1][0]\",\"xi[1][1]\",\"xi[1][2]\",\"xi[1][3]\",\"coupling[0][0]\",\"coupling[0][1]\",\"coupling[0][2]\",\"coupling[0][3]\",\"coupling[1][0]\",\"coupling[1][1]\",\"coupling[1][2]\",\"coupling[1][3]\",\"output[0][0]\",\"output[0][1]\",\"output[0][2]\",\"output[0][3]\",\"output[0][4]\",\"output[0][5]\",\"output[0][6]\",\"output[0][7]\",\"output[0][8]\",\"output[1][0]\",\"output[1][1]\",\"output[1][2]\",\"output[1][3]\",\"output[1][4]\",\"output[1][5]\",\"output[1][6]\",\"output[1][7]\",\"output[1][8]\"],\"jacobian\":{\"symbol\":\"hisnet_half_car_state_space_mechanical_without_inertance_jacobian\",\"num_outputs\":1488,\"operations\":142,\"inputs\":[\"A_g0\",\"A_g1\",\"A_g2\",\"B_g0\",\"B_g1\",\"B_g2\"]}}"
    "]}";

}  // namespace
}  // namespace hisnet::generated::half_car_state_space

extern "C" int hisnet_half_car_state_space_abi_version() noexcept { return 1; }
extern "C" const char* hisnet_half_car_state_space_spec_hash() noexcept { return hisnet::generated::half_car_state_space::kSpecHash; }
extern "C" const char* hisnet_half_car_state_space_metadata() noexcept { return hisnet::generated::half_car_state_space::kMetadata; }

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
// in[16] = A_g0
// in[17] = A_g1
// in[18] = A_g2
// in[19] = B_g0
// in[20] = B_g1
// in[21] = B_g2
// out[0] = A[0][0]
// out[1] = A[0][1]
// out[2] = A[0][2]
// out[3] = A[0][3]
// out[4] = A[0][4]
// out[5] = A[0][5]
// out[6] = A[0][6]
// out[7] = A[0][7]
// out[8] = A[1][0]
// out[9] = A[1][1]
// out[10] = A[1][2]
// out[11] = A[1][3]
// out[12] = A[1][4]
// out[13] = A[1][5]
// out[14] = A[1][6]
// out[15] = A[1][7]
// out[16] = A[2][0]
// out[17] = A[2][1]
// out[18] = A[2][2]
// out[19] = A[2][3]
// out[20] = A[2][4]
// out[21] = A[2][5]
// out[22] = A[2][6]
// out[23] = A[2][7]
// out[24] = A[3][0]
// out[25] = A[3][1]
// out[26] = A[3][2]
// out[27] = A[3][3]
// out[28] = A[3][4]
// out[29] = A[3][5]
// out[30] = A[3][6]
// out[31] = A[3][7]
// out[32] = A[4][0]
// out[33] = A[4][1]
// out[34] = A[4][2]
// out[35] = A[4][3]
// out[36] = A[4][4]
// out[37] = A[4][5]
// out[38] = A[4][6]
// out[39] = A[4][7]
// out[40] = A[5][0]
// out[41] = A[5][1]
// out[42] = A[5][2]
// out[43] = A[5][3]
// out[44] = A[5][4]
// out[45] = A[5][5]
// out[46] = A[5][6]
// out[47] = A[5][7]
// out[48] = A[6][0]
// out[49] = A[6][1]
// out[50] = A[6][2]
// out[51] = A[6][3]
// out[52] = A[6][4]
// out[53] = A[6][5]
// out[54] = A[6][6]
// out[55] = A[6][7]
// out[56] = A[7][0]
// out[57] = A[7][1]
// out[58] = A[7][2]
// out[59] = A[7][3]
// out[60] = A[7][4]
// out[61] = A[7][5]
// out[62] = A[7][6]
// out[63] = A[7][7]
// out[64] = B[0][0]
// out[65] = B[0][1]
// out[66] = B[0][2]
// out[67] = B[1][0]
// out[68] = B[1][1]
// out[69] = B[1][2]
// out[70] = B[2][0]
// out[71] = B[2][1]
// out[72] = B[2][2]
// out[73] = B[3][0]
// out[74] = B[3][1]
// out[75] = B[3][2]
// out[76] = B[4][0]
// out[77] = B[4][1]
// out[78] = B[4][2]
// out[79] = B[5][0]
// out[80] = B[5][1]
// out[81] = B[5][2]
// out[82] = B[6][0]
// out[83] = B[6][1]
// out[84] = B[6][2]
// out[85] = B[7][0]
// out[86] = B[7][1]
// out[87] = B[7][2]
// out[88] = C[0][0]
// out[89] = C[0][1]
// out[90] = C[0][2]
// out[91] = C[0][3]
// out[92] = C[0][4]
// out[93] = C[0][5]
// out[94] = C[0][6]
// out[95] = C[0][7]
// out[96] = C[1][0]
// out[97] = C[1][1]
// out[98] = C[1][2]
// out[99] = C[1][3]
// out[100] = C[1][4]
// out[101] = C[1][5]
// out[102] = C[1][6]
// out[103] = C[1][7]
// out[104] = C[2][0]
// out[105] = C[2][1]
// out[106] = C[2][2]
// out[107] = C[2][3]
// out[108] = C[2][4]
// out[109] = C[2][5]
// out[110] = C[2][6]
// out[111] = C[2][7]
// out[112] = C[3][0]
// out[113] = C[3][1]
// out[114] = C[3][2]
// out[115] = C[3][3]
// out[116] = C[3][4]
// out[117] = C[3][5]
// out[118] = C[3][6]
// out[119] = C[3][7]
// out[120] = C[4][0]
// out[121] = C[4][1]
// out[122] = C[4][2]
// out[123] = C[4][3]
// out[124] = C[4][4]
// out[125] = C[4][5]
// out[126] = C[4][6]
// out[127] = C[4][7]
// out[128] = C[5][0]
// out[129] = C[5][1]
// out[130] = C[5][2]
// out[131] = C[5][3]
// out[132] = C[5][4]
// out[133] = C[5][5]
// out[134] = C[5][6]
// out[135] = C[5][7]
// out[136] = C[6][0]
// out[137] = C[6][1]
// out[138] = C[6][2]
// out[139] = C[6][3]
// out[140] = C[6][4]
// out[141] = C[6][5]
// out[142] = C[6][6]
// out[143] = C[6][7]
// out[144] = C[7][0]
// out[145] = C[7][1]
// out[146] = C[7][2]
// out[147] = C[7][3]
// out[148] = C[7][4]
// out[149] = C[7][5]
// out[150] = C[7][6]
// out[151] = C[7][7]
// out[152] = C[8][0]
// out[153] = C[8][1]
// out[154] = C[8][2]
// out[155] = C[8][3]
// out[156] = C[8][4]
// out[157] = C[8][5]
// out[158] = C[8][6]
// out[159] = C[8][7]
// out[160] = D[0][0]
// out[161] = D[0][1]
// out[162] = D[0][2]
// out[163] = D[1][0]
// out[164] = D[1][1]
// out[165] = D[1][2]
// out[166] = D[2][0]
// out[167] = D[2][1]
// out[168] = D[2][2]
// out[169] = D[3][0]
// out[170] = D[3][1]
// out[171] = D[3][2]
// out[172] = D[4][0]
// out[173] = D[4][1]
// out[174] = D[4][2]
// out[175] = D[5][0]
// out[176] = D[5][1]
// out[177] = D[5][2]
// out[178] = D[6][0]
// out[179] = D[6][1]
// out[180] = D[6][2]
// out[181] = D[7][0]
// out[182] = D[7][1]
// out[183] = D[7][2]
// out[184] = D[8][0]
// out[185] = D[8][1]
// out[186] = D[8][2]
// out[187] = D1[0][0]
// out[188] = D1[0][1]
// out[189] = D1[0][2]
// out[190] = D1[1][0]
// out[191] = D1[1][1]
// out[192] = D1[1][2]
// out[193] = D1[2][0]
// out[194] = D1[2][1]
// out[195] = D1[2][2]
// out[196] = D1[3][0]
// out[197] = D1[3][1]
// out[198] = D1[3][2]
// out[199] = D1[4][0]
// out[200] = D1[4][1]
// out[201] = D1[4][2]
// out[202] = D1[5][0]
// out[203] = D1[5][1]
// out[204] = D1[5][2]
// out[205] = D1[6][0]
// out[206] = D1[6][1]
// out[207] = D1[6][2]
// out[208] = D1[7][0]
// out[209] = D1[7][1]
// out[210] = D1[7][2]
// out[211] = D1[8][0]
// out[212] = D1[8][1]
// out[213] = D1[8][2]
// out[214] = xi[0][0]
// out[215] = xi[0][1]
// out[216] = xi[0][2]
// out[217] = xi[0][3]
// out[218] = xi[1][0]
// out[219] = xi[1][1]
// out[220] = xi[1][2]
// out[221] = xi[1][3]
// out[222] = coupling[0][0]
// out[223] = coupling[0][1]
// out[224] = coupling[0][2]
// out[225] = coupling[0][3]
// out[226] = coupling[1][0]
// out[227] = coupling[1][1]
// out[228] = coupling[1][2]
// out[229] = coupling[1][3]
// out[230] = output[0][0]
// out[231] = output[0][1]
// out[232] = output[0][2]
// out[233] = output[0][3]
// out[234] = output[0][4]
// out[235] = output[0][5]
// out[236] = output[0][6]
// out[237] = output[0][7]
// out[238] = output[0][8]
// out[239] = output[1][0]
// out[240] = output[1][1]
// out[241] = output[1][2]
// out[242] = output[1][3]
// out[243] = output[1][4]
// out[244] = output[1][5]
// out[245] = output[1][6]
// out[246] = output[1][7]
// out[247] = output[1][8]
extern "C" void hisnet_half_car_state_space_mechanical(const double* in, double* out) noexcept {
  const double t0 = -in[12];
  const double t1 = in[13] * in[13];
  const double t2 = in[12] * in[12];
  const double t3 = t2 * in[14] + t1 * in[15];
  const double t4 = in[12] - in[13];
  const double t5 = in[4] * in[12] + in[5] * in[13];
  const double t6 = in[4] * in[13] + in[5] * in[12];
  const double t7 = t4 * t4;
  const double t8 = in[6] + in[7] + in[16] * t7 + in[19] * t7;
  const double t9 = t3 + t3 + in[17] * t7 + in[20] * t7;
  const double t10 = in[4] * in[6];
  const double t11 = in[4] * t3;
  const double t12 = in[5] * in[7];
  const double t13 = t10 - t12;
  const double t14 = in[5] * t3;
  const double t15 = t11 - t14;
  const double t16 = t4 * t5;
  const double t17 = t4 * t6;
  const double t18 = t13 + in[16] * t16 - in[19] * t17;
  const double t19 = t15 + in[17] * t16 - in[20] * t17;
  const double t20 = t4 * in[12];
  const double t21 = t4 * in[13];
  const double t22 = in[19] * t21 - (in[6] + in[16] * t20);
  const double t23 = in[20] * t21 - (t3 + in[17] * t20);
  const double t24 = in[16] * t21 - in[7] - in[19] * t20;
  const double t25 = in[17] * t21 - t3 - in[20] * t20;
  const double t26 = t5 * t4;
  const double t27 = t6 * t4;
  const double t28 = t13 + in[16] * t26 - in[19] * t27;
  const double t29 = t15 + in[17] * t26 - in[20] * t27;
  const double t30 = in[4] * in[4];
  const double t31 = in[5] * in[5];
  const double t32 = t5 * t5;
  const double t33 = t6 * t6;
  const double t34 = t30 * in[6] + t31 * in[7] + in[16] * t32 + in[19] * t33;
  const double t35 = t30 * t3 + t31 * t3 + in[17] * t32 + in[20] * t33;
  const double t36 = t5 * in[12];
  const double t37 = t6 * in[13];
  const double t38 = t10 + in[16] * t36 + in[19] * t37;
  const double t39 = t11 + in[17] * t36 + in[20] * t37;
  const double t40 = t5 * in[13];
  const double t41 = t6 * in[12];
  const double t42 = t12 + in[16] * t40 + in[19] * t41;
  const double t43 = t14 + in[17] * t40 + in[20] * t41;
  const double t44 = in[12] * t4;
  const double t45 = in[13] * t4;
  const double t46 = in[19] * t45 - (in[6] + in[16] * t44);
  const double t47 = in[20] * t45 - (t3 + in[17] * t44);
  const double t48 = in[12] * t5;
  const double t49 = in[13] * t6;
  const double t50 = t10 + in[16] * t48 + in[19] * t49;
  const double t51 = t11 + in[17] * t48 + in[20] * t49;
  const double t52 = in[6] + in[8] + in[16] * t2 + in[19] * t1;
  const double t53 = t3 + in[10] + in[17] * t2 + in[20] * t1;
  const double t54 = in[12] * in[13];
  const double t55 = in[13] * in[12];
  const double t56 = in[16] * t54 + in[19] * t55;
  const double t57 = in[17] * t54 + in[20] * t55;
  const double t58 = in[16] * t45 - in[7] - in[19] * t44;
  const double t59 = in[17] * t45 - t3 - in[20] * t44;
  const double t60 = in[13] * t5;
  const double t61 = in[12] * t6;
  const double t62 = t12 + in[16] * t60 + in[19] * t61;
  const double t63 = t14 + in[17] * t60 + in[20] * t61;
  const double t64 = in[16] * t55 + in[19] * t54;
  const double t65 = in[17] * t55 + in[20] * t54;
  const double t66 = in[7] + in[9] + in[16] * t1 + in[19] * t2;
  const double t67 = t3 + in[11] + in[17] * t1 + in[20] * t2;
  const double t68 = 1.0 / in[0];
  const double t69 = 1.0 / in[1];
  const double t70 = 1.0 / in[2];
  const double t71 = 1.0 / in[3];
  const double t72 = t4 * t68;
  const double t73 = t5 * t69;
  const double t74 = t6 * t69;
  const double t75 = in[12] * t70;
  const double t76 = in[13] * t70;
  const double t77 = in[13] * t71;
  const double t78 = in[12] * t71;
  const double t79 = t4 * t72;
  const double t80 = 1.0 + in[18] * (t79 + t5 * t73 + in[12] * t75 + in[13] * t77);
  const double t81 = in[18] * (t79 - t5 * t74 - in[12] * t76 - in[13] * t78);
  const double t82 = in[21] * (t79 - t6 * t73 - in[13] * t75 - in[12] * t77);
  const double t83 = 1.0 + in[21] * (t79 + t6 * t74 + in[13] * t76 + in[12] * t78);
  const double t84 = 1.0 / (t80 * t83 - t81 * t82);
  const double t85 = t83 * in[18] * t84;
  const double t86 = t81 * in[21] * t84;
  const double t87 = t82 * in[18] * t84;
  const double t88 = t80 * in[21] * t84;
  const double t89 = t72 * t85 - t72 * t87;
  const double t90 = t72 * t88 - t72 * t86;
  const double t91 = t68 - (t89 * t72 + t90 * t72);
  const double t92 = t89 * t73 - t90 * t74;
  const double t93 = -t92;
  const double t94 = t90 * t76 - t89 * t75;
  const double t95 = t89 * t77 - t90 * t78;
  const double t96 = t73 * t85 + t74 * t87;
  const double t97 = t73 * t86 + t74 * t88;
  const double t98 = t96 * t72 - t97 * t72;
  const double t99 = t69 - (t96 * t73 + t97 * t74);
  const double t100 = t96 * t75 + t97 * t76;
  const double t101 = t96 * t77 + t97 * t78;
  const double t102 = t75 * t85 + t76 * t87;
  const double t103 = t75 * t86 + t76 * t88;
  const double t104 = t103 * t72 - t102 * t72;
  const double t105 = t102 * t73 + t103 * t74;
  const double t106 = t70 - (t102 * t75 + t103 * t76);
  const double t107 = t102 * t77 + t103 * t78;
  const double t108 = t77 * t85 + t78 * t87;
  const double t109 = t77 * t86 + t78 * t88;
  const double t110 = t108 * t72 - t109 * t72;
  const double t111 = t108 * t73 + t109 * t74;
  const double t112 = t108 * t75 + t109 * t76;
  const double t113 = t71 - (t108 * t77 + t109 * t78);
  const double t114 = t94 * in[10];
  const double t115 = -t114;
  const double t116 = t95 * in[11];
  const double t117 = -t116;
  const double t118 = t100 * in[10];
  const double t119 = t101 * in[11];
  const double t120 = t106 * in[10];
  const double t121 = t107 * in[11];
  const double t122 = t112 * in[10];
  const double t123 = t113 * in[11];
  const double t124 = t19 * t118 - t9 * t114 + t23 * t120 + t25 * t122;
  const double t125 = t23 * t121 - (t9 * t116 + t19 * t119) + t25 * t123;
  const double t126 = t35 * t118 - t29 * t114 - t39 * t120 + t43 * t122;
  const double t127 = t43 * t123 - (t29 * t116 + t35 * t119 + t39 * t121);
  const double t128 = t51 * t119 - t47 * t116 + t53 * t121 - t57 * t123;
  const double t129 = in[8] - (t53 * t120 - (t47 * t114 + t51 * t118) - t57 * t122);
  const double t130 = t63 * t118 - t59 * t114 - t65 * t120 + t67 * t122;
  const double t131 = in[9] - (t67 * t123 - (t59 * t116 + t63 * t119 + t65 * t121));
  const double t132 = t91 * t4;
  const double t133 = t92 * t28 - t91 * t8 + t94 * t46 + t95 * t58;
  const double t134 = t92 * t34 - t91 * t18 - t94 * t50 + t95 * t62;
  const double t135 = t94 * t52 - (t91 * t22 + t92 * t38) - t95 * t64;
  const double t136 = t92 * t42 - t91 * t24 - t94 * t56 + t95 * t66;
  const double t137 = t92 * t29 - t91 * t9 + t94 * t47 + t95 * t59;
  const double t138 = t92 * t35 - t91 * t19 - t94 * t51 + t95 * t63;
  const double t139 = t94 * t53 - (t91 * t23 + t92 * t39) - t95 * t65;
  const double t140 = t92 * t43 - t91 * t25 - t94 * t57 + t95 * t67;
  const double t141 = t92 * t126 - t91 * t124 - t94 * t129 + t95 * t130;
  const double t142 = t92 * t127 - t91 * t125 + t94 * t128 - t95 * t131;
  const double t143 = t92 * t5 - t132 - t94 * in[12] + t95 * in[13];
  const double t144 = t94 * in[13] - (t132 + t92 * t6) - t95 * in[12];
  const double t145 = t98 * t4;
  const double t146 = t98 * t8 - t99 * t28 - t100 * t46 + t101 * t58;
  const double t147 = t98 * t18 - t99 * t34 + t100 * t50 + t101 * t62;
  const double t148 = t98 * t22 + t99 * t38 - t100 * t52 - t101 * t64;
  const double t149 = t98 * t24 - t99 * t42 + t100 * t56 + t101 * t66;
  const double t150 = t98 * t9 - t99 * t29 - t100 * t47 + t101 * t59;
  const double t151 = t98 * t19 - t99 * t35 + t100 * t51 + t101 * t63;
  const double t152 = t98 * t23 + t99 * t39 - t100 * t53 - t101 * t65;
  const double t153 = t98 * t25 - t99 * t43 + t100 * t57 + t101 * t67;
  const double t154 = t98 * t124 - t99 * t126 + t100 * t129 + t101 * t130;
  const double t155 = t98 * t125 - t99 * t127 - t100 * t128 - t101 * t131;
  const double t156 = t145 - t99 * t5 + t100 * in[12] + t101 * in[13];
  const double t157 = t145 + t99 * t6 - t100 * in[13] - t101 * in[12];
  const double t158 = t104 * t4;
  const double t159 = t104 * t8 - t105 * t28 - t106 * t46 - t107 * t58;
  const double t160 = t104 * t18 - t105 * t34 + t106 * t50 - t107 * t62;
  const double t161 = t104 * t22 + t105 * t38 - t106 * t52 + t107 * t64;
  const double t162 = t104 * t24 - t105 * t42 + t106 * t56 - t107 * t66;
  const double t163 = t104 * t9 - t105 * t29 - t106 * t47 - t107 * t59;
  const double t164 = t104 * t19 - t105 * t35 + t106 * t51 - t107 * t63;
  const double t165 = t104 * t23 + t105 * t39 - t106 * t53 + t107 * t65;
  const double t166 = t104 * t25 - t105 * t43 + t106 * t57 - t107 * t67;
  const double t167 = t104 * t124 - t105 * t126 + t106 * t129 - t107 * t130;
  const double t168 = t104 * t125 - t105 * t127 - t106 * t128 + t107 * t131;
  const double t169 = t158 - t105 * t5 + t106 * in[12] - t107 * in[13];
  const double t170 = t158 + t105 * t6 - t106 * in[13] + t107 * in[12];
  const double t171 = t110 * t4;
  const double t172 = t110 * t8 + t111 * t28 - t112 * t46 - t113 * t58;
  const double t173 = t110 * t18 + t111 * t34 + t112 * t50 - t113 * t62;
  const double t174 = t110 * t22 - t111 * t38 - t112 * t52 + t113 * t64;
  const double t175 = t110 * t24 + t111 * t42 + t112 * t56 - t113 * t66;
  const double t176 = t110 * t9 + t111 * t29 - t112 * t47 - t113 * t59;
  const double t177 = t110 * t19 + t111 * t35 + t112 * t51 - t113 * t63;
  const double t178 = t110 * t23 - t111 * t39 - t112 * t53 + t113 * t65;
  const double t179 = t110 * t25 + t111 * t43 + t112 * t57 - t113 * t67;
  const double t180 = t110 * t124 + t111 * t126 + t112 * t129 - t113 * t130;
  const double t181 = t110 * t125 + t111 * t127 - t112 * t128 + t113 * t131;
  const double t182 = t171 + t111 * t5 + t112 * in[12] - t113 * in[13];
  const double t183 = t171 - t111 * t6 - t112 * in[13] + t113 * in[12];
  const double t184 = t4 * t133;
  const double t185 = t4 * t134;
  const double t186 = t4 * t135;
  const double t187 = t4 * t136;
  const double t188 = t4 * t137;
  const double t189 = t4 * t138;
  const double t190 = t4 * t139;
  const double t191 = t4 * t140;
  const double t192 = t4 * t141;
  const double t193 = t4 * t142;
  const double t194 = t4 * t92;
  const double t195 = t4 * t114;
  const double t196 = t4 * t116;
  const double t197 = t4 * t143;
  const double t198 = t4 * t144;
  const double t199 = t5 * t118 - t195 - in[12] * t120 + in[13] * t122;
  const double t200 = in[13] * t123 - (t196 + t5 * t119 + in[12] * t121);
  const double t201 = in[18] * (t5 * t99 - t194 - in[12] * t105 - in[13] * t111);
  const double t202 = in[18] * t199;
  const double t203 = in[18] * t200;
  const double t204 = in[18] * (t198 + t5 * t157 - in[12] * t170 + in[13] * t183);
  const double t205 = in[18] * (t188 + t5 * t150 - in[12] * t163 + in[13] * t176) + in[17] * t4;
  const double t206 = in[18] * (t189 + t5 * t151 - in[12] * t164 + in[13] * t177) + in[17] * t5;
  const double t207 = in[18] * (t190 + t5 * t152 - in[12] * t165 + in[13] * t178) - in[17] * in[12];
  const double t208 = in[18] * (t191 + t5 * t153 - in[12] * t166 + in[13] * t179) + in[17] * in[13];
  const double t209 = in[18] * (t192 + t5 * t154 - in[12] * t167 + in[13] * t180) + in[17] * t199;
  const double t210 = in[18] * (t193 + t5 * t155 - in[12] * t168 + in[13] * t181) + in[17] * t200;
  const double t211 = in[18] * (t184 + t5 * t146 - in[12] * t159 + in[13] * t172) + in[16] * t4;
  const double t212 = in[18] * (t185 + t5 * t147 - in[12] * t160 + in[13] * t173) + in[16] * t5;
  const double t213 = in[18] * (t186 + t5 * t148 - in[12] * t161 + in[13] * t174) - in[16] * in[12];
  const double t214 = in[18] * (t187 + t5 * t149 - in[12] * t162 + in[13] * t175) + in[16] * in[13];
  const double t215 = in[18] * (t197 + t5 * t156 - in[12] * t169 + in[13] * t182) + 1.0;
  const double t216 = in[13] * t120 - (t195 + t6 * t118) - in[12] * t122;
  const double t217 = t6 * t119 - t196 + in[13] * t121 - in[12] * t123;
  const double t218 = in[21] * (in[13] * t105 - (t194 + t6 * t99) + in[12] * t111);
  const double t219 = in[21] * t216;
  const double t220 = in[21] * t217;
  const double t221 = in[21] * (t197 - t6 * t156 + in[13] * t169 - in[12] * t182);
  const double t222 = in[21] * (t188 - t6 * t150 + in[13] * t163 - in[12] * t176) + in[20] * t4;
  const double t223 = in[21] * (t189 - t6 * t151 + in[13] * t164 - in[12] * t177) - in[20] * t6;
  const double t224 = in[21] * (t190 - t6 * t152 + in[13] * t165 - in[12] * t178) + in[20] * in[13];
  const double t225 = in[21] * (t191 - t6 * t153 + in[13] * t166 - in[12] * t179) - in[20] * in[12];
  const double t226 = in[21] * (t192 - t6 * t154 + in[13] * t167 - in[12] * t180) + in[20] * t216;
  const double t227 = in[21] * (t193 - t6 * t155 + in[13] * t168 - in[12] * t181) + in[20] * t217;
  const double t228 = in[21] * (t184 - t6 * t146 + in[13] * t159 - in[12] * t172) + in[19] * t4;
  const double t229 = in[21] * (t185 - t6 * t147 + in[13] * t160 - in[12] * t173) - in[19] * t6;
  const double t230 = in[21] * (t186 - t6 * t148 + in[13] * t161 - in[12] * t174) + in[19] * in[13];
  const double t231 = in[21] * (t187 - t6 * t149 + in[13] * t162 - in[12] * t175) - in[19] * in[12];
  const double t232 = in[21] * (t198 - t6 * t157 + in[13] * t170 - in[12] * t183) + 1.0;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 1.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = 1.0;
  out[14] = 0.0;
  out[15] = 0.0;
  out[16] = 0.0;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 1.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 1.0;
  out[32] = t133;
  out[33] = t134;
  out[34] = t135;
  out[35] = t136;
  out[36] = t137;
  out[37] = t138;
  out[38] = t139;
  out[39] = t140;
  out[40] = t146;
  out[41] = t147;
  out[42] = t148;
  out[43] = t149;
  out[44] = t150;
  out[45] = t151;
  out[46] = t152;
  out[47] = t153;
  out[48] = t159;
  out[49] = t160;
  out[50] = t161;
  out[51] = t162;
  out[52] = t163;
  out[53] = t164;
  out[54] = t165;
  out[55] = t166;
  out[56] = t172;
  out[57] = t173;
  out[58] = t174;
  out[59] = t175;
  out[60] = t176;
  out[61] = t177;
  out[62] = t178;
  out[63] = t179;
  out[64] = t115;
  out[65] = t117;
  out[66] = 0.0;
  out[67] = t118;
  out[68] = -t119;
  out[69] = 0.0;
  out[70] = t120;
  out[71] = t121;
  out[72] = 0.0;
  out[73] = t122;
  out[74] = t123;
  out[75] = 0.0;
  out[76] = t141;
  out[77] = t142;
  out[78] = t93;
  out[79] = t154;
  out[80] = t155;
  out[81] = t99;
  out[82] = t167;
  out[83] = t168;
  out[84] = t105;
  out[85] = t180;
  out[86] = t181;
  out[87] = -t111;
  out[88] = 1.0;
  out[89] = 0.0;
  out[90] = 0.0;
  out[91] = 0.0;
  out[92] = 0.0;
  out[93] = 0.0;
  out[94] = 0.0;
  out[95] = 0.0;
  out[96] = 0.0;
  out[97] = 1.0;
  out[98] = 0.0;
  out[99] = 0.0;
  out[100] = 0.0;
  out[101] = 0.0;
  out[102] = 0.0;
  out[103] = 0.0;
  out[104] = t133;
  out[105] = t134;
  out[106] = t135;
  out[107] = t136;
  out[108] = t137;
  out[109] = t138;
  out[110] = t139;
  out[111] = t140;
  out[112] = -1.0;
  out[113] = -in[4];
  out[114] = 1.0;
  out[115] = 0.0;
  out[116] = 0.0;
  out[117] = 0.0;
  out[118] = 0.0;
  out[119] = 0.0;
  out[120] = -1.0;
  out[121] = in[5];
  out[122] = 0.0;
  out[123] = 1.0;
  out[124] = 0.0;
  out[125] = 0.0;
  out[126] = 0.0;
  out[127] = 0.0;
  out[128] = in[13] * t228 - (in[6] + in[12] * t211);
  out[129] = in[13] * t229 - (in[6] * in[4] + in[12] * t212);
  out[130] = in[6] - in[12] * t213 + in[13] * t230;
  out[131] = in[13] * t231 - in[12] * t214;
  out[132] = in[13] * t222 - (t3 + in[12] * t205);
  out[133] = in[13] * t223 - (t3 * in[4] + in[12] * t206);
  out[134] = t3 - in[12] * t207 + in[13] * t224;
  out[135] = in[13] * t225 - in[12] * t208;
  out[136] = in[13] * t211 - in[7] - in[12] * t228;
  out[137] = in[7] * in[5] + in[13] * t212 - in[12] * t229;
  out[138] = in[13] * t213 - in[12] * t230;
  out[139] = in[7] + in[13] * t214 - in[12] * t231;
  out[140] = in[13] * t205 - t3 - in[12] * t222;
  out[141] = t3 * in[5] + in[13] * t206 - in[12] * t223;
  out[142] = in[13] * t207 - in[12] * t224;
  out[143] = t3 + in[13] * t208 - in[12] * t225;
  out[144] = 0.0;
  out[145] = 0.0;
  out[146] = -in[8];
  out[147] = 0.0;
  out[148] = 0.0;
  out[149] = 0.0;
  out[150] = -in[10];
  out[151] = 0.0;
  out[152] = 0.0;
  out[153] = 0.0;
  out[154] = 0.0;
  out[155] = -in[9];
  out[156] = 0.0;
  out[157] = 0.0;
  out[158] = 0.0;
  out[159] = -in[11];
  out[160] = 0.0;
  out[161] = 0.0;
  out[162] = 0.0;
  out[163] = 0.0;
  out[164] = 0.0;
  out[165] = 0.0;
  out[166] = t141;
  out[167] = t142;
  out[168] = t93;
  out[169] = 0.0;
  out[170] = 0.0;
  out[171] = 0.0;
  out[172] = 0.0;
  out[173] = 0.0;
  out[174] = 0.0;
  out[175] = t3 * (t114 - in[4] * t118 + t120) - in[12] * t209 + in[13] * t226;
  out[176] = t3 * (t116 + in[4] * t119 + t121) - in[12] * t210 + in[13] * t227;
  out[177] = in[13] * t218 - in[12] * t201;
  out[178] = t3 * (t114 + in[5] * t118 + t122) + in[13] * t209 - in[12] * t226;
  out[179] = t3 * (t116 - in[5] * t119 + t123) + in[13] * t210 - in[12] * t227;
  out[180] = in[13] * t201 - in[12] * t218;
  out[181] = in[8] - in[10] * t120;
  out[182] = -(in[10] * t121);
  out[183] = 0.0;
  out[184] = -(in[11] * t122);
  out[185] = in[9] - in[11] * t123;
  out[186] = 0.0;
  out[187] = 0.0;
  out[188] = 0.0;
  out[189] = 0.0;
  out[190] = 0.0;
  out[191] = 0.0;
  out[192] = 0.0;
  out[193] = t115;
  out[194] = t117;
  out[195] = 0.0;
  out[196] = 0.0;
  out[197] = 0.0;
  out[198] = 0.0;
  out[199] = 0.0;
  out[200] = 0.0;
  out[201] = 0.0;
  out[202] = in[13] * t219 - in[12] * t202;
  out[203] = in[13] * t220 - in[12] * t203;
  out[204] = 0.0;
  out[205] = in[13] * t202 - in[12] * t219;
  out[206] = in[13] * t203 - in[12] * t220;
  out[207] = 0.0;
  out[208] = in[10];
  out[209] = 0.0;
  out[210] = 0.0;
  out[211] = 0.0;
  out[212] = in[11];
  out[213] = 0.0;
  out[214] = t4;
  out[215] = t5;
  out[216] = t0;
  out[217] = in[13];
  out[218] = t4;
  out[219] = -t6;
  out[220] = in[13];
  out[221] = t0;
  out[222] = t143;
  out[223] = t156;
  out[224] = t169;
  out[225] = t182;
  out[226] = t144;
  out[227] = t157;
  out[228] = t170;
  out[229] = t183;
  out[230] = 0.0;
  out[231] = 0.0;
  out[232] = t143;
  out[233] = 0.0;
  out[234] = 0.0;
  out[235] = in[13] * t221 - in[12] * t215;
  out[236] = in[13] * t215 - in[12] * t221;
  out[237] = 0.0;
  out[238] = 0.0;
  out[239] = 0.0;
  out[240] = 0.0;
  out[241] = t144;
  out[242] = 0.0;
  out[243] = 0.0;
  out[244] = in[13] * t232 - in[12] * t204;
  out[245] = in[13] * t204 - in[12] * t232;
  out[246] = 0.0;
  out[247] = 0.0;
}

// Jacobian of hisnet_half_car_state_space_mechanical: out[i * 6 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_half_car_state_space_mechanical
// (i < 248); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[16] = A_g0
//   j = 1: in[17] = A_g1
//   j = 2: in[18] = A_g2
//   j = 3: in[19] = B_g0
//   j = 4: in[20] = B_g1
//   j = 5: in[21] = B_g2
// 1130 of the 1488 entries are 0 (the fill loop); the others follow.
// Split into 4 parts of at most 1000 operations.
namespace hisnet::generated::half_car_state_space {
namespace {

[[gnu::noinline]] void mechanical_jacobian_part0(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t0 = w[0] = in[13] * in[13];
  const double t1 = w[1] = in[12] * in[12];
  const double t2 = w[2] = t1 * in[14] + t0 * in[15];
  const double t3 = w[3] = in[12] - in[13];
  const double t4 = w[4] = in[4] * in[12] + in[5] * in[13];
  const double t5 = w[5] = in[4] * in[13] + in[5] * in[12];
  const double t6 = w[6] = t3 * t3;
  const double t7 = w[7] = in[6] + in[7] + in[16] * t6 + in[19] * t6;
  const double t8 = w[8] = t2 + t2 + in[17] * t6 + in[20] * t6;
  const double t9 = in[4] * in[6];
  const double t10 = in[4] * t2;
  const double t11 = in[5] * in[7];
  const double t12 = t9 - t11;
  const double t13 = in[5] * t2;
  const double t14 = t10 - t13;
  const double t15 = w[9] = t3 * t4;
  const double t16 = w[10] = t3 * t5;
  const double t17 = w[11] = t12 + in[16] * t15 - in[19] * t16;
  const double t18 = w[12] = t14 + in[17] * t15 - in[20] * t16;
  const double t19 = w[13] = t3 * in[12];
  const double t20 = w[14] = t3 * in[13];
  const double t21 = w[15] = in[19] * t20 - (in[6] + in[16] * t19);
  const double t22 = w[16] = in[20] * t20 - (t2 + in[17] * t19);
  const double t23 = w[17] = in[16] * t20 - in[7] - in[19] * t19;
  const double t24 = w[18] = in[17] * t20 - t2 - in[20] * t19;
  const double t25 = w[19] = t4 * t3;
  const double t26 = w[20] = t5 * t3;
  const double t27 = w[21] = t12 + in[16] * t25 - in[19] * t26;
  const double t28 = w[22] = t14 + in[17] * t25 - in[20] * t26;
  const double t29 = in[4] * in[4];
  const double t30 = in[5] * in[5];
  const double t31 = w[23] = t4 * t4;
  const double t32 = w[24] = t5 * t5;
  const double t33 = w[25] = t29 * in[6] + t30 * in[7] + in[16] * t31 + in[19] * t32;
  const double t34 = w[26] = t29 * t2 + t30 * t2 + in[17] * t31 + in[20] * t32;
  const double t35 = w[27] = t4 * in[12];
  const double t36 = w[28] = t5 * in[13];
  const double t37 = w[29] = t9 + in[16] * t35 + in[19] * t36;
  const double t38 = w[30] = t10 + in[17] * t35 + in[20] * t36;
  const double t39 = w[31] = t4 * in[13];
  const double t40 = w[32] = t5 * in[12];
  const double t41 = w[33] = t11 + in[16] * t39 + in[19] * t40;
  const double t42 = w[34] = t13 + in[17] * t39 + in[20] * t40;
  const double t43 = w[35] = in[12] * t3;
  const double t44 = w[36] = in[13] * t3;
  const double t45 = w[37] = in[19] * t44 - (in[6] + in[16] * t43);
  const double t46 = w[38] = in[20] * t44 - (t2 + in[17] * t43);
  const double t47 = w[39] = in[12] * t4;
  const double t48 = w[40] = in[13] * t5;
  const double t49 = w[41] = t9 + in[16] * t47 + in[19] * t48;
  const double t50 = w[42] = t10 + in[17] * t47 + in[20] * t48;
  const double t51 = w[43] = in[6] + in[8] + in[16] * t1 + in[19] * t0;
  const double t52 = w[44] = t2 + in[10] + in[17] * t1 + in[20] * t0;
  const double t53 = w[45] = in[12] * in[13];
  const double t54 = w[46] = in[13] * in[12];
  const double t55 = w[47] = in[16] * t53 + in[19] * t54;
  const double t56 = w[48] = in[17] * t53 + in[20] * t54;
  const double t57 = w[49] = in[16] * t44 - in[7] - in[19] * t43;
  const double t58 = w[50] = in[17] * t44 - t2 - in[20] * t43;
  const double t59 = w[51] = in[13] * t4;
  const double t60 = w[52] = in[12] * t5;
  const double t61 = w[53] = t11 + in[16] * t59 + in[19] * t60;
  const double t62 = w[54] = t13 + in[17] * t59 + in[20] * t60;
  const double t63 = w[55] = in[16] * t54 + in[19] * t53;
  const double t64 = w[56] = in[17] * t54 + in[20] * t53;
  const double t65 = w[57] = in[7] + in[9] + in[16] * t0 + in[19] * t1;
  const double t66 = w[58] = t2 + in[11] + in[17] * t0 + in[20] * t1;
  const double t67 = 1.0 / in[0];
  const double t68 = 1.0 / in[1];
  const double t69 = 1.0 / in[2];
  const double t70 = 1.0 / in[3];
  const double t71 = t3 * t67;
  const double t72 = t4 * t68;
  const double t73 = t5 * t68;
  const double t74 = in[12] * t69;
  const double t75 = in[13] * t69;
  const double t76 = in[13] * t70;
  const double t77 = in[12] * t70;
  const double t78 = t3 * t71;
  const double t79 = t78 + t4 * t72 + in[12] * t74 + in[13] * t76;
  const double t80 = t78 - t4 * t73 - in[12] * t75 - in[13] * t77;
  const double t81 = t78 - t5 * t72 - in[13] * t74 - in[12] * t76;
  const double t82 = t78 + t5 * t73 + in[13] * t75 + in[12] * t77;
  const double t83 = 1.0 + in[18] * t79;
  const double t84 = in[18] * t80;
  const double t85 = in[21] * t81;
  const double t86 = 1.0 + in[21] * t82;
  const double t87 = t83 * t86 - t84 * t85;
  const double t88 = 1.0 / t87;
  const double t89 = t88 * (t79 * t86 - t80 * t85) / t87;
  const double t90 = t88 * (t83 * t82 - t84 * t81) / t87;
  const double t91 = t86 * in[18];
  const double t92 = t91 * t88;
  const double t93 = t86 * t88 - t91 * t89;
  const double t94 = t82 * in[18] * t88 - t91 * t90;
  const double t95 = t84 * in[21];
  const double t96 = t95 * t88;
  const double t97 = t80 * in[21] * t88 - t95 * t89;
  const double t98 = t84 * t88 - t95 * t90;
  const double t99 = t85 * in[18];
  const double t100 = t99 * t88;
  const double t101 = t85 * t88 - t99 * t89;
  const double t102 = t81 * in[18] * t88 - t99 * t90;
  const double t103 = t83 * in[21];
  const double t104 = t103 * t88;
  const double t105 = t79 * in[21] * t88 - t103 * t89;
  const double t106 = t83 * t88 - t103 * t90;
  const double t107 = t71 * t92 - t71 * t100;
  const double t108 = t71 * t93 - t71 * t101;
  const double t109 = t71 * t94 - t71 * t102;
  const double t110 = t71 * t104 - t71 * t96;
  const double t111 = t71 * t105 - t71 * t97;
  const double t112 = t71 * t106 - t71 * t98;
  const double t113 = w[59] = t108 * t71 + t111 * t71;
  const double t114 = w[60] = t109 * t71 + t112 * t71;
  const double t115 = w[61] = t67 - (t107 * t71 + t110 * t71);
  const double t116 = w[62] = t107 * t72 - t110 * t73;
  const double t117 = w[63] = t108 * t72 - t111 * t73;
  const double t118 = w[64] = t109 * t72 - t112 * t73;
  w[65] = -t117;
  w[66] = -t118;
  const double t121 = w[67] = t110 * t75 - t107 * t74;
  const double t122 = w[68] = t111 * t75 - t108 * t74;
  const double t123 = w[69] = t112 * t75 - t109 * t74;
  const double t124 = w[70] = t107 * t76 - t110 * t77;
  const double t125 = w[71] = t108 * t76 - t111 * t77;
  const double t126 = w[72] = t109 * t76 - t112 * t77;
  const double t127 = t72 * t92 + t73 * t100;
  const double t128 = t72 * t93 + t73 * t101;
  const double t129 = t72 * t94 + t73 * t102;
  const double t130 = t72 * t96 + t73 * t104;
  const double t131 = t72 * t97 + t73 * t105;
  const double t132 = t72 * t98 + t73 * t106;
  w[73] = t127 * t71 - t130 * t71;
  w[74] = t128 * t71 - t131 * t71;
  w[75] = t129 * t71 - t132 * t71;
  w[76] = t128 * t72 + t131 * t73;
  w[77] = t129 * t72 + t132 * t73;
  w[78] = t68 - (t127 * t72 + t130 * t73);
  const double t139 = w[79] = t127 * t74 + t130 * t75;
  const double t140 = w[80] = t128 * t74 + t131 * t75;
  const double t141 = w[81] = t129 * t74 + t132 * t75;
  const double t142 = w[82] = t127 * t76 + t130 * t77;
  const double t143 = w[83] = t128 * t76 + t131 * t77;
  const double t144 = w[84] = t129 * t76 + t132 * t77;
  const double t145 = t74 * t92 + t75 * t100;
  const double t146 = t74 * t93 + t75 * t101;
  const double t147 = t74 * t94 + t75 * t102;
  const double t148 = t74 * t96 + t75 * t104;
  const double t149 = t74 * t97 + t75 * t105;
  const double t150 = t74 * t98 + t75 * t106;
  w[85] = t148 * t71 - t145 * t71;
  w[86] = t149 * t71 - t146 * t71;
  w[87] = t150 * t71 - t147 * t71;
  w[88] = t145 * t72 + t148 * t73;
  w[89] = t146 * t72 + t149 * t73;
  w[90] = t147 * t72 + t150 * t73;
  const double t157 = w[91] = t146 * t74 + t149 * t75;
  const double t158 = w[92] = t147 * t74 + t150 * t75;
  const double t159 = w[93] = t69 - (t145 * t74 + t148 * t75);
  const double t160 = w[94] = t145 * t76 + t148 * t77;
  const double t161 = w[95] = t146 * t76 + t149 * t77;
  const double t162 = w[96] = t147 * t76 + t150 * t77;
  const double t163 = t76 * t92 + t77 * t100;
  const double t164 = t76 * t93 + t77 * t101;
  const double t165 = t76 * t94 + t77 * t102;
  const double t166 = t76 * t96 + t77 * t104;
  const double t167 = t76 * t97 + t77 * t105;
  const double t168 = t76 * t98 + t77 * t106;
  w[97] = t163 * t71 - t166 * t71;
  w[98] = t164 * t71 - t167 * t71;
  w[99] = t165 * t71 - t168 * t71;
  w[100] = t163 * t72 + t166 * t73;
  w[101] = t164 * t72 + t167 * t73;
  w[102] = t165 * t72 + t168 * t73;
  const double t175 = w[103] = t163 * t74 + t166 * t75;
  const double t176 = w[104] = t164 * t74 + t167 * t75;
  const double t177 = w[105] = t165 * t74 + t168 * t75;
  const double t178 = w[106] = t164 * t76 + t167 * t77;
  const double t179 = w[107] = t165 * t76 + t168 * t77;
  const double t180 = w[108] = t70 - (t163 * t76 + t166 * t77);
  const double t181 = w[109] = t121 * in[10];
  const double t182 = w[110] = t122 * in[10];
  w[111] = -t182;
  const double t184 = w[112] = t123 * in[10];
  w[113] = -t184;
  const double t186 = w[114] = t124 * in[11];
  const double t187 = w[115] = t125 * in[11];
  w[116] = -t187;
  const double t189 = w[117] = t126 * in[11];
  w[118] = -t189;
  const double t191 = w[119] = t139 * in[10];
  const double t192 = w[120] = t140 * in[10];
  const double t193 = w[121] = t141 * in[10];
  const double t194 = w[122] = t142 * in[11];
  const double t195 = w[123] = t143 * in[11];
  const double t196 = w[124] = t144 * in[11];
  const double t197 = w[125] = t159 * in[10];
  const double t198 = w[126] = t157 * in[10];
  const double t199 = w[127] = t158 * in[10];
  const double t200 = w[128] = t160 * in[11];
  const double t201 = w[129] = t161 * in[11];
  const double t202 = w[130] = t162 * in[11];
  const double t203 = w[131] = t175 * in[10];
  const double t204 = w[132] = t176 * in[10];
  const double t205 = w[133] = t177 * in[10];
  const double t206 = w[134] = t180 * in[11];
  const double t207 = w[135] = t178 * in[11];
  const double t208 = w[136] = t179 * in[11];
  const double t209 = t6 * t181;
  const double t210 = w[137] = t18 * t191 - t8 * t181 + t22 * t197 + t24 * t203;
  const double t211 = w[138] = t15 * t191 - t209 - t19 * t197 + t20 * t203;
  const double t212 = w[139] = t18 * t192 - t8 * t182 - t22 * t198 + t24 * t204;
  const double t213 = w[140] = t20 * t197 - (t209 + t16 * t191) - t19 * t203;
  w[141] = t18 * t193 - t8 * t184 - t22 * t199 + t24 * t205;
  const double t215 = t6 * t186;
  w[142] = t22 * t200 - (t8 * t186 + t18 * t194) + t24 * t206;
  w[143] = t20 * t206 - (t215 + t15 * t194 + t19 * t200);
  w[144] = t22 * t201 - (t8 * t187 + t18 * t195) - t24 * t207;
  w[145] = t16 * t194 - t215 + t20 * t200 - t19 * t206;
  w[146] = t22 * t202 - (t8 * t189 + t18 * t196) - t24 * t208;
  const double t221 = w[147] = t34 * t191 - t28 * t181 - t38 * t197 + t42 * t203;
  const double t222 = w[148] = t31 * t191 - t25 * t181 - t35 * t197 + t39 * t203;
  const double t223 = w[149] = t34 * t192 - t28 * t182 + t38 * t198 + t42 * t204;
  const double t224 = w[150] = t26 * t181 + t32 * t191 - t36 * t197 + t40 * t203;
  w[151] = t34 * t193 - t28 * t184 + t38 * t199 + t42 * t205;
  w[152] = t42 * t206 - (t28 * t186 + t34 * t194 + t38 * t200);
  w[153] = t39 * t206 - (t25 * t186 + t31 * t194 + t35 * t200);
  w[154] = t28 * t187 + t34 * t195 + t38 * t201 + t42 * t207;
  w[155] = t26 * t186 - t32 * t194 - t36 * t200 + t40 * t206;
  w[156] = t28 * t189 + t34 * t196 + t38 * t202 + t42 * t208;
  const double t231 = t43 * t181;
  const double t232 = t44 * t181;
  const double t233 = w[157] = t231 - t47 * t191 + t1 * t197 - t53 * t203;
  const double t234 = w[158] = t46 * t182 + t50 * t192 + t52 * t198 + t56 * t204;
  const double t235 = w[159] = t0 * t197 - (t232 + t48 * t191) - t54 * t203;
  w[160] = t46 * t184 + t50 * t193 + t52 * t199 + t56 * t205;
  const double t237 = t43 * t186;
  const double t238 = t44 * t186;
  w[161] = t50 * t194 - t46 * t186 + t52 * t200 - t56 * t206;
  w[162] = t237 + t47 * t194 + t1 * t200 - t53 * t206;
  w[163] = t50 * t195 - t46 * t187 + t52 * t201 + t56 * t207;
  w[164] = t48 * t194 - t238 + t0 * t200 - t54 * t206;
  w[165] = t50 * t196 - t46 * t189 + t52 * t202 + t56 * t208;
  const double t244 = w[166] = in[8] - (t52 * t197 - (t46 * t181 + t50 * t191) - t56 * t203);
  const double t245 = w[167] = t62 * t191 - t58 * t181 - t64 * t197 + t66 * t203;
  const double t246 = w[168] = t59 * t191 - t232 - t54 * t197 + t0 * t203;
  const double t247 = w[169] = t62 * t192 - t58 * t182 + t64 * t198 + t66 * t204;
  const double t248 = w[170] = t231 + t60 * t191 - t53 * t197 + t1 * t203;
  w[171] = t62 * t193 - t58 * t184 + t64 * t199 + t66 * t205;
  w[172] = t0 * t206 - (t238 + t59 * t194 + t54 * t200);
  w[173] = t58 * t187 + t62 * t195 + t64 * t201 + t66 * t207;
  w[174] = t237 - t60 * t194 - t53 * t200 + t1 * t206;
  w[175] = t58 * t189 + t62 * t196 + t64 * t202 + t66 * t208;
  w[176] = in[9] - (t66 * t206 - (t58 * t186 + t62 * t194 + t64 * t200));
  const double t255 = t115 * t6;
  const double t256 = t115 * t19;
  const double t257 = t115 * t20;
  w[177] = t115 * t3;
  w[178] = t113 * t3;
  w[179] = t114 * t3;
  w[180] = t116 * t25 - t255 - t121 * t43 + t124 * t44;
  w[181] = t113 * t7 + t117 * t27 + t122 * t45 + t125 * t57;
  w[182] = t121 * t44 - (t255 + t116 * t26) - t124 * t43;
  w[183] = t114 * t7 + t118 * t27 + t123 * t45 + t126 * t57;
  w[184] = t116 * t31 - t115 * t15 - t121 * t47 + t124 * t59;
  w[185] = t113 * t17 + t117 * t33 - t122 * t49 + t125 * t61;
  w[186] = t115 * t16 + t116 * t32 - t121 * t48 + t124 * t60;
  w[187] = t114 * t17 + t118 * t33 - t123 * t49 + t126 * t61;
  w[188] = t256 - t116 * t35 + t121 * t1 - t124 * t54;
  w[189] = t113 * t21 - t117 * t37 + t122 * t51 - t125 * t63;
  w[190] = t121 * t0 - (t257 + t116 * t36) - t124 * t53;
  w[191] = t114 * t21 - t118 * t37 + t123 * t51 - t126 * t63;
  w[192] = t116 * t39 - t257 - t121 * t53 + t124 * t0;
  w[193] = t113 * t23 + t117 * t41 - t122 * t55 + t125 * t65;
  w[194] = t256 + t116 * t40 - t121 * t54 + t124 * t1;
  w[195] = t114 * t23 + t118 * t41 - t123 * t55 + t126 * t65;
  w[196] = t113 * t8 + t117 * t28 + t122 * t46 + t125 * t58;
  w[197] = t114 * t8 + t118 * t28 + t123 * t46 + t126 * t58;
  w[198] = t113 * t18 + t117 * t34 - t122 * t50 + t125 * t62;
  w[199] = t114 * t18 + t118 * t34 - t123 * t50 + t126 * t62;
  w[200] = t113 * t22 - t117 * t38 + t122 * t52 - t125 * t64;
  w[201] = t114 * t22 - t118 * t38 + t123 * t52 - t126 * t64;
  w[202] = t113 * t24 + t117 * t42 - t122 * t56 + t125 * t66;
  w[203] = t114 * t24 + t118 * t42 - t123 * t56 + t126 * t66;
  w[204] = t116 * t222 - t115 * t211 + t121 * t233 + t124 * t246;
  w[205] = t113 * t210 - t115 * t212 + (t117 * t221 + t116 * t223) - (t122 * t244 + t121 * t234) + (t125 * t245 + t124 * t247);
  w[206] = t116 * t224 - t115 * t213 + t121 * t235 + t124 * t248;
}

[[gnu::noinline]] void mechanical_jacobian_part1(const double* in, double* out, double* w) noexcept {
  (void)out;
  w[207] = w[60] * w[137] - w[61] * w[141] + (w[64] * w[147] + w[62] * w[151]) - (w[69] * w[166] + w[67] * w[160]) + (w[72] * w[167] + w[70] * w[171]);
  w[208] = w[62] * w[153] - w[61] * w[143] + w[67] * w[162] + w[70] * w[172];
  w[209] = w[59] * w[142] - w[61] * w[144] + (w[63] * w[152] - w[62] * w[154]) + (w[68] * w[161] + w[67] * w[163]) - (w[71] * w[176] + w[70] * w[173]);
  w[210] = w[62] * w[155] - w[61] * w[145] + w[67] * w[164] + w[70] * w[174];
  w[211] = w[60] * w[142] - w[61] * w[146] + (w[64] * w[152] - w[62] * w[156]) + (w[69] * w[161] + w[67] * w[165]) - (w[72] * w[176] + w[70] * w[175]);
  w[212] = w[178] + w[63] * w[4] - w[68] * in[12] + w[71] * in[13];
  w[213] = w[179] + w[64] * w[4] - w[69] * in[12] + w[72] * in[13];
  w[214] = w[178] - w[63] * w[5] + w[68] * in[13] - w[71] * in[12];
  w[215] = w[179] - w[64] * w[5] + w[69] * in[13] - w[72] * in[12];
  const double t297 = w[73] * w[6];
  const double t298 = w[73] * w[13];
  const double t299 = w[73] * w[14];
  const double t300 = w[73] * w[3];
  const double t301 = w[74] * w[3];
  const double t302 = w[75] * w[3];
  w[216] = w[73] * w[7] - w[78] * w[21] - w[79] * w[37] + w[82] * w[49];
  w[217] = t297 - w[78] * w[19] + w[79] * w[35] + w[82] * w[36];
  w[218] = w[74] * w[7] + w[76] * w[21] - w[80] * w[37] + w[83] * w[49];
  w[219] = t297 + w[78] * w[20] - w[79] * w[36] - w[82] * w[35];
  w[220] = w[75] * w[7] + w[77] * w[21] - w[81] * w[37] + w[84] * w[49];
  w[221] = w[73] * w[11] - w[78] * w[25] + w[79] * w[41] + w[82] * w[53];
  w[222] = w[73] * w[9] - w[78] * w[23] + w[79] * w[39] + w[82] * w[51];
  w[223] = w[74] * w[11] + w[76] * w[25] + w[80] * w[41] + w[83] * w[53];
  w[224] = w[79] * w[40] - (w[73] * w[10] + w[78] * w[24]) + w[82] * w[52];
  w[225] = w[75] * w[11] + w[77] * w[25] + w[81] * w[41] + w[84] * w[53];
  w[226] = w[73] * w[15] + w[78] * w[29] - w[79] * w[43] - w[82] * w[55];
  w[227] = w[78] * w[27] - t298 - w[79] * w[1] - w[82] * w[46];
  w[228] = w[74] * w[15] - w[76] * w[29] - w[80] * w[43] - w[83] * w[55];
  w[229] = t299 + w[78] * w[28] - w[79] * w[0] - w[82] * w[45];
  w[230] = w[75] * w[15] - w[77] * w[29] - w[81] * w[43] - w[84] * w[55];
  w[231] = w[73] * w[17] - w[78] * w[33] + w[79] * w[47] + w[82] * w[57];
  w[232] = t299 - w[78] * w[31] + w[79] * w[45] + w[82] * w[0];
  w[233] = w[74] * w[17] + w[76] * w[33] + w[80] * w[47] + w[83] * w[57];
  w[234] = w[79] * w[46] - (t298 + w[78] * w[32]) + w[82] * w[1];
  w[235] = w[75] * w[17] + w[77] * w[33] + w[81] * w[47] + w[84] * w[57];
  w[236] = w[73] * w[8] - w[78] * w[22] - w[79] * w[38] + w[82] * w[50];
  w[237] = w[74] * w[8] + w[76] * w[22] - w[80] * w[38] + w[83] * w[50];
  w[238] = w[75] * w[8] + w[77] * w[22] - w[81] * w[38] + w[84] * w[50];
  w[239] = w[73] * w[12] - w[78] * w[26] + w[79] * w[42] + w[82] * w[54];
  w[240] = w[74] * w[12] + w[76] * w[26] + w[80] * w[42] + w[83] * w[54];
  w[241] = w[75] * w[12] + w[77] * w[26] + w[81] * w[42] + w[84] * w[54];
  w[242] = w[73] * w[16] + w[78] * w[30] - w[79] * w[44] - w[82] * w[56];
  w[243] = w[74] * w[16] - w[76] * w[30] - w[80] * w[44] - w[83] * w[56];
  w[244] = w[75] * w[16] - w[77] * w[30] - w[81] * w[44] - w[84] * w[56];
  w[245] = w[73] * w[18] - w[78] * w[34] + w[79] * w[48] + w[82] * w[58];
  w[246] = w[74] * w[18] + w[76] * w[34] + w[80] * w[48] + w[83] * w[58];
  w[247] = w[75] * w[18] + w[77] * w[34] + w[81] * w[48] + w[84] * w[58];
  w[248] = w[73] * w[137] - w[78] * w[147] + w[79] * w[166] + w[82] * w[167];
  w[249] = w[73] * w[138] - w[78] * w[148] - w[79] * w[157] + w[82] * w[168];
  w[250] = w[74] * w[137] + w[73] * w[139] + (w[76] * w[147] - w[78] * w[149]) + (w[80] * w[166] + w[79] * w[158]) + (w[83] * w[167] + w[82] * w[169]);
  w[251] = w[73] * w[140] - w[78] * w[150] - w[79] * w[159] + w[82] * w[170];
  w[252] = w[75] * w[137] + w[73] * w[141] + (w[77] * w[147] - w[78] * w[151]) + (w[81] * w[166] + w[79] * w[160]) + (w[84] * w[167] + w[82] * w[171]);
  w[253] = w[73] * w[142] - w[78] * w[152] - w[79] * w[161] - w[82] * w[176];
  w[254] = w[73] * w[143] - w[78] * w[153] - w[79] * w[162] + w[82] * w[172];
  w[255] = w[74] * w[142] + w[73] * w[144] + (w[76] * w[152] + w[78] * w[154]) - (w[80] * w[161] + w[79] * w[163]) - (w[83] * w[176] + w[82] * w[173]);
  w[256] = w[73] * w[145] - w[78] * w[155] - w[79] * w[164] + w[82] * w[174];
  w[257] = w[75] * w[142] + w[73] * w[146] + (w[77] * w[152] + w[78] * w[156]) - (w[81] * w[161] + w[79] * w[165]) - (w[84] * w[176] + w[82] * w[175]);
  w[258] = t300 - w[78] * w[4] + w[79] * in[12] + w[82] * in[13];
  w[259] = t301 + w[76] * w[4] + w[80] * in[12] + w[83] * in[13];
  w[260] = t302 + w[77] * w[4] + w[81] * in[12] + w[84] * in[13];
  w[261] = t300 + w[78] * w[5] - w[79] * in[13] - w[82] * in[12];
  w[262] = t301 - w[76] * w[5] - w[80] * in[13] - w[83] * in[12];
  w[263] = t302 - w[77] * w[5] - w[81] * in[13] - w[84] * in[12];
  const double t351 = w[85] * w[6];
  const double t352 = w[85] * w[13];
  const double t353 = w[85] * w[14];
  const double t354 = w[85] * w[3];
  const double t355 = w[86] * w[3];
  const double t356 = w[87] * w[3];
  w[264] = w[85] * w[7] - w[88] * w[21] - w[93] * w[37] - w[94] * w[49];
  w[265] = t351 - w[88] * w[19] + w[93] * w[35] - w[94] * w[36];
  w[266] = w[86] * w[7] - w[89] * w[21] + w[91] * w[37] - w[95] * w[49];
  w[267] = t351 + w[88] * w[20] - w[93] * w[36] + w[94] * w[35];
  w[268] = w[87] * w[7] - w[90] * w[21] + w[92] * w[37] - w[96] * w[49];
  w[269] = w[85] * w[11] - w[88] * w[25] + w[93] * w[41] - w[94] * w[53];
  w[270] = w[85] * w[9] - w[88] * w[23] + w[93] * w[39] - w[94] * w[51];
  w[271] = w[86] * w[11] - w[89] * w[25] - w[91] * w[41] - w[95] * w[53];
  w[272] = w[93] * w[40] - (w[85] * w[10] + w[88] * w[24]) - w[94] * w[52];
  w[273] = w[87] * w[11] - w[90] * w[25] - w[92] * w[41] - w[96] * w[53];
  w[274] = w[85] * w[15] + w[88] * w[29] - w[93] * w[43] + w[94] * w[55];
  w[275] = w[88] * w[27] - t352 - w[93] * w[1] + w[94] * w[46];
  w[276] = w[86] * w[15] + w[89] * w[29] + w[91] * w[43] + w[95] * w[55];
  w[277] = t353 + w[88] * w[28] - w[93] * w[0] + w[94] * w[45];
  w[278] = w[87] * w[15] + w[90] * w[29] + w[92] * w[43] + w[96] * w[55];
  w[279] = w[85] * w[17] - w[88] * w[33] + w[93] * w[47] - w[94] * w[57];
  w[280] = t353 - w[88] * w[31] + w[93] * w[45] - w[94] * w[0];
  w[281] = w[86] * w[17] - w[89] * w[33] - w[91] * w[47] - w[95] * w[57];
  w[282] = w[93] * w[46] - (t352 + w[88] * w[32]) - w[94] * w[1];
  w[283] = w[87] * w[17] - w[90] * w[33] - w[92] * w[47] - w[96] * w[57];
  w[284] = w[85] * w[8] - w[88] * w[22] - w[93] * w[38] - w[94] * w[50];
  w[285] = w[86] * w[8] - w[89] * w[22] + w[91] * w[38] - w[95] * w[50];
  w[286] = w[87] * w[8] - w[90] * w[22] + w[92] * w[38] - w[96] * w[50];
  w[287] = w[85] * w[12] - w[88] * w[26] + w[93] * w[42] - w[94] * w[54];
  w[288] = w[86] * w[12] - w[89] * w[26] - w[91] * w[42] - w[95] * w[54];
  w[289] = w[87] * w[12] - w[90] * w[26] - w[92] * w[42] - w[96] * w[54];
  w[290] = w[85] * w[16] + w[88] * w[30] - w[93] * w[44] + w[94] * w[56];
  w[291] = w[86] * w[16] + w[89] * w[30] + w[91] * w[44] + w[95] * w[56];
  w[292] = w[87] * w[16] + w[90] * w[30] + w[92] * w[44] + w[96] * w[56];
  w[293] = w[85] * w[18] - w[88] * w[34] + w[93] * w[48] - w[94] * w[58];
  w[294] = w[86] * w[18] - w[89] * w[34] - w[91] * w[48] - w[95] * w[58];
  w[295] = w[87] * w[18] - w[90] * w[34] - w[92] * w[48] - w[96] * w[58];
  w[296] = w[85] * w[137] - w[88] * w[147] + w[93] * w[166] - w[94] * w[167];
  w[297] = w[85] * w[138] - w[88] * w[148] - w[93] * w[157] - w[94] * w[168];
  w[298] = w[86] * w[137] + w[85] * w[139] - (w[89] * w[147] + w[88] * w[149]) + (w[93] * w[158] - w[91] * w[166]) - (w[95] * w[167] + w[94] * w[169]);
  w[299] = w[85] * w[140] - w[88] * w[150] - w[93] * w[159] - w[94] * w[170];
  w[300] = w[87] * w[137] + w[85] * w[141] - (w[90] * w[147] + w[88] * w[151]) + (w[93] * w[160] - w[92] * w[166]) - (w[96] * w[167] + w[94] * w[171]);
  w[301] = w[85] * w[142] - w[88] * w[152] - w[93] * w[161] + w[94] * w[176];
  w[302] = w[85] * w[143] - w[88] * w[153] - w[93] * w[162] - w[94] * w[172];
  w[303] = w[86] * w[142] + w[85] * w[144] + (w[88] * w[154] - w[89] * w[152]) + (w[91] * w[161] - w[93] * w[163]) + (w[95] * w[176] + w[94] * w[173]);
  w[304] = w[85] * w[145] - w[88] * w[155] - w[93] * w[164] - w[94] * w[174];
  w[305] = w[87] * w[142] + w[85] * w[146] + (w[88] * w[156] - w[90] * w[152]) + (w[92] * w[161] - w[93] * w[165]) + (w[96] * w[176] + w[94] * w[175]);
  w[306] = t354 - w[88] * w[4] + w[93] * in[12] - w[94] * in[13];
  w[307] = t355 - w[89] * w[4] - w[91] * in[12] - w[95] * in[13];
  w[308] = t356 - w[90] * w[4] - w[92] * in[12] - w[96] * in[13];
  w[309] = t354 + w[88] * w[5] - w[93] * in[13] + w[94] * in[12];
  w[310] = t355 + w[89] * w[5] + w[91] * in[13] + w[95] * in[12];
  w[311] = t356 + w[90] * w[5] + w[92] * in[13] + w[96] * in[12];
  const double t405 = w[97] * w[6];
  const double t406 = w[97] * w[13];
  const double t407 = w[97] * w[14];
  w[312] = w[97] * w[3];
  w[313] = w[98] * w[3];
  w[314] = w[99] * w[3];
  w[315] = w[97] * w[7] + w[100] * w[21] - w[103] * w[37] - w[108] * w[49];
  w[316] = t405 + w[100] * w[19] + w[103] * w[35] - w[108] * w[36];
  w[317] = w[98] * w[7] + w[101] * w[21] - w[104] * w[37] + w[106] * w[49];
  w[318] = t405 - w[100] * w[20] - w[103] * w[36] + w[108] * w[35];
  w[319] = w[99] * w[7] + w[102] * w[21] - w[105] * w[37] + w[107] * w[49];
  w[320] = w[97] * w[11] + w[100] * w[25] + w[103] * w[41] - w[108] * w[53];
  w[321] = w[97] * w[9] + w[100] * w[23] + w[103] * w[39] - w[108] * w[51];
  w[322] = w[98] * w[11] + w[101] * w[25] + w[104] * w[41] + w[106] * w[53];
  w[323] = w[100] * w[24] - w[97] * w[10] + w[103] * w[40] - w[108] * w[52];
  w[324] = w[99] * w[11] + w[102] * w[25] + w[105] * w[41] + w[107] * w[53];
  w[325] = w[97] * w[15] - w[100] * w[29] - w[103] * w[43] + w[108] * w[55];
  w[326] = w[108] * w[46] - (t406 + w[100] * w[27] + w[103] * w[1]);
  w[327] = w[98] * w[15] - w[101] * w[29] - w[104] * w[43] - w[106] * w[55];
  w[328] = t407 - w[100] * w[28] - w[103] * w[0] + w[108] * w[45];
  w[329] = w[99] * w[15] - w[102] * w[29] - w[105] * w[43] - w[107] * w[55];
  w[330] = w[97] * w[17] + w[100] * w[33] + w[103] * w[47] - w[108] * w[57];
  w[331] = t407 + w[100] * w[31] + w[103] * w[45] - w[108] * w[0];
  w[332] = w[98] * w[17] + w[101] * w[33] + w[104] * w[47] + w[106] * w[57];
  w[333] = w[100] * w[32] - t406 + w[103] * w[46] - w[108] * w[1];
  w[334] = w[99] * w[17] + w[102] * w[33] + w[105] * w[47] + w[107] * w[57];
  w[335] = w[97] * w[8] + w[100] * w[22] - w[103] * w[38] - w[108] * w[50];
  w[336] = w[98] * w[8] + w[101] * w[22] - w[104] * w[38] + w[106] * w[50];
  w[337] = w[99] * w[8] + w[102] * w[22] - w[105] * w[38] + w[107] * w[50];
  w[338] = w[97] * w[12] + w[100] * w[26] + w[103] * w[42] - w[108] * w[54];
  w[339] = w[98] * w[12] + w[101] * w[26] + w[104] * w[42] + w[106] * w[54];
  w[340] = w[99] * w[12] + w[102] * w[26] + w[105] * w[42] + w[107] * w[54];
  w[341] = w[97] * w[16] - w[100] * w[30] - w[103] * w[44] + w[108] * w[56];
}

[[gnu::noinline]] void mechanical_jacobian_part2(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t438 = w[342] = w[98] * w[16] - w[101] * w[30] - w[104] * w[44] - w[106] * w[56];
  const double t439 = w[343] = w[99] * w[16] - w[102] * w[30] - w[105] * w[44] - w[107] * w[56];
  const double t440 = w[97] * w[18] + w[100] * w[34] + w[103] * w[48] - w[108] * w[58];
  const double t441 = w[344] = w[98] * w[18] + w[101] * w[34] + w[104] * w[48] + w[106] * w[58];
  const double t442 = w[345] = w[99] * w[18] + w[102] * w[34] + w[105] * w[48] + w[107] * w[58];
  const double t443 = w[346] = w[97] * w[137] + w[100] * w[147] + w[103] * w[166] - w[108] * w[167];
  const double t444 = w[347] = w[97] * w[138] + w[100] * w[148] - w[103] * w[157] - w[108] * w[168];
  const double t445 = w[348] = w[98] * w[137] + w[97] * w[139] + (w[101] * w[147] + w[100] * w[149]) + (w[104] * w[166] + w[103] * w[158]) + (w[106] * w[167] - w[108] * w[169]);
  const double t446 = w[349] = w[97] * w[140] + w[100] * w[150] - w[103] * w[159] - w[108] * w[170];
  const double t447 = w[350] = w[99] * w[137] + w[97] * w[141] + (w[102] * w[147] + w[100] * w[151]) + (w[105] * w[166] + w[103] * w[160]) + (w[107] * w[167] - w[108] * w[171]);
  const double t448 = w[351] = w[97] * w[142] + w[100] * w[152] - w[103] * w[161] + w[108] * w[176];
  const double t449 = w[352] = w[97] * w[143] + w[100] * w[153] - w[103] * w[162] - w[108] * w[172];
  const double t450 = w[353] = w[98] * w[142] + w[97] * w[144] + (w[101] * w[152] - w[100] * w[154]) - (w[104] * w[161] + w[103] * w[163]) + (w[108] * w[173] - w[106] * w[176]);
  const double t451 = w[354] = w[97] * w[145] + w[100] * w[155] - w[103] * w[164] - w[108] * w[174];
  const double t452 = w[355] = w[99] * w[142] + w[97] * w[146] + (w[102] * w[152] - w[100] * w[156]) - (w[105] * w[161] + w[103] * w[165]) + (w[108] * w[175] - w[107] * w[176]);
  const double t453 = w[356] = w[312] + w[100] * w[4] + w[103] * in[12] - w[108] * in[13];
  const double t454 = w[357] = w[313] + w[101] * w[4] + w[104] * in[12] + w[106] * in[13];
  const double t455 = w[358] = w[314] + w[102] * w[4] + w[105] * in[12] + w[107] * in[13];
  const double t456 = w[359] = w[312] - w[100] * w[5] - w[103] * in[13] + w[108] * in[12];
  const double t457 = w[360] = w[313] - w[101] * w[5] - w[104] * in[13] - w[106] * in[12];
  const double t458 = w[361] = w[314] - w[102] * w[5] - w[105] * in[13] - w[107] * in[12];
  const double t459 = w[3] * (w[62] * w[21] - w[61] * w[7] + w[67] * w[37] + w[70] * w[49]);
  const double t460 = w[3] * w[180];
  const double t461 = w[3] * w[181];
  const double t462 = w[362] = w[3] * w[182];
  const double t463 = w[3] * w[183];
  const double t464 = w[3] * (w[62] * w[25] - w[61] * w[11] - w[67] * w[41] + w[70] * w[53]);
  const double t465 = w[3] * w[184];
  const double t466 = w[3] * w[185];
  const double t467 = w[363] = w[3] * w[186];
  const double t468 = w[3] * w[187];
  const double t469 = w[3] * (w[67] * w[43] - (w[61] * w[15] + w[62] * w[29]) - w[70] * w[55]);
  const double t470 = w[3] * w[188];
  const double t471 = w[3] * w[189];
  const double t472 = w[364] = w[3] * w[190];
  const double t473 = w[3] * w[191];
  const double t474 = w[3] * (w[62] * w[33] - w[61] * w[17] - w[67] * w[47] + w[70] * w[57]);
  const double t475 = w[3] * w[192];
  const double t476 = w[3] * w[193];
  const double t477 = w[365] = w[3] * w[194];
  const double t478 = w[3] * w[195];
  const double t479 = w[3] * (w[62] * w[22] - w[61] * w[8] + w[67] * w[38] + w[70] * w[50]);
  const double t480 = w[3] * w[196];
  const double t481 = w[3] * w[197];
  const double t482 = w[3] * (w[62] * w[26] - w[61] * w[12] - w[67] * w[42] + w[70] * w[54]);
  const double t483 = w[3] * w[198];
  const double t484 = w[3] * w[199];
  const double t485 = w[3] * (w[67] * w[44] - (w[61] * w[16] + w[62] * w[30]) - w[70] * w[56]);
  const double t486 = w[3] * w[200];
  const double t487 = w[3] * w[201];
  const double t488 = w[3] * (w[62] * w[34] - w[61] * w[18] - w[67] * w[48] + w[70] * w[58]);
  const double t489 = w[3] * w[202];
  const double t490 = w[3] * w[203];
  const double t491 = w[366] = w[3] * (w[62] * w[147] - w[61] * w[137] - w[67] * w[166] + w[70] * w[167]);
  const double t492 = w[3] * w[204];
  const double t493 = w[367] = w[3] * w[205];
  const double t494 = w[368] = w[3] * w[206];
  const double t495 = w[369] = w[3] * w[207];
  const double t496 = w[370] = w[3] * (w[62] * w[152] - w[61] * w[142] + w[67] * w[161] - w[70] * w[176]);
  const double t497 = w[3] * w[208];
  const double t498 = w[371] = w[3] * w[209];
  const double t499 = w[372] = w[3] * w[210];
  const double t500 = w[373] = w[3] * w[211];
  const double t501 = w[3] * w[62];
  const double t502 = w[3] * w[63];
  const double t503 = w[3] * w[64];
  const double t504 = w[3] * w[109];
  const double t505 = w[3] * w[110];
  const double t506 = w[3] * w[112];
  const double t507 = w[3] * w[114];
  const double t508 = w[3] * w[115];
  const double t509 = w[3] * w[117];
  const double t510 = w[374] = w[3] * (w[62] * w[4] - w[177] - w[67] * in[12] + w[70] * in[13]);
  const double t511 = w[375] = w[3] * w[212];
  const double t512 = w[376] = w[3] * w[213];
  const double t513 = w[377] = w[3] * (w[67] * in[13] - (w[177] + w[62] * w[5]) - w[70] * in[12]);
  const double t514 = w[378] = w[3] * w[214];
  const double t515 = w[379] = w[3] * w[215];
  const double t516 = w[4] * w[119] - t504 - in[12] * w[125] + in[13] * w[131];
  const double t517 = w[4] * w[120] - t505 + in[12] * w[126] + in[13] * w[132];
  const double t518 = w[4] * w[121] - t506 + in[12] * w[127] + in[13] * w[133];
  const double t519 = in[13] * w[134] - (t507 + w[4] * w[122] + in[12] * w[128]);
  const double t520 = t508 + w[4] * w[123] + in[12] * w[129] + in[13] * w[135];
  const double t521 = t509 + w[4] * w[124] + in[12] * w[130] + in[13] * w[136];
  w[380] = t459 + w[4] * w[216] - in[12] * w[264] + in[13] * w[315] + in[18] * (t461 + w[4] * w[218] - in[12] * w[266] + in[13] * w[317]);
  w[381] = in[18] * (t462 + w[4] * w[219] - in[12] * w[267] + in[13] * w[318]);
  w[382] = in[18] * (t463 + w[4] * w[220] - in[12] * w[268] + in[13] * w[319]);
  w[383] = t464 + w[4] * w[221] - in[12] * w[269] + in[13] * w[320] + in[18] * (t466 + w[4] * w[223] - in[12] * w[271] + in[13] * w[322]);
  w[384] = in[18] * (t467 + w[4] * w[224] - in[12] * w[272] + in[13] * w[323]);
  w[385] = in[18] * (t468 + w[4] * w[225] - in[12] * w[273] + in[13] * w[324]);
  w[386] = t469 + w[4] * w[226] - in[12] * w[274] + in[13] * w[325] + in[18] * (t471 + w[4] * w[228] - in[12] * w[276] + in[13] * w[327]);
  w[387] = in[18] * (t472 + w[4] * w[229] - in[12] * w[277] + in[13] * w[328]);
  w[388] = in[18] * (t473 + w[4] * w[230] - in[12] * w[278] + in[13] * w[329]);
  w[389] = t474 + w[4] * w[231] - in[12] * w[279] + in[13] * w[330] + in[18] * (t476 + w[4] * w[233] - in[12] * w[281] + in[13] * w[332]);
  w[390] = in[18] * (t477 + w[4] * w[234] - in[12] * w[282] + in[13] * w[333]);
  w[391] = in[18] * (t478 + w[4] * w[235] - in[12] * w[283] + in[13] * w[334]);
  w[392] = t479 + w[4] * w[236] - in[12] * w[284] + in[13] * w[335] + in[18] * (t480 + w[4] * w[237] - in[12] * w[285] + in[13] * w[336]);
  w[393] = in[18] * (t481 + w[4] * w[238] - in[12] * w[286] + in[13] * w[337]);
  w[394] = t482 + w[4] * w[239] - in[12] * w[287] + in[13] * w[338] + in[18] * (t483 + w[4] * w[240] - in[12] * w[288] + in[13] * w[339]);
  w[395] = in[18] * (t484 + w[4] * w[241] - in[12] * w[289] + in[13] * w[340]);
  w[396] = t485 + w[4] * w[242] - in[12] * w[290] + in[13] * w[341] + in[18] * (t486 + w[4] * w[243] - in[12] * w[291] + in[13] * t438);
  w[397] = in[18] * (t487 + w[4] * w[244] - in[12] * w[292] + in[13] * t439);
  w[398] = t488 + w[4] * w[245] - in[12] * w[293] + in[13] * t440 + in[18] * (t489 + w[4] * w[246] - in[12] * w[294] + in[13] * t441);
  w[399] = in[18] * (t490 + w[4] * w[247] - in[12] * w[295] + in[13] * t442);
  w[400] = in[18] * (t494 + w[4] * w[251] - in[12] * w[299] + in[13] * t446);
  w[401] = in[18] * (t499 + w[4] * w[256] - in[12] * w[304] + in[13] * t451);
  w[402] = w[4] * w[78] - t501 - in[12] * w[88] - in[13] * w[100] - in[18] * (t502 + w[4] * w[76] + in[12] * w[89] + in[13] * w[101]);
  w[403] = in[18] * (t503 + w[4] * w[77] + in[12] * w[90] + in[13] * w[102]);
  w[404] = t516 + in[18] * t517;
  w[405] = in[18] * t518;
  w[406] = t519 - in[18] * t520;
  w[407] = in[18] * t521;
  w[408] = t510 + w[4] * w[258] - in[12] * w[306] + in[13] * t453 + in[18] * (t511 + w[4] * w[259] - in[12] * w[307] + in[13] * t454);
  w[409] = in[18] * (t512 + w[4] * w[260] - in[12] * w[308] + in[13] * t455);
  w[410] = t513 + w[4] * w[261] - in[12] * w[309] + in[13] * t456 + in[18] * (t514 + w[4] * w[262] - in[12] * w[310] + in[13] * t457);
  w[411] = in[18] * (t515 + w[4] * w[263] - in[12] * w[311] + in[13] * t458);
  w[412] = in[18] * (t460 + w[4] * w[217] - in[12] * w[265] + in[13] * w[316]) + w[3];
  w[413] = in[18] * (t465 + w[4] * w[222] - in[12] * w[270] + in[13] * w[321]) + w[4];
  w[414] = in[18] * (t470 + w[4] * w[227] - in[12] * w[275] + in[13] * w[326]) - in[12];
  w[415] = in[18] * (t475 + w[4] * w[232] - in[12] * w[280] + in[13] * w[331]) + in[13];
  w[416] = in[18] * (t492 + w[4] * w[249] - in[12] * w[297] + in[13] * t444) + t516;
  w[417] = t491 + w[4] * w[248] - in[12] * w[296] + in[13] * t443 + in[18] * (t493 + w[4] * w[250] - in[12] * w[298] + in[13] * t445) + in[17] * t517;
  w[418] = in[18] * (t495 + w[4] * w[252] - in[12] * w[300] + in[13] * t447) + in[17] * t518;
  w[419] = in[18] * (t497 + w[4] * w[254] - in[12] * w[302] + in[13] * t449) + t519;
  w[420] = t496 + w[4] * w[253] - in[12] * w[301] + in[13] * t448 + in[18] * (t498 + w[4] * w[255] - in[12] * w[303] + in[13] * t450) - in[17] * t520;
  w[421] = in[18] * (t500 + w[4] * w[257] - in[12] * w[305] + in[13] * t452) - in[17] * t521;
  const double t564 = w[422] = in[13] * w[125] - (t504 + w[5] * w[119]) - in[12] * w[131];
  const double t565 = w[423] = t505 + w[5] * w[120] + in[13] * w[126] + in[12] * w[132];
  const double t566 = w[424] = t506 + w[5] * w[121] + in[13] * w[127] + in[12] * w[133];
  const double t567 = w[425] = w[5] * w[122] - t507 + in[13] * w[128] - in[12] * w[134];
  const double t568 = w[426] = w[5] * w[123] - t508 + in[13] * w[129] + in[12] * w[135];
  const double t569 = w[427] = w[5] * w[124] - t509 + in[13] * w[130] + in[12] * w[136];
  w[428] = in[21] * (t460 - w[5] * w[217] + in[13] * w[265] - in[12] * w[316]);
  w[429] = in[21] * (t461 - w[5] * w[218] + in[13] * w[266] - in[12] * w[317]);
  w[430] = t459 - w[5] * w[216] + in[13] * w[264] - in[12] * w[315] + in[21] * (t463 - w[5] * w[220] + in[13] * w[268] - in[12] * w[319]);
  w[431] = in[21] * (t465 - w[5] * w[222] + in[13] * w[270] - in[12] * w[321]);
  w[432] = in[21] * (t466 - w[5] * w[223] + in[13] * w[271] - in[12] * w[322]);
  w[433] = t464 - w[5] * w[221] + in[13] * w[269] - in[12] * w[320] + in[21] * (t468 - w[5] * w[225] + in[13] * w[273] - in[12] * w[324]);
  w[434] = in[21] * (t470 - w[5] * w[227] + in[13] * w[275] - in[12] * w[326]);
  w[435] = in[21] * (t471 - w[5] * w[228] + in[13] * w[276] - in[12] * w[327]);
  w[436] = t469 - w[5] * w[226] + in[13] * w[274] - in[12] * w[325] + in[21] * (t473 - w[5] * w[230] + in[13] * w[278] - in[12] * w[329]);
  w[437] = in[21] * (t475 - w[5] * w[232] + in[13] * w[280] - in[12] * w[331]);
  w[438] = in[21] * (t476 - w[5] * w[233] + in[13] * w[281] - in[12] * w[332]);
  w[439] = t474 - w[5] * w[231] + in[13] * w[279] - in[12] * w[330] + in[21] * (t478 - w[5] * w[235] + in[13] * w[283] - in[12] * w[334]);
  w[440] = in[21] * (t480 - w[5] * w[237] + in[13] * w[285] - in[12] * w[336]);
  w[441] = t479 - w[5] * w[236] + in[13] * w[284] - in[12] * w[335] + in[21] * (t481 - w[5] * w[238] + in[13] * w[286] - in[12] * w[337]);
  w[442] = in[21] * (t483 - w[5] * w[240] + in[13] * w[288] - in[12] * w[339]);
  w[443] = t482 - w[5] * w[239] + in[13] * w[287] - in[12] * w[338] + in[21] * (t484 - w[5] * w[241] + in[13] * w[289] - in[12] * w[340]);
  w[444] = in[21] * (t486 - w[5] * w[243] + in[13] * w[291] - in[12] * t438);
  w[445] = t485 - w[5] * w[242] + in[13] * w[290] - in[12] * w[341] + in[21] * (t487 - w[5] * w[244] + in[13] * w[292] - in[12] * t439);
  w[446] = in[21] * (t489 - w[5] * w[246] + in[13] * w[294] - in[12] * t441);
  w[447] = t488 - w[5] * w[245] + in[13] * w[293] - in[12] * t440 + in[21] * (t490 - w[5] * w[247] + in[13] * w[295] - in[12] * t442);
  w[448] = in[21] * (t492 - w[5] * w[249] + in[13] * w[297] - in[12] * t444);
  w[449] = in[21] * (t497 - w[5] * w[254] + in[13] * w[302] - in[12] * t449);
  w[450] = in[21] * (w[5] * w[76] - t502 + in[13] * w[89] + in[12] * w[101]);
  w[451] = in[13] * w[88] - (t501 + w[5] * w[78]) + in[12] * w[100] + in[21] * (w[5] * w[77] - t503 + in[13] * w[90] + in[12] * w[102]);
  w[452] = in[21] * t565;
  w[453] = t564 - in[21] * t566;
  w[454] = in[21] * t568;
  w[455] = t567 + in[21] * t569;
}

[[gnu::noinline]] void mechanical_jacobian_part3(const double* in, double* out, double* w) noexcept {
  const double t598 = in[21] * (w[375] - w[5] * w[259] + in[13] * w[307] - in[12] * w[357]);
  const double t599 = w[374] - w[5] * w[258] + in[13] * w[306] - in[12] * w[356] + in[21] * (w[376] - w[5] * w[260] + in[13] * w[308] - in[12] * w[358]);
  const double t600 = in[21] * (w[378] - w[5] * w[262] + in[13] * w[310] - in[12] * w[360]);
  const double t601 = w[377] - w[5] * w[261] + in[13] * w[309] - in[12] * w[359] + in[21] * (w[379] - w[5] * w[263] + in[13] * w[311] - in[12] * w[361]);
  const double t602 = in[21] * (w[362] - w[5] * w[219] + in[13] * w[267] - in[12] * w[318]) + w[3];
  const double t603 = in[21] * (w[363] - w[5] * w[224] + in[13] * w[272] - in[12] * w[323]) - w[5];
  const double t604 = in[21] * (w[364] - w[5] * w[229] + in[13] * w[277] - in[12] * w[328]) + in[13];
  const double t605 = in[21] * (w[365] - w[5] * w[234] + in[13] * w[282] - in[12] * w[333]) - in[12];
  const double t606 = in[21] * (w[367] - w[5] * w[250] + in[13] * w[298] - in[12] * w[348]) - in[20] * w[423];
  const double t607 = in[21] * (w[368] - w[5] * w[251] + in[13] * w[299] - in[12] * w[349]) + w[422];
  const double t608 = w[366] - w[5] * w[248] + in[13] * w[296] - in[12] * w[346] + in[21] * (w[369] - w[5] * w[252] + in[13] * w[300] - in[12] * w[350]) - in[20] * w[424];
  const double t609 = in[21] * (w[371] - w[5] * w[255] + in[13] * w[303] - in[12] * w[353]) + in[20] * w[426];
  const double t610 = in[21] * (w[372] - w[5] * w[256] + in[13] * w[304] - in[12] * w[354]) + w[425];
  const double t611 = w[370] - w[5] * w[253] + in[13] * w[301] - in[12] * w[351] + in[21] * (w[373] - w[5] * w[257] + in[13] * w[305] - in[12] * w[355]) + in[20] * w[427];
  const double t612 = in[13] * w[428] - in[12] * w[412];
  const double t613 = in[13] * t602 - in[12] * w[381];
  const double t614 = in[13] * w[431] - in[12] * w[413];
  const double t615 = in[13] * t603 - in[12] * w[384];
  const double t616 = in[13] * w[434] - in[12] * w[414];
  const double t617 = in[13] * t604 - in[12] * w[387];
  const double t618 = in[13] * w[437] - in[12] * w[415];
  const double t619 = in[13] * t605 - in[12] * w[390];
  const double t620 = in[13] * w[412] - in[12] * w[428];
  const double t621 = in[13] * w[381] - in[12] * t602;
  const double t622 = in[13] * w[413] - in[12] * w[431];
  const double t623 = in[13] * w[384] - in[12] * t603;
  const double t624 = in[13] * w[414] - in[12] * w[434];
  const double t625 = in[13] * w[387] - in[12] * t604;
  const double t626 = in[13] * w[415] - in[12] * w[437];
  const double t627 = in[13] * w[390] - in[12] * t605;
  out[192] = w[180];
  out[194] = w[181];
  out[195] = w[182];
  out[197] = w[183];
  out[198] = w[184];
  out[200] = w[185];
  out[201] = w[186];
  out[203] = w[187];
  out[204] = w[188];
  out[206] = w[189];
  out[207] = w[190];
  out[209] = w[191];
  out[210] = w[192];
  out[212] = w[193];
  out[213] = w[194];
  out[215] = w[195];
  out[217] = w[180];
  out[218] = w[196];
  out[220] = w[182];
  out[221] = w[197];
  out[223] = w[184];
  out[224] = w[198];
  out[226] = w[186];
  out[227] = w[199];
  out[229] = w[188];
  out[230] = w[200];
  out[232] = w[190];
  out[233] = w[201];
  out[235] = w[192];
  out[236] = w[202];
  out[238] = w[194];
  out[239] = w[203];
  out[240] = w[217];
  out[242] = w[218];
  out[243] = w[219];
  out[245] = w[220];
  out[246] = w[222];
  out[248] = w[223];
  out[249] = w[224];
  out[251] = w[225];
  out[252] = w[227];
  out[254] = w[228];
  out[255] = w[229];
  out[257] = w[230];
  out[258] = w[232];
  out[260] = w[233];
  out[261] = w[234];
  out[263] = w[235];
  out[265] = w[217];
  out[266] = w[237];
  out[268] = w[219];
  out[269] = w[238];
  out[271] = w[222];
  out[272] = w[240];
  out[274] = w[224];
  out[275] = w[241];
  out[277] = w[227];
  out[278] = w[243];
  out[280] = w[229];
  out[281] = w[244];
  out[283] = w[232];
  out[284] = w[246];
  out[286] = w[234];
  out[287] = w[247];
  out[288] = w[265];
  out[290] = w[266];
  out[291] = w[267];
  out[293] = w[268];
  out[294] = w[270];
  out[296] = w[271];
  out[297] = w[272];
  out[299] = w[273];
  out[300] = w[275];
  out[302] = w[276];
  out[303] = w[277];
  out[305] = w[278];
  out[306] = w[280];
  out[308] = w[281];
  out[309] = w[282];
  out[311] = w[283];
  out[313] = w[265];
  out[314] = w[285];
  out[316] = w[267];
  out[317] = w[286];
  out[319] = w[270];
  out[320] = w[288];
  out[322] = w[272];
  out[323] = w[289];
  out[325] = w[275];
  out[326] = w[291];
  out[328] = w[277];
  out[329] = w[292];
  out[331] = w[280];
  out[332] = w[294];
  out[334] = w[282];
  out[335] = w[295];
  out[336] = w[316];
  out[338] = w[317];
  out[339] = w[318];
  out[341] = w[319];
  out[342] = w[321];
  out[344] = w[322];
  out[345] = w[323];
  out[347] = w[324];
  out[348] = w[326];
  out[350] = w[327];
  out[351] = w[328];
  out[353] = w[329];
  out[354] = w[331];
  out[356] = w[332];
  out[357] = w[333];
  out[359] = w[334];
  out[361] = w[316];
  out[362] = w[336];
  out[364] = w[318];
  out[365] = w[337];
  out[367] = w[321];
  out[368] = w[339];
  out[370] = w[323];
  out[371] = w[340];
  out[373] = w[326];
  out[374] = w[342];
  out[376] = w[328];
  out[377] = w[343];
  out[379] = w[331];
  out[380] = w[344];
  out[382] = w[333];
  out[383] = w[345];
  out[386] = w[111];
  out[389] = w[113];
  out[392] = w[116];
  out[395] = w[118];
  out[404] = w[120];
  out[407] = w[121];
  out[410] = -w[123];
  out[413] = -w[124];
  out[422] = -w[126];
  out[425] = -w[127];
  out[428] = w[129];
  out[431] = w[130];
  out[440] = w[132];
  out[443] = w[133];
  out[446] = -w[135];
  out[449] = -w[136];
  out[457] = w[204];
  out[458] = w[205];
  out[460] = w[206];
  out[461] = w[207];
  out[463] = w[208];
  out[464] = w[209];
  out[466] = w[210];
  out[467] = w[211];
  out[470] = w[65];
  out[473] = w[66];
  out[475] = w[249];
  out[476] = w[250];
  out[478] = w[251];
  out[479] = w[252];
  out[481] = w[254];
  out[482] = w[255];
  out[484] = w[256];
  out[485] = w[257];
  out[488] = -w[76];
  out[491] = -w[77];
  out[493] = w[297];
  out[494] = w[298];
  out[496] = w[299];
  out[497] = w[300];
  out[499] = w[302];
  out[500] = w[303];
  out[502] = w[304];
  out[503] = w[305];
  out[506] = w[89];
  out[509] = w[90];
  out[511] = w[347];
  out[512] = w[348];
  out[514] = w[349];
  out[515] = w[350];
  out[517] = w[352];
  out[518] = w[353];
  out[520] = w[354];
  out[521] = w[355];
  out[524] = -w[101];
  out[527] = -w[102];
  out[624] = w[180];
  out[626] = w[181];
  out[627] = w[182];
  out[629] = w[183];
  out[630] = w[184];
  out[632] = w[185];
  out[633] = w[186];
  out[635] = w[187];
  out[636] = w[188];
  out[638] = w[189];
  out[639] = w[190];
  out[641] = w[191];
  out[642] = w[192];
  out[644] = w[193];
  out[645] = w[194];
  out[647] = w[195];
  out[649] = w[180];
  out[650] = w[196];
  out[652] = w[182];
  out[653] = w[197];
  out[655] = w[184];
  out[656] = w[198];
  out[658] = w[186];
  out[659] = w[199];
  out[661] = w[188];
  out[662] = w[200];
  out[664] = w[190];
  out[665] = w[201];
  out[667] = w[192];
  out[668] = w[202];
  out[670] = w[194];
  out[671] = w[203];
  out[768] = t612;
  out[770] = in[13] * w[429] - in[12] * w[380];
  out[771] = t613;
  out[773] = in[13] * w[430] - in[12] * w[382];
  out[774] = t614;
  out[776] = in[13] * w[432] - in[12] * w[383];
  out[777] = t615;
  out[779] = in[13] * w[433] - in[12] * w[385];
  out[780] = t616;
  out[782] = in[13] * w[435] - in[12] * w[386];
  out[783] = t617;
  out[785] = in[13] * w[436] - in[12] * w[388];
  out[786] = t618;
  out[788] = in[13] * w[438] - in[12] * w[389];
  out[789] = t619;
  out[791] = in[13] * w[439] - in[12] * w[391];
  out[793] = t612;
  out[794] = in[13] * w[440] - in[12] * w[392];
  out[796] = t613;
  out[797] = in[13] * w[441] - in[12] * w[393];
  out[799] = t614;
  out[800] = in[13] * w[442] - in[12] * w[394];
  out[802] = t615;
  out[803] = in[13] * w[443] - in[12] * w[395];
  out[805] = t616;
  out[806] = in[13] * w[444] - in[12] * w[396];
  out[808] = t617;
  out[809] = in[13] * w[445] - in[12] * w[397];
  out[811] = t618;
  out[812] = in[13] * w[446] - in[12] * w[398];
  out[814] = t619;
  out[815] = in[13] * w[447] - in[12] * w[399];
  out[816] = t620;
  out[818] = in[13] * w[380] - in[12] * w[429];
  out[819] = t621;
  out[821] = in[13] * w[382] - in[12] * w[430];
  out[822] = t622;
  out[824] = in[13] * w[383] - in[12] * w[432];
  out[825] = t623;
  out[827] = in[13] * w[385] - in[12] * w[433];
  out[828] = t624;
  out[830] = in[13] * w[386] - in[12] * w[435];
  out[831] = t625;
  out[833] = in[13] * w[388] - in[12] * w[436];
  out[834] = t626;
  out[836] = in[13] * w[389] - in[12] * w[438];
  out[837] = t627;
  out[839] = in[13] * w[391] - in[12] * w[439];
  out[841] = t620;
  out[842] = in[13] * w[392] - in[12] * w[440];
  out[844] = t621;
  out[845] = in[13] * w[393] - in[12] * w[441];
  out[847] = t622;
  out[848] = in[13] * w[394] - in[12] * w[442];
  out[850] = t623;
  out[851] = in[13] * w[395] - in[12] * w[443];
  out[853] = t624;
  out[854] = in[13] * w[396] - in[12] * w[444];
  out[856] = t625;
  out[857] = in[13] * w[397] - in[12] * w[445];
  out[859] = t626;
  out[860] = in[13] * w[398] - in[12] * w[446];
  out[862] = t627;
  out[863] = in[13] * w[399] - in[12] * w[447];
  out[997] = w[204];
  out[998] = w[205];
  out[1000] = w[206];
  out[1001] = w[207];
  out[1003] = w[208];
  out[1004] = w[209];
  out[1006] = w[210];
  out[1007] = w[211];
  out[1010] = w[65];
  out[1013] = w[66];
  out[1051] = in[13] * w[448] - in[12] * w[416];
  out[1052] = w[2] * (w[110] - in[4] * w[120] - w[126]) - in[12] * w[417] + in[13] * t606;
  out[1054] = in[13] * t607 - in[12] * w[400];
  out[1055] = w[2] * (w[112] - in[4] * w[121] - w[127]) - in[12] * w[418] + in[13] * t608;
  out[1057] = in[13] * w[449] - in[12] * w[419];
  out[1058] = w[2] * (w[115] + in[4] * w[123] + w[129]) - in[12] * w[420] + in[13] * t609;
  out[1060] = in[13] * t610 - in[12] * w[401];
  out[1061] = w[2] * (w[117] + in[4] * w[124] + w[130]) - in[12] * w[421] + in[13] * t611;
  out[1064] = in[13] * w[450] - in[12] * w[402];
  out[1067] = in[12] * w[403] + in[13] * w[451];
  out[1069] = in[13] * w[416] - in[12] * w[448];
  out[1070] = w[2] * (w[110] + in[5] * w[120] + w[132]) + in[13] * w[417] - in[12] * t606;
  out[1072] = in[13] * w[400] - in[12] * t607;
  out[1073] = w[2] * (w[112] + in[5] * w[121] + w[133]) + in[13] * w[418] - in[12] * t608;
  out[1075] = in[13] * w[419] - in[12] * w[449];
  out[1076] = w[2] * (w[115] - in[5] * w[123] - w[135]) + in[13] * w[420] - in[12] * t609;
  out[1078] = in[13] * w[401] - in[12] * t610;
  out[1079] = w[2] * (w[117] - in[5] * w[124] - w[136]) + in[13] * w[421] - in[12] * t611;
  out[1082] = in[13] * w[402] - in[12] * w[450];
  out[1085] = -(in[13] * w[403] + in[12] * w[451]);
  out[1088] = in[10] * w[126];
  out[1091] = in[10] * w[127];
  out[1094] = -(in[10] * w[129]);
  out[1097] = -(in[10] * w[130]);
  out[1106] = -(in[11] * w[132]);
  out[1109] = -(in[11] * w[133]);
  out[1112] = in[11] * w[135];
  out[1115] = in[11] * w[136];
  out[1160] = w[111];
  out[1163] = w[113];
  out[1166] = w[116];
  out[1169] = w[118];
  out[1214] = -(in[12] * w[404] + in[13] * w[452]);
  out[1217] = in[13] * w[453] - in[12] * w[405];
  out[1220] = in[13] * w[454] - in[12] * w[406];
  out[1223] = in[12] * w[407] + in[13] * w[455];
  out[1232] = in[13] * w[404] + in[12] * w[452];
  out[1235] = in[13] * w[405] - in[12] * w[453];
  out[1238] = in[13] * w[406] - in[12] * w[454];
  out[1241] = -(in[13] * w[407] + in[12] * w[455]);
  out[1334] = w[212];
  out[1337] = w[213];
  out[1340] = w[259];
  out[1343] = w[260];
  out[1346] = w[307];
  out[1349] = w[308];
  out[1352] = w[357];
  out[1355] = w[358];
  out[1358] = w[214];
  out[1361] = w[215];
  out[1364] = w[262];
  out[1367] = w[263];
  out[1370] = w[310];
  out[1373] = w[311];
  out[1376] = w[360];
  out[1379] = w[361];
  out[1394] = w[212];
  out[1397] = w[213];
  out[1412] = in[13] * t598 - in[12] * w[408];
  out[1415] = in[13] * t599 - in[12] * w[409];
  out[1418] = in[13] * w[408] - in[12] * t598;
  out[1421] = in[13] * w[409] - in[12] * t599;
  out[1448] = w[214];
  out[1451] = w[215];
  out[1466] = in[13] * t600 - in[12] * w[410];
  out[1469] = in[13] * t601 - in[12] * w[411];
  out[1472] = in[13] * w[410] - in[12] * t600;
  out[1475] = in[13] * w[411] - in[12] * t601;
}

}  // namespace
}  // namespace hisnet::generated::half_car_state_space

extern "C" void hisnet_half_car_state_space_mechanical_jacobian(const double* in, double* out) noexcept {
  double w[456];
  for (int k = 0; k < 1488; ++k) out[k] = 0.0;
  hisnet::generated::half_car_state_space::mechanical_jacobian_part0(in, out, w);
  hisnet::generated::half_car_state_space::mechanical_jacobian_part1(in, out, w);
  hisnet::generated::half_car_state_space::mechanical_jacobian_part2(in, out, w);
  hisnet::generated::half_car_state_space::mechanical_jacobian_part3(in, out, w);
}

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
// in[16] = A_g0
// in[17] = A_g1
// in[18] = A_g2
// in[19] = B_g0
// in[20] = B_g1
// in[21] = B_g2
// out[0] = A[0][0]
// out[1] = A[0][1]
// out[2] = A[0][2]
// out[3] = A[0][3]
// out[4] = A[0][4]
// out[5] = A[0][5]
// out[6] = A[0][6]
// out[7] = A[0][7]
// out[8] = A[1][0]
// out[9] = A[1][1]
// out[10] = A[1][2]
// out[11] = A[1][3]
// out[12] = A[1][4]
// out[13] = A[1][5]
// out[14] = A[1][6]
// out[15] = A[1][7]
// out[16] = A[2][0]
// out[17] = A[2][1]
// out[18] = A[2][2]
// out[19] = A[2][3]
// out[20] = A[2][4]
// out[21] = A[2][5]
// out[22] = A[2][6]
// out[23] = A[2][7]
// out[24] = A[3][0]
// out[25] = A[3][1]
// out[26] = A[3][2]
// out[27] = A[3][3]
// out[28] = A[3][4]
// out[29] = A[3][5]
// out[30] = A[3][6]
// out[31] = A[3][7]
// out[32] = A[4][0]
// out[33] = A[4][1]
// out[34] = A[4][2]
// out[35] = A[4][3]
// out[36] = A[4][4]
// out[37] = A[4][5]
// out[38] = A[4][6]
// out[39] = A[4][7]
// out[40] = A[5][0]
// out[41] = A[5][1]
// out[42] = A[5][2]
// out[43] = A[5][3]
// out[44] = A[5][4]
// out[45] = A[5][5]
// out[46] = A[5][6]
// out[47] = A[5][7]
// out[48] = A[6][0]
// out[49] = A[6][1]
// out[50] = A[6][2]
// out[51] = A[6][3]
// out[52] = A[6][4]
// out[53] = A[6][5]
// out[54] = A[6][6]
// out[55] = A[6][7]
// out[56] = A[7][0]
// out[57] = A[7][1]
// out[58] = A[7][2]
// out[59] = A[7][3]
// out[60] = A[7][4]
// out[61] = A[7][5]
// out[62] = A[7][6]
// out[63] = A[7][7]
// out[64] = B[0][0]
// out[65] = B[0][1]
// out[66] = B[0][2]
// out[67] = B[1][0]
// out[68] = B[1][1]
// out[69] = B[1][2]
// out[70] = B[2][0]
// out[71] = B[2][1]
// out[72] = B[2][2]
// out[73] = B[3][0]
// out[74] = B[3][1]
// out[75] = B[3][2]
// out[76] = B[4][0]
// out[77] = B[4][1]
// out[78] = B[4][2]
// out[79] = B[5][0]
// out[80] = B[5][1]
// out[81] = B[5][2]
// out[82] = B[6][0]
// out[83] = B[6][1]
// out[84] = B[6][2]
// out[85] = B[7][0]
// out[86] = B[7][1]
// out[87] = B[7][2]
// out[88] = C[0][0]
// out[89] = C[0][1]
// out[90] = C[0][2]
// out[91] = C[0][3]
// out[92] = C[0][4]
// out[93] = C[0][5]
// out[94] = C[0][6]
// out[95] = C[0][7]
// out[96] = C[1][0]
// out[97] = C[1][1]
// out[98] = C[1][2]
// out[99] = C[1][3]
// out[100] = C[1][4]
// out[101] = C[1][5]
// out[102] = C[1][6]
// out[103] = C[1][7]
// out[104] = C[2][0]
// out[105] = C[2][1]
// out[106] = C[2][2]
// out[107] = C[2][3]
// out[108] = C[2][4]
// out[109] = C[2][5]
// out[110] = C[2][6]
// out[111] = C[2][7]
// out[112] = C[3][0]
// out[113] = C[3][1]
// out[114] = C[3][2]
// out[115] = C[3][3]
// out[116] = C[3][4]
// out[117] = C[3][5]
// out[118] = C[3][6]
// out[119] = C[3][7]
// out[120] = C[4][0]
// out[121] = C[4][1]
// out[122] = C[4][2]
// out[123] = C[4][3]
// out[124] = C[4][4]
// out[125] = C[4][5]
// out[126] = C[4][6]
// out[127] = C[4][7]
// out[128] = C[5][0]
// out[129] = C[5][1]
// out[130] = C[5][2]
// out[131] = C[5][3]
// out[132] = C[5][4]
// out[133] = C[5][5]
// out[134] = C[5][6]
// out[135] = C[5][7]
// out[136] = C[6][0]
// out[137] = C[6][1]
// out[138] = C[6][2]
// out[139] = C[6][3]
// out[140] = C[6][4]
// out[141] = C[6][5]
// out[142] = C[6][6]
// out[143] = C[6][7]
// out[144] = C[7][0]
// out[145] = C[7][1]
// out[146] = C[7][2]
// out[147] = C[7][3]
// out[148] = C[7][4]
// out[149] = C[7][5]
// out[150] = C[7][6]
// out[151] = C[7][7]
// out[152] = C[8][0]
// out[153] = C[8][1]
// out[154] = C[8][2]
// out[155] = C[8][3]
// out[156] = C[8][4]
// out[157] = C[8][5]
// out[158] = C[8][6]
// out[159] = C[8][7]
// out[160] = D[0][0]
// out[161] = D[0][1]
// out[162] = D[0][2]
// out[163] = D[1][0]
// out[164] = D[1][1]
// out[165] = D[1][2]
// out[166] = D[2][0]
// out[167] = D[2][1]
// out[168] = D[2][2]
// out[169] = D[3][0]
// out[170] = D[3][1]
// out[171] = D[3][2]
// out[172] = D[4][0]
// out[173] = D[4][1]
// out[174] = D[4][2]
// out[175] = D[5][0]
// out[176] = D[5][1]
// out[177] = D[5][2]
// out[178] = D[6][0]
// out[179] = D[6][1]
// out[180] = D[6][2]
// out[181] = D[7][0]
// out[182] = D[7][1]
// out[183] = D[7][2]
// out[184] = D[8][0]
// out[185] = D[8][1]
// out[186] = D[8][2]
// out[187] = D1[0][0]
// out[188] = D1[0][1]
// out[189] = D1[0][2]
// out[190] = D1[1][0]
// out[191] = D1[1][1]
// out[192] = D1[1][2]
// out[193] = D1[2][0]
// out[194] = D1[2][1]
// out[195] = D1[2][2]
// out[196] = D1[3][0]
// out[197] = D1[3][1]
// out[198] = D1[3][2]
// out[199] = D1[4][0]
// out[200] = D1[4][1]
// out[201] = D1[4][2]
// out[202] = D1[5][0]
// out[203] = D1[5][1]
// out[204] = D1[5][2]
// out[205] = D1[6][0]
// out[206] = D1[6][1]
// out[207] = D1[6][2]
// out[208] = D1[7][0]
// out[209] = D1[7][1]
// out[210] = D1[7][2]
// out[211] = D1[8][0]
// out[212] = D1[8][1]
// out[213] = D1[8][2]
// out[214] = xi[0][0]
// out[215] = xi[0][1]
// out[216] = xi[0][2]
// out[217] = xi[0][3]
// out[218] = xi[1][0]
// out[219] = xi[1][1]
// out[220] = xi[1][2]
// out[221] = xi[1][3]
// out[222] = coupling[0][0]
// out[223] = coupling[0][1]
// out[224] = coupling[0][2]
// out[225] = coupling[0][3]
// out[226] = coupling[1][0]
// out[227] = coupling[1][1]
// out[228] = coupling[1][2]
// out[229] = coupling[1][3]
// out[230] = output[0][0]
// out[231] = output[0][1]
// out[232] = output[0][2]
// out[233] = output[0][3]
// out[234] = output[0][4]
// out[235] = output[0][5]
// out[236] = output[0][6]
// out[237] = output[0][7]
// out[238] = output[0][8]
// out[239] = output[1][0]
// out[240] = output[1][1]
// out[241] = output[1][2]
// out[242] = output[1][3]
// out[243] = output[1][4]
// out[244] = output[1][5]
// out[245] = output[1][6]
// out[246] = output[1][7]
// out[247] = output[1][8]
extern "C" void hisnet_half_car_state_space_mechanical_without_inertance(const double* in, double* out) noexcept {
  const double t0 = -in[12];
  const double t1 = in[13] * in[13];
  const double t2 = in[12] * in[12];
  const double t3 = t2 * in[14] + t1 * in[15];
  const double t4 = in[12] - in[13];
  const double t5 = in[4] * in[12] + in[5] * in[13];
  const double t6 = in[4] * in[13] + in[5] * in[12];
  const double t7 = t4 * t4;
  const double t8 = in[4] * in[6];
  const double t9 = in[4] * t3;
  const double t10 = in[5] * in[7];
  const double t11 = t8 - t10;
  const double t12 = in[5] * t3;
  const double t13 = t9 - t12;
  const double t14 = t4 * t5;
  const double t15 = t4 * t6;
  const double t16 = t4 * in[12];
  const double t17 = t4 * in[13];
  const double t18 = in[20] * t17 - (t3 + in[17] * t16);
  const double t19 = in[17] * t17 - t3 - in[20] * t16;
  const double t20 = t5 * t4;
  const double t21 = t6 * t4;
  const double t22 = in[4] * in[4];
  const double t23 = in[5] * in[5];
  const double t24 = t5 * t5;
  const double t25 = t6 * t6;
  const double t26 = t5 * in[12];
  const double t27 = t6 * in[13];
  const double t28 = t9 + in[17] * t26 + in[20] * t27;
  const double t29 = t5 * in[13];
  const double t30 = t6 * in[12];
  const double t31 = t12 + in[17] * t29 + in[20] * t30;
  const double t32 = in[12] * t4;
  const double t33 = in[13] * t4;
  const double t34 = in[12] * t5;
  const double t35 = in[13] * t6;
  const double t36 = t3 + in[10] + in[17] * t2 + in[20] * t1;
  const double t37 = in[12] * in[13];
  const double t38 = in[13] * in[12];
  const double t39 = in[17] * t37 + in[20] * t38;
  const double t40 = in[13] * t5;
  const double t41 = in[12] * t6;
  const double t42 = in[17] * t38 + in[20] * t37;
  const double t43 = t3 + in[11] + in[17] * t1 + in[20] * t2;
  const double t44 = 1.0 / in[0];
  const double t45 = 1.0 / in[1];
  const double t46 = 1.0 / in[2];
  const double t47 = 1.0 / in[3];
  const double t48 = t46 * in[10];
  const double t49 = t47 * in[11];
  const double t50 = -(t44 * (in[6] + in[7] + in[16] * t7 + in[19] * t7));
  const double t51 = -(t44 * (t11 + in[16] * t14 - in[19] * t15));
  const double t52 = -(t44 * (in[19] * t17 - (in[6] + in[16] * t16)));
  const double t53 = -(t44 * (in[16] * t17 - in[7] - in[19] * t16));
  const double t54 = -(t44 * (t3 + t3 + in[17] * t7 + in[20] * t7));
  const double t55 = -(t44 * (t13 + in[17] * t14 - in[20] * t15));
  const double t56 = -(t44 * t18);
  const double t57 = -(t44 * t19);
  const double t58 = -(t44 * (t18 * t48));
  const double t59 = -(t44 * (t19 * t49));
  const double t60 = -(t44 * t4);
  const double t61 = in[17] * t4;
  const double t62 = in[17] * t5;
  const double t63 = in[17] * in[12];
  const double t64 = in[17] * in[13];
  const double t65 = in[17] * (in[12] * t48);
  const double t66 = in[17] * (in[13] * t49);
  const double t67 = in[16] * t4;
  const double t68 = in[16] * t5;
  const double t69 = in[16] * in[12];
  const double t70 = in[16] * in[13];
  const double t71 = in[20] * t4;
  const double t72 = in[20] * t6;
  const double t73 = in[20] * in[13];
  const double t74 = in[20] * in[12];
  const double t75 = in[20] * (in[13] * t48);
  const double t76 = in[20] * (in[12] * t49);
  const double t77 = in[19] * t4;
  const double t78 = in[19] * t6;
  const double t79 = in[19] * in[13];
  const double t80 = in[19] * in[12];
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 1.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = 1.0;
  out[14] = 0.0;
  out[15] = 0.0;
  out[16] = 0.0;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 1.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 1.0;
  out[32] = t50;
  out[33] = t51;
  out[34] = t52;
  out[35] = t53;
  out[36] = t54;
  out[37] = t55;
  out[38] = t56;
  out[39] = t57;
  out[40] = -(t45 * (t11 + in[16] * t20 - in[19] * t21));
  out[41] = -(t45 * (t22 * in[6] + t23 * in[7] + in[16] * t24 + in[19] * t25));
  out[42] = t45 * (t8 + in[16] * t26 + in[19] * t27);
  out[43] = -(t45 * (t10 + in[16] * t29 + in[19] * t30));
  out[44] = -(t45 * (t13 + in[17] * t20 - in[20] * t21));
  out[45] = -(t45 * (t22 * t3 + t23 * t3 + in[17] * t24 + in[20] * t25));
  out[46] = t45 * t28;
  out[47] = -(t45 * t31);
  out[48] = -(t46 * (in[19] * t33 - (in[6] + in[16] * t32)));
  out[49] = t46 * (t8 + in[16] * t34 + in[19] * t35);
  out[50] = -(t46 * (in[6] + in[8] + in[16] * t2 + in[19] * t1));
  out[51] = t46 * (in[16] * t37 + in[19] * t38);
  out[52] = -(t46 * (in[20] * t33 - (t3 + in[17] * t32)));
  out[53] = t46 * (t9 + in[17] * t34 + in[20] * t35);
  out[54] = -(t46 * t36);
  out[55] = t46 * t39;
  out[56] = -(t47 * (in[16] * t33 - in[7] - in[19] * t32));
  out[57] = -(t47 * (t10 + in[16] * t40 + in[19] * t41));
  out[58] = t47 * (in[16] * t38 + in[19] * t37);
  out[59] = -(t47 * (in[7] + in[9] + in[16] * t1 + in[19] * t2));
  out[60] = -(t47 * (in[17] * t33 - t3 - in[20] * t32));
  out[61] = -(t47 * (t12 + in[17] * t40 + in[20] * t41));
  out[62] = t47 * t42;
  out[63] = -(t47 * t43);
  out[64] = 0.0;
  out[65] = 0.0;
  out[66] = 0.0;
  out[67] = 0.0;
  out[68] = 0.0;
  out[69] = 0.0;
  out[70] = t48;
  out[71] = 0.0;
  out[72] = 0.0;
  out[73] = 0.0;
  out[74] = t49;
  out[75] = 0.0;
  out[76] = t58;
  out[77] = t59;
  out[78] = 0.0;
  out[79] = t45 * (t28 * t48);
  out[80] = -(t45 * (t31 * t49));
  out[81] = t45;
  out[82] = t46 * (in[8] - t36 * t48);
  out[83] = t46 * (t39 * t49);
  out[84] = 0.0;
  out[85] = t47 * (t42 * t48);
  out[86] = t47 * (in[9] - t43 * t49);
  out[87] = 0.0;
  out[88] = 1.0;
  out[89] = 0.0;
  out[90] = 0.0;
  out[91] = 0.0;
  out[92] = 0.0;
  out[93] = 0.0;
  out[94] = 0.0;
  out[95] = 0.0;
  out[96] = 0.0;
  out[97] = 1.0;
  out[98] = 0.0;
  out[99] = 0.0;
  out[100] = 0.0;
  out[101] = 0.0;
  out[102] = 0.0;
  out[103] = 0.0;
  out[104] = t50;
  out[105] = t51;
  out[106] = t52;
  out[107] = t53;
  out[108] = t54;
  out[109] = t55;
  out[110] = t56;
  out[111] = t57;
  out[112] = -1.0;
  out[113] = -in[4];
  out[114] = 1.0;
  out[115] = 0.0;
  out[116] = 0.0;
  out[117] = 0.0;
  out[118] = 0.0;
  out[119] = 0.0;
  out[120] = -1.0;
  out[121] = in[5];
  out[122] = 0.0;
  out[123] = 1.0;
  out[124] = 0.0;
  out[125] = 0.0;
  out[126] = 0.0;
  out[127] = 0.0;
  out[128] = in[13] * t77 - (in[6] + in[12] * t67);
  out[129] = -(in[6] * in[4] + in[12] * t68 + in[13] * t78);
  out[130] = in[6] + in[12] * t69 + in[13] * t79;
  out[131] = -(in[12] * t70 + in[13] * t80);
  out[132] = in[13] * t71 - (t3 + in[12] * t61);
  out[133] = -(t3 * in[4] + in[12] * t62 + in[13] * t72);
  out[134] = t3 + in[12] * t63 + in[13] * t73;
  out[135] = -(in[12] * t64 + in[13] * t74);
  out[136] = in[13] * t67 - in[7] - in[12] * t77;
  out[137] = in[7] * in[5] + in[13] * t68 + in[12] * t78;
  out[138] = -(in[13] * t69 + in[12] * t79);
  out[139] = in[7] + in[13] * t70 + in[12] * t80;
  out[140] = in[13] * t61 - t3 - in[12] * t71;
  out[141] = t3 * in[5] + in[13] * t62 + in[12] * t72;
  out[142] = -(in[13] * t63 + in[12] * t73);
  out[143] = t3 + in[13] * t64 + in[12] * t74;
  out[144] = 0.0;
  out[145] = 0.0;
  out[146] = -in[8];
  out[147] = 0.0;
  out[148] = 0.0;
  out[149] = 0.0;
  out[150] = -in[10];
  out[151] = 0.0;
  out[152] = 0.0;
  out[153] = 0.0;
  out[154] = 0.0;
  out[155] = -in[9];
  out[156] = 0.0;
  out[157] = 0.0;
  out[158] = 0.0;
  out[159] = -in[11];
  out[160] = 0.0;
  out[161] = 0.0;
  out[162] = 0.0;
  out[163] = 0.0;
  out[164] = 0.0;
  out[165] = 0.0;
  out[166] = t58;
  out[167] = t59;
  out[168] = 0.0;
  out[169] = 0.0;
  out[170] = 0.0;
  out[171] = 0.0;
  out[172] = 0.0;
  out[173] = 0.0;
  out[174] = 0.0;
  out[175] = t3 * t48 + in[12] * t65 + in[13] * t75;
  out[176] = -(in[12] * t66 + in[13] * t76);
  out[177] = 0.0;
  out[178] = -(in[13] * t65 + in[12] * t75);
  out[179] = t3 * t49 + in[13] * t66 + in[12] * t76;
  out[180] = 0.0;
  out[181] = in[8] - in[10] * t48;
  out[182] = 0.0;
  out[183] = 0.0;
  out[184] = 0.0;
  out[185] = in[9] - in[11] * t49;
  out[186] = 0.0;
  out[187] = 0.0;
  out[188] = 0.0;
  out[189] = 0.0;
  out[190] = 0.0;
  out[191] = 0.0;
  out[192] = 0.0;
  out[193] = 0.0;
  out[194] = 0.0;
  out[195] = 0.0;
  out[196] = 0.0;
  out[197] = 0.0;
  out[198] = 0.0;
  out[199] = 0.0;
  out[200] = 0.0;
  out[201] = 0.0;
  out[202] = 0.0;
  out[203] = 0.0;
  out[204] = 0.0;
  out[205] = 0.0;
  out[206] = 0.0;
  out[207] = 0.0;
  out[208] = in[10];
  out[209] = 0.0;
  out[210] = 0.0;
  out[211] = 0.0;
  out[212] = in[11];
  out[213] = 0.0;
  out[214] = t4;
  out[215] = t5;
  out[216] = t0;
  out[217] = in[13];
  out[218] = t4;
  out[219] = -t6;
  out[220] = in[13];
  out[221] = t0;
  out[222] = t60;
  out[223] = -(t45 * t5);
  out[224] = t46 * in[12];
  out[225] = -(t47 * in[13]);
  out[226] = t60;
  out[227] = t45 * t6;
  out[228] = -(t46 * in[13]);
  out[229] = t47 * in[12];
  out[230] = 0.0;
  out[231] = 0.0;
  out[232] = t60;
  out[233] = 0.0;
  out[234] = 0.0;
  out[235] = t0;
  out[236] = in[13];
  out[237] = 0.0;
  out[238] = 0.0;
  out[239] = 0.0;
  out[240] = 0.0;
  out[241] = t60;
  out[242] = 0.0;
  out[243] = 0.0;
  out[244] = in[13];
  out[245] = t0;
  out[246] = 0.0;
  out[247] = 0.0;
}

// Jacobian of hisnet_half_car_state_space_mechanical_without_inertance: out[i * 6 + j] = d y_i / d in[c_j], y_i = out[i] of hisnet_half_car_state_space_mechanical_without_inertance
// (i < 248); exact (differentiated symbolically, not by finite differences). Columns:
//   j = 0: in[16] = A_g0
//   j = 1: in[17] = A_g1
//   j = 2: in[18] = A_g2
//   j = 3: in[19] = B_g0
//   j = 4: in[20] = B_g1
//   j = 5: in[21] = B_g2
// 1348 of the 1488 entries are 0 (the fill loop); the others follow.
extern "C" void hisnet_half_car_state_space_mechanical_without_inertance_jacobian(const double* in, double* out) noexcept {
  for (int k = 0; k < 1488; ++k) out[k] = 0.0;
  const double t0 = in[13] * in[13];
  const double t1 = in[12] * in[12];
  const double t2 = in[12] - in[13];
  const double t3 = in[4] * in[12] + in[5] * in[13];
  const double t4 = in[4] * in[13] + in[5] * in[12];
  const double t5 = t2 * in[12];
  const double t6 = t2 * in[13];
  const double t7 = t3 * in[12];
  const double t8 = t4 * in[13];
  const double t9 = t3 * in[13];
  const double t10 = t4 * in[12];
  const double t11 = in[12] * t2;
  const double t12 = -t11;
  const double t13 = in[13] * t2;
  const double t14 = in[12] * t3;
  const double t15 = -t14;
  const double t16 = in[13] * t4;
  const double t17 = -t16;
  const double t18 = in[12] * in[13];
  const double t19 = -t18;
  const double t20 = in[13] * in[12];
  const double t21 = -t20;
  const double t22 = in[13] * t3;
  const double t23 = in[12] * t4;
  const double t24 = 1.0 / in[0];
  const double t25 = 1.0 / in[1];
  const double t26 = 1.0 / in[2];
  const double t27 = 1.0 / in[3];
  const double t28 = t26 * in[10];
  const double t29 = t27 * in[11];
  const double t30 = -(t24 * (t2 * t2));
  const double t31 = -(t24 * (t2 * t3));
  const double t32 = t24 * (t2 * t4);
  const double t33 = t24 * t5;
  const double t34 = -(t24 * t6);
  const double t35 = t24 * (t5 * t28);
  const double t36 = -(t24 * (t6 * t28));
  const double t37 = -(t24 * (t6 * t29));
  const double t38 = t24 * (t5 * t29);
  const double t39 = -(t25 * (t3 * t2));
  const double t40 = t25 * (t4 * t2);
  const double t41 = -(t25 * (t3 * t3));
  const double t42 = -(t25 * (t4 * t4));
  const double t43 = t25 * t7;
  const double t44 = t25 * t8;
  const double t45 = -(t25 * t9);
  const double t46 = -(t25 * t10);
  const double t47 = t26 * t11;
  const double t48 = -(t26 * t13);
  const double t49 = t26 * t14;
  const double t50 = t26 * t16;
  const double t51 = -(t26 * t1);
  const double t52 = -(t26 * t0);
  const double t53 = t26 * t18;
  const double t54 = t26 * t20;
  const double t55 = -(t27 * t13);
  const double t56 = t27 * t11;
  const double t57 = -(t27 * t22);
  const double t58 = -(t27 * t23);
  const double t59 = t27 * t20;
  const double t60 = t27 * t18;
  const double t61 = -(t27 * t0);
  const double t62 = -(t27 * t1);
  const double t63 = in[12] * t28;
  const double t64 = in[13] * t29;
  const double t65 = in[13] * t28;
  const double t66 = in[12] * t29;
  out[192] = t30;
  out[195] = t30;
  out[198] = t31;
  out[201] = t32;
  out[204] = t33;
  out[207] = t34;
  out[210] = t34;
  out[213] = t33;
  out[217] = t30;
  out[220] = t30;
  out[223] = t31;
  out[226] = t32;
  out[229] = t33;
  out[232] = t34;
  out[235] = t34;
  out[238] = t33;
  out[240] = t39;
  out[243] = t40;
  out[246] = t41;
  out[249] = t42;
  out[252] = t43;
  out[255] = t44;
  out[258] = t45;
  out[261] = t46;
  out[265] = t39;
  out[268] = t40;
  out[271] = t41;
  out[274] = t42;
  out[277] = t43;
  out[280] = t44;
  out[283] = t45;
  out[286] = t46;
  out[288] = t47;
  out[291] = t48;
  out[294] = t49;
  out[297] = t50;
  out[300] = t51;
  out[303] = t52;
  out[306] = t53;
  out[309] = t54;
  out[313] = t47;
  out[316] = t48;
  out[319] = t49;
  out[322] = t50;
  out[325] = t51;
  out[328] = t52;
  out[331] = t53;
  out[334] = t54;
  out[336] = t55;
  out[339] = t56;
  out[342] = t57;
  out[345] = t58;
  out[348] = t59;
  out[351] = t60;
  out[354] = t61;
  out[357] = t62;
  out[361] = t55;
  out[364] = t56;
  out[367] = t57;
  out[370] = t58;
  out[373] = t59;
  out[376] = t60;
  out[379] = t61;
  out[382] = t62;
  out[457] = t35;
  out[460] = t36;
  out[463] = t37;
  out[466] = t38;
  out[475] = t25 * (t7 * t28);
  out[478] = t25 * (t8 * t28);
  out[481] = -(t25 * (t9 * t29));
  out[484] = -(t25 * (t10 * t29));
  out[493] = -(t26 * (t1 * t28));
  out[496] = -(t26 * (t0 * t28));
  out[499] = t26 * (t18 * t29);
  out[502] = t26 * (t20 * t29);
  out[511] = t27 * (t20 * t28);
  out[514] = t27 * (t18 * t28);
  out[517] = -(t27 * (t0 * t29));
  out[520] = -(t27 * (t1 * t29));
  out[624] = t30;
  out[627] = t30;
  out[630] = t31;
  out[633] = t32;
  out[636] = t33;
  out[639] = t34;
  out[642] = t34;
  out[645] = t33;
  out[649] = t30;
  out[652] = t30;
  out[655] = t31;
  out[658] = t32;
  out[661] = t33;
  out[664] = t34;
  out[667] = t34;
  out[670] = t33;
  out[768] = t12;
  out[771] = t13;
  out[774] = t15;
  out[777] = t17;
  out[780] = t1;
  out[783] = t0;
  out[786] = t19;
  out[789] = t21;
  out[793] = t12;
  out[796] = t13;
  out[799] = t15;
  out[802] = t17;
  out[805] = t1;
  out[808] = t0;
  out[811] = t19;
  out[814] = t21;
  out[816] = t13;
  out[819] = t12;
  out[822] = t22;
  out[825] = t23;
  out[828] = t21;
  out[831] = t19;
  out[834] = t0;
  out[837] = t1;
  out[841] = t13;
  out[844] = t12;
  out[847] = t22;
  out[850] = t23;
  out[853] = t21;
  out[856] = t19;
  out[859] = t0;
  out[862] = t1;
  out[997] = t35;
  out[1000] = t36;
  out[1003] = t37;
  out[1006] = t38;
  out[1051] = in[12] * t63;
  out[1054] = in[13] * t65;
  out[1057] = -(in[12] * t64);
  out[1060] = -(in[13] * t66);
  out[1069] = -(in[13] * t63);
  out[1072] = -(in[12] * t65);
  out[1075] = in[13] * t64;
  out[1078] = in[12] * t66;
}
