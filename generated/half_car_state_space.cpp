// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.1.0
// Spec hash: fnv1a64:ea6652bdccd817a7
// Regenerate: make regenerate
//
// Evaluators (extern "C", noexcept, allocation-free; `in` and `out` must not overlap):
//   hisnet_half_car_state_space_mechanical: 22 inputs, 248 outputs, 1227 operations

extern "C" {
int hisnet_half_car_state_space_abi_version() noexcept;
const char* hisnet_half_car_state_space_spec_hash() noexcept;
const char* hisnet_half_car_state_space_metadata() noexcept;
void hisnet_half_car_state_space_mechanical(const double* in, double* out) noexcept;
}  // extern "C"

namespace hisnet::generated::half_car_state_space {
namespace {

constexpr char kSpecHash[] = "fnv1a64:ea6652bdccd817a7";

constexpr char kMetadata[] =
    "{\"abi_version\":1,\"generator_version\":\"hisnet-codegen 0.1.0\",\"spec_path\":\"specs/generated.json\",\"spec_hash\":\"fnv1a64:ea6652bdccd817a7\",\"symbol_prefix\":\"hisnet_half_car_state_space_\",\"functions\":["
    "{\"name\":\"mechanical\",\"symbol\":\"hisnet_half_car_state_space_mechanical\",\"num_inputs\":22,\"num_outputs\":248,\"operations\":1227,\"inputs\":[\"m_s\",\"I_r\",\"m_uL\",\"m_uR\",\"l_L\",\"l_R\",\"k_L\",\"k_R\",\"k_tL\",\"k_tR\",\"c_tL\",\"c_tR\",\"A_u\",\"A_l\",\"R_u\",\"R_l\",\"A_g0\",\"A_g1\",\"A_g2\",\"B_g0\",\"B_g1\",\"B_g2\"],\"outputs\":[\"A[0][0]\",\"A[0][1]\",\"A[0][2]\",\"A[0][3]\",\"A[0][4]\",\"A[0][5]\",\"A[0][6]\",\"A[0][7]\",\"A[1][0]\",\"A[1][1]\",\"A[1][2]\",\"A[1][3]\",\"A[1][4]\",\"A[1][5]\",\"A[1][6]\",\"A[1][7]\",\"A[2][0]\",\"A[2][1]\",\"A[2][2]\",\"A[2][3]\",\"A[2][4]\",\"A[2][5]\",\"A[2][6]\",\"A[2][7]\",\"A[3][0]\",\"A[3][1]\",\"A[3][2]\",\"A[3][3]\",\"A[3][4]\",\"A[3][5]\",\"A[3][6]\",\"A[3][7]\",\"A[4][0]\",\"A[4][1]\",\"A[4][2]\",\"A[4][3]\",\"A[4][4]\",\"A[4][5]\",\"A[4][6]\",\"A[4][7]\",\"A[5][0]\",\"A[5][1]\",\"A[5][2]\",\"A[5][3]\",\"A[5][4]\",\"A[5][5]\",\"A[5][6]\",\"A[5][7]\",\"A[6][0]\",\"A[6][1]\",\"A[6][2]\",\"A[6][3]\",\"A[6][4]\",\"A[6][5]\",\"A[6][6]\",\"A[6][7]\",\"A[7][0]\",\"A[7][1]\",\"A[7][2]\",\"A[7][3]\",\"A[7][4]\",\"A[7][5]\",\"A[7][6]\",\"A[7][7]\",\"B[0][0]\",\"B[0][1]\",\"B[0][2]\",\"B[1][0]\",\"B[1][1]\",\"B[1][2]\",\"B[2][0]\",\"B[2][1]\",\"B[2][2]\",\"B[3][0]\",\"B[3][1]\",\"B[3][2]\",\"B[4][0]\",\"B[4][1]\",\"B[4][2]\",\"B[5][0]\",\"B[5][1]\",\"B[5][2]\",\"B[6][0]\",\"B[6][1]\",\"B[6][2]\",\"B[7][0]\",\"B[7][1]\",\"B[7][2]\",\"C[0][0]\",\"C[0][1]\",\"C[0][2]\",\"C[0][3]\",\"C[0][4]\",\"C[0][5]\",\"C[0][6]\",\"C[0][7]\",\"C[1][0]\",\"C[1][1]\",\"C[1][2]\",\"C[1][3]\",\"C[1][4]\",\"C[1][5]\",\"C[1][6]\",\"C[1][7]\",\"C[2][0]\",\"C[2][1]\",\"C[2][2]\",\"C[2][3]\",\"C[2][4]\",\"C[2][5]\",\"C[2][6]\",\"C[2][7]\",\"C[3][0]\",\"C[3][1]\",\"C[3][2]\",\"C[3][3]\",\"C[3][4]\",\"C[3][5]\",\"C[3][6]\",\"C[3][7]\",\"C[4][0]\",\"C[4][1]\",\"C[4][2]\",\"C[4][3]\",\"C[4][4]\",\"C[4][5]\",\"C[4][6]\",\"C[4][7]\",\"C[5][0]\",\"C[5][1]\",\"C[5][2]\",\"C[5][3]\",\"C[5][4]\",\"C[5][5]\",\"C[5][6]\",\"C[5][7]\",\"C[6][0]\",\"C[6][1]\",\"C[6][2]\",\"C[6][3]\",\"C[6][4]\",\"C[6][5]\",\"C[6][6]\",\"C[6][7]\",\"C[7][0]\",\"C[7][1]\",\"C[7][2]\",\"C[7][3]\",\"C[7][4]\",\"C[7][5]\",\"C[7][6]\",\"C[7][7]\",\"C[8][0]\",\"C[8][1]\",\"C[8][2]\",\"C[8][3]\",\"C[8][4]\",\"C[8][5]\",\"C[8][6]\",\"C[8][7]\",\"D[0][0]\",\"D[0][1]\",\"D[0][2]\",\"D[1][0]\",\"D[1][1]\",\"D[1][2]\",\"D[2][0]\",\"D[2][1]\",\"D[2][2]\",\"D[3][0]\",\"D[3][1]\",\"D[3][2]\",\"D[4][0]\",\"D[4][1]\",\"D[4][2]\",\"D[5][0]\",\"D[5][1]\",\"D[5][2]\",\"D[6][0]\",\"D[6][1]\",\"D[6][2]\",\"D[7][0]\",\"D[7][1]\",\"D[7][2]\",\"D[8][0]\",\"D[8][1]\",\"D[8][2]\",\"D1[0][0]\",\"D1[0][1]\",\"D1[0][2]\",\"D1[1][0]\",\"D1[1][1]\",\"D1[1][2]\",\"D1[2][0]\",\"D1[2][1]\",\"D1[2][2]\",\"D1[3][0]\",\"D1[3][1]\",\"D1[3][2]\",\"D1[4][0]\",\"D1[4][1]\",\"D1[4][2]\",\"D1[5][0]\",\"D1[5][1]\",\"D1[5][2]\",\"D1[6][0]\",\"D1[6][1]\",\"D1[6][2]\",\"D1[7][0]\",\"D1[7][1]\",\"D1[7][2]\",\"D1[8][0]\",\"D1[8][1]\",\"D1[8][2]\",\"xi[0][0]\",\"xi[0][1]\",\"xi[0][2]\",\"xi[0][3]\",\"xi[1][0]\",\"xi[1][1]\",\"xi[1][2]\",\"xi[1][3]\",\"coupling[0][0]\",\"coupling[0][1]\",\"coupling[0][2]\",\"coupling[0][3]\",\"coupling[1][0]\",\"coupling[1][1]\",\"coupling[1][2]\",\"coupling[1][3]\",\"output[0][0]\",\"output[0][1]\",\"output[0][2]\",\"output[0][3]\",\"output[0][4]\",\"output[0][5]\",\"output[0][6]\",\"output[0][7]\",\"output[0][8]\",\"output[1][0]\",\"output[1][1]\",\"output[1][2]\",\"output[1][3]\",\"output[1][4]\",\"output[1][5]\",\"output[1][6]\",\"output[1][7]\",\"output[1][8]\"]}"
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
// Split into 2 parts of at most 1000 operations.
namespace hisnet::generated::half_car_state_space {
namespace {

[[gnu::noinline]] void mechanical_part0(const double* in, double* out, double* w) noexcept {
  (void)out;
  const double t0 = w[0] = -in[4];
  const double t1 = w[1] = -in[12];
  const double t2 = in[13] * in[13];
  const double t3 = w[2] = in[12] * in[12] * in[14] + t2 * in[15];
  const double t4 = -1.0 * t1;
  const double t5 = -1.0 * in[13];
  const double t6 = w[3] = t4 + t5;
  const double t7 = w[4] = t0 * t1 + in[5] * in[13];
  const double t8 = w[5] = t5 + t4;
  const double t9 = w[6] = t0 * in[13] + in[5] * t1;
  const double t10 = -1.0 * -1.0;
  const double t11 = t10 * t3;
  const double t12 = t6 * t6;
  const double t13 = t8 * t8;
  const double t14 = t11 + t11 + in[17] * t12 + in[20] * t13;
  const double t15 = -1.0 * t0;
  const double t16 = -1.0 * in[5];
  const double t17 = t6 * t7;
  const double t18 = t8 * t9;
  const double t19 = t15 * t3 + t16 * t3 + in[17] * t17 + in[20] * t18;
  const double t20 = -1.0 * in[6];
  const double t21 = -1.0 * t3;
  const double t22 = t6 * t1;
  const double t23 = t8 * in[13];
  const double t24 = t21 + in[17] * t22 + in[20] * t23;
  const double t25 = -1.0 * in[7];
  const double t26 = t6 * in[13];
  const double t27 = t8 * t1;
  const double t28 = t21 + in[17] * t26 + in[20] * t27;
  const double t29 = t0 * -1.0;
  const double t30 = in[5] * -1.0;
  const double t31 = t7 * t6;
  const double t32 = t9 * t8;
  const double t33 = t29 * t3 + t30 * t3 + in[17] * t31 + in[20] * t32;
  const double t34 = t0 * t0;
  const double t35 = in[5] * in[5];
  const double t36 = t7 * t7;
  const double t37 = t9 * t9;
  const double t38 = t34 * t3 + t35 * t3 + in[17] * t36 + in[20] * t37;
  const double t39 = t0 * in[6];
  const double t40 = t0 * t3;
  const double t41 = t7 * t1;
  const double t42 = t9 * in[13];
  const double t43 = t40 + in[17] * t41 + in[20] * t42;
  const double t44 = in[5] * in[7];
  const double t45 = in[5] * t3;
  const double t46 = t7 * in[13];
  const double t47 = t9 * t1;
  const double t48 = t45 + in[17] * t46 + in[20] * t47;
  const double t49 = t1 * t6;
  const double t50 = in[13] * t8;
  const double t51 = t21 + in[17] * t49 + in[20] * t50;
  const double t52 = t1 * t7;
  const double t53 = in[13] * t9;
  const double t54 = t40 + in[17] * t52 + in[20] * t53;
  const double t55 = t1 * t1;
  const double t56 = t3 + in[10] + in[17] * t55 + in[20] * t2;
  const double t57 = t1 * in[13];
  const double t58 = in[13] * t1;
  const double t59 = in[17] * t57 + in[20] * t58;
  const double t60 = in[13] * t6;
  const double t61 = t1 * t8;
  const double t62 = t21 + in[17] * t60 + in[20] * t61;
  const double t63 = in[13] * t7;
  const double t64 = t1 * t9;
  const double t65 = t45 + in[17] * t63 + in[20] * t64;
  const double t66 = in[17] * t58 + in[20] * t57;
  const double t67 = t3 + in[11] + in[17] * t2 + in[20] * t55;
  const double t68 = 1.0 / in[0];
  const double t69 = 1.0 / in[1];
  const double t70 = 1.0 / in[2];
  const double t71 = 1.0 / in[3];
  const double t72 = t6 * t68;
  const double t73 = t8 * t68;
  const double t74 = t7 * t69;
  const double t75 = t9 * t69;
  const double t76 = t1 * t70;
  const double t77 = in[13] * t70;
  const double t78 = in[13] * t71;
  const double t79 = t1 * t71;
  const double t80 = 1.0 + in[18] * (t6 * t72 + t7 * t74 + t1 * t76 + in[13] * t78);
  const double t81 = in[18] * (t6 * t73 + t7 * t75 + t1 * t77 + in[13] * t79);
  const double t82 = in[21] * (t8 * t72 + t9 * t74 + in[13] * t76 + t1 * t78);
  const double t83 = 1.0 + in[21] * (t8 * t73 + t9 * t75 + in[13] * t77 + t1 * t79);
  const double t84 = 1.0 / (t80 * t83 - t81 * t82);
  const double t85 = t83 * in[18] * t84;
  const double t86 = -(t81 * in[21] * t84);
  const double t87 = -(t82 * in[18] * t84);
  const double t88 = t80 * in[21] * t84;
  const double t89 = t72 * t85 + t73 * t87;
  const double t90 = t72 * t86 + t73 * t88;
  const double t91 = t68 - (t89 * t72 + t90 * t73);
  const double t92 = w[7] = -(t89 * t74 + t90 * t75);
  const double t93 = -(t89 * t76 + t90 * t77);
  const double t94 = -(t89 * t78 + t90 * t79);
  const double t95 = t74 * t85 + t75 * t87;
  const double t96 = t74 * t86 + t75 * t88;
  const double t97 = -(t95 * t72 + t96 * t73);
  const double t98 = w[8] = t69 - (t95 * t74 + t96 * t75);
  const double t99 = -(t95 * t76 + t96 * t77);
  const double t100 = -(t95 * t78 + t96 * t79);
  const double t101 = t76 * t85 + t77 * t87;
  const double t102 = t76 * t86 + t77 * t88;
  const double t103 = -(t101 * t72 + t102 * t73);
  const double t104 = w[9] = -(t101 * t74 + t102 * t75);
  const double t105 = t70 - (t101 * t76 + t102 * t77);
  const double t106 = -(t101 * t78 + t102 * t79);
  const double t107 = t78 * t85 + t79 * t87;
  const double t108 = t78 * t86 + t79 * t88;
  const double t109 = -(t107 * t72 + t108 * t73);
  const double t110 = w[10] = -(t107 * t74 + t108 * t75);
  const double t111 = -(t107 * t76 + t108 * t77);
  const double t112 = t71 - (t107 * t78 + t108 * t79);
  const double t113 = w[11] = t93 * in[10];
  const double t114 = w[12] = t94 * in[11];
  const double t115 = w[13] = t99 * in[10];
  const double t116 = w[14] = t100 * in[11];
  const double t117 = w[15] = t105 * in[10];
  const double t118 = w[16] = t106 * in[11];
  const double t119 = w[17] = t111 * in[10];
  const double t120 = w[18] = t112 * in[11];
  const double t121 = -(t10 * in[6] + t10 * in[7] + in[16] * t12 + in[19] * t13);
  const double t122 = -t14;
  const double t123 = -(t15 * in[6] + t16 * in[7] + in[16] * t17 + in[19] * t18);
  const double t124 = -t19;
  const double t125 = -(t20 + in[16] * t22 + in[19] * t23);
  const double t126 = -t24;
  const double t127 = -(t25 + in[16] * t26 + in[19] * t27);
  const double t128 = -t28;
  const double t129 = -(t14 * t113 + t19 * t115 + t24 * t117 + t28 * t119);
  const double t130 = -(t14 * t114 + t19 * t116 + t24 * t118 + t28 * t120);
  const double t131 = -t6;
  const double t132 = -t8;
  const double t133 = -(t29 * in[6] + t30 * in[7] + in[16] * t31 + in[19] * t32);
  const double t134 = -t33;
  const double t135 = -(t34 * in[6] + t35 * in[7] + in[16] * t36 + in[19] * t37);
  const double t136 = -t38;
  const double t137 = -(t39 + in[16] * t41 + in[19] * t42);
  const double t138 = -t43;
  const double t139 = -(t44 + in[16] * t46 + in[19] * t47);
  const double t140 = -t48;
  const double t141 = -(t33 * t113 + t38 * t115 + t43 * t117 + t48 * t119);
  const double t142 = -(t33 * t114 + t38 * t116 + t43 * t118 + t48 * t120);
  const double t143 = -t7;
  const double t144 = -t9;
  const double t145 = -(t20 + in[16] * t49 + in[19] * t50);
  const double t146 = -t51;
  const double t147 = -(t39 + in[16] * t52 + in[19] * t53);
  const double t148 = -t54;
  const double t149 = -(in[6] + in[8] + in[16] * t55 + in[19] * t2);
  const double t150 = -t56;
  const double t151 = -(in[16] * t57 + in[19] * t58);
  const double t152 = -t59;
  const double t153 = -(t51 * t114 + t54 * t116 + t56 * t118 + t59 * t120);
  const double t154 = -(t51 * t113 + t54 * t115 + t56 * t117 + t59 * t119) + in[8];
  const double t155 = -in[13];
  const double t156 = -(t25 + in[16] * t60 + in[19] * t61);
  const double t157 = -t62;
  const double t158 = -(t44 + in[16] * t63 + in[19] * t64);
  const double t159 = -t65;
  const double t160 = -(in[16] * t58 + in[19] * t57);
  const double t161 = -t66;
  const double t162 = -(in[7] + in[9] + in[16] * t2 + in[19] * t55);
  const double t163 = -t67;
  const double t164 = -(t62 * t113 + t65 * t115 + t66 * t117 + t67 * t119);
  const double t165 = -(t62 * t114 + t65 * t116 + t66 * t118 + t67 * t120) + in[9];
  const double t166 = w[19] = t91 * t121 + t92 * t133 + t93 * t145 + t94 * t156;
  const double t167 = w[20] = t91 * t123 + t92 * t135 + t93 * t147 + t94 * t158;
  const double t168 = w[21] = t91 * t125 + t92 * t137 + t93 * t149 + t94 * t160;
  const double t169 = w[22] = t91 * t127 + t92 * t139 + t93 * t151 + t94 * t162;
  const double t170 = w[23] = t91 * t122 + t92 * t134 + t93 * t146 + t94 * t157;
  const double t171 = w[24] = t91 * t124 + t92 * t136 + t93 * t148 + t94 * t159;
  const double t172 = w[25] = t91 * t126 + t92 * t138 + t93 * t150 + t94 * t161;
  const double t173 = w[26] = t91 * t128 + t92 * t140 + t93 * t152 + t94 * t163;
  const double t174 = w[27] = t91 * t129 + t92 * t141 + t93 * t154 + t94 * t164;
  const double t175 = w[28] = t91 * t130 + t92 * t142 + t93 * t153 + t94 * t165;
  const double t176 = w[29] = t91 * t131 + t92 * t143 + t93 * in[12] + t94 * t155;
  const double t177 = w[30] = t91 * t132 + t92 * t144 + t93 * t155 + t94 * in[12];
  const double t178 = w[31] = t97 * t121 + t98 * t133 + t99 * t145 + t100 * t156;
  const double t179 = w[32] = t97 * t123 + t98 * t135 + t99 * t147 + t100 * t158;
  const double t180 = w[33] = t97 * t125 + t98 * t137 + t99 * t149 + t100 * t160;
  const double t181 = w[34] = t97 * t127 + t98 * t139 + t99 * t151 + t100 * t162;
  const double t182 = w[35] = t97 * t122 + t98 * t134 + t99 * t146 + t100 * t157;
  const double t183 = w[36] = t97 * t124 + t98 * t136 + t99 * t148 + t100 * t159;
  const double t184 = w[37] = t97 * t126 + t98 * t138 + t99 * t150 + t100 * t161;
  const double t185 = w[38] = t97 * t128 + t98 * t140 + t99 * t152 + t100 * t163;
  const double t186 = w[39] = t97 * t129 + t98 * t141 + t99 * t154 + t100 * t164;
  const double t187 = w[40] = t97 * t130 + t98 * t142 + t99 * t153 + t100 * t165;
  const double t188 = w[41] = t97 * t131 + t98 * t143 + t99 * in[12] + t100 * t155;
  const double t189 = w[42] = t97 * t132 + t98 * t144 + t99 * t155 + t100 * in[12];
  const double t190 = w[43] = t103 * t121 + t104 * t133 + t105 * t145 + t106 * t156;
  const double t191 = w[44] = t103 * t123 + t104 * t135 + t105 * t147 + t106 * t158;
  const double t192 = w[45] = t103 * t125 + t104 * t137 + t105 * t149 + t106 * t160;
  const double t193 = w[46] = t103 * t127 + t104 * t139 + t105 * t151 + t106 * t162;
  const double t194 = w[47] = t103 * t122 + t104 * t134 + t105 * t146 + t106 * t157;
  const double t195 = w[48] = t103 * t124 + t104 * t136 + t105 * t148 + t106 * t159;
  const double t196 = w[49] = t103 * t126 + t104 * t138 + t105 * t150 + t106 * t161;
  const double t197 = w[50] = t103 * t128 + t104 * t140 + t105 * t152 + t106 * t163;
  const double t198 = w[51] = t103 * t129 + t104 * t141 + t105 * t154 + t106 * t164;
  const double t199 = w[52] = t103 * t130 + t104 * t142 + t105 * t153 + t106 * t165;
  const double t200 = w[53] = t103 * t131 + t104 * t143 + t105 * in[12] + t106 * t155;
  const double t201 = w[54] = t103 * t132 + t104 * t144 + t105 * t155 + t106 * in[12];
  const double t202 = w[55] = t109 * t121 + t110 * t133 + t111 * t145 + t112 * t156;
  const double t203 = w[56] = t109 * t123 + t110 * t135 + t111 * t147 + t112 * t158;
  const double t204 = w[57] = t109 * t125 + t110 * t137 + t111 * t149 + t112 * t160;
  const double t205 = w[58] = t109 * t127 + t110 * t139 + t111 * t151 + t112 * t162;
  const double t206 = w[59] = t109 * t122 + t110 * t134 + t111 * t146 + t112 * t157;
  const double t207 = w[60] = t109 * t124 + t110 * t136 + t111 * t148 + t112 * t159;
  const double t208 = w[61] = t109 * t126 + t110 * t138 + t111 * t150 + t112 * t161;
  const double t209 = w[62] = t109 * t128 + t110 * t140 + t111 * t152 + t112 * t163;
  const double t210 = w[63] = t109 * t129 + t110 * t141 + t111 * t154 + t112 * t164;
  const double t211 = w[64] = t109 * t130 + t110 * t142 + t111 * t153 + t112 * t165;
  const double t212 = w[65] = t109 * t131 + t110 * t143 + t111 * in[12] + t112 * t155;
  const double t213 = w[66] = t109 * t132 + t110 * t144 + t111 * t155 + t112 * in[12];
  w[67] = -1.0 * t113;
  w[68] = -1.0 * t114;
  const double t216 = t6 * t113 + t7 * t115 + t1 * t117 + in[13] * t119;
  const double t217 = t6 * t114 + t7 * t116 + t1 * t118 + in[13] * t120;
  w[69] = in[18] * (t6 * t92 + t7 * t98 + t1 * t104 + in[13] * t110);
  w[70] = in[18] * t216;
  w[71] = in[18] * t217;
  w[72] = in[18] * (t6 * t177 + t7 * t189 + t1 * t201 + in[13] * t213);
  w[73] = in[18] * (t6 * t170 + t7 * t182 + t1 * t194 + in[13] * t206) + in[17] * t6;
  w[74] = in[18] * (t6 * t171 + t7 * t183 + t1 * t195 + in[13] * t207) + in[17] * t7;
  w[75] = in[18] * (t6 * t172 + t7 * t184 + t1 * t196 + in[13] * t208) + in[17] * t1;
  w[76] = in[18] * (t6 * t173 + t7 * t185 + t1 * t197 + in[13] * t209) + in[17] * in[13];
  w[77] = in[18] * (t6 * t174 + t7 * t186 + t1 * t198 + in[13] * t210) + in[17] * t216;
  w[78] = in[18] * (t6 * t175 + t7 * t187 + t1 * t199 + in[13] * t211) + in[17] * t217;
  w[79] = in[18] * (t6 * t166 + t7 * t178 + t1 * t190 + in[13] * t202) + in[16] * t6;
  w[80] = in[18] * (t6 * t167 + t7 * t179 + t1 * t191 + in[13] * t203) + in[16] * t7;
  w[81] = in[18] * (t6 * t168 + t7 * t180 + t1 * t192 + in[13] * t204) + in[16] * t1;
  w[82] = in[18] * (t6 * t169 + t7 * t181 + t1 * t193 + in[13] * t205) + in[16] * in[13];
  w[83] = in[18] * (t6 * t176 + t7 * t188 + t1 * t200 + in[13] * t212) + 1.0;
  const double t233 = w[84] = t8 * t113 + t9 * t115 + in[13] * t117 + t1 * t119;
  const double t234 = w[85] = t8 * t114 + t9 * t116 + in[13] * t118 + t1 * t120;
  w[86] = in[21] * (t8 * t92 + t9 * t98 + in[13] * t104 + t1 * t110);
  w[87] = in[21] * t233;
  w[88] = in[21] * t234;
  w[89] = in[21] * (t8 * t176 + t9 * t188 + in[13] * t200 + t1 * t212);
  w[90] = in[21] * (t8 * t170 + t9 * t182 + in[13] * t194 + t1 * t206) + in[20] * t8;
  w[91] = in[21] * (t8 * t171 + t9 * t183 + in[13] * t195 + t1 * t207) + in[20] * t9;
}

[[gnu::noinline]] void mechanical_part1(const double* in, double* out, double* w) noexcept {
  const double t241 = in[21] * (w[5] * w[25] + w[6] * w[37] + in[13] * w[49] + w[1] * w[61]) + in[20] * in[13];
  const double t242 = in[21] * (w[5] * w[26] + w[6] * w[38] + in[13] * w[50] + w[1] * w[62]) + in[20] * w[1];
  const double t243 = in[21] * (w[5] * w[27] + w[6] * w[39] + in[13] * w[51] + w[1] * w[63]) + in[20] * w[84];
  const double t244 = in[21] * (w[5] * w[28] + w[6] * w[40] + in[13] * w[52] + w[1] * w[64]) + in[20] * w[85];
  const double t245 = in[21] * (w[5] * w[19] + w[6] * w[31] + in[13] * w[43] + w[1] * w[55]) + in[19] * w[5];
  const double t246 = in[21] * (w[5] * w[20] + w[6] * w[32] + in[13] * w[44] + w[1] * w[56]) + in[19] * w[6];
  const double t247 = in[21] * (w[5] * w[21] + w[6] * w[33] + in[13] * w[45] + w[1] * w[57]) + in[19] * in[13];
  const double t248 = in[21] * (w[5] * w[22] + w[6] * w[34] + in[13] * w[46] + w[1] * w[58]) + in[19] * w[1];
  const double t249 = in[21] * (w[5] * w[30] + w[6] * w[42] + in[13] * w[54] + w[1] * w[66]) + 1.0;
  const double t250 = w[2] * -1.0;
  const double t251 = -in[10];
  const double t252 = -in[11];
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
  out[32] = w[19];
  out[33] = w[20];
  out[34] = w[21];
  out[35] = w[22];
  out[36] = w[23];
  out[37] = w[24];
  out[38] = w[25];
  out[39] = w[26];
  out[40] = w[31];
  out[41] = w[32];
  out[42] = w[33];
  out[43] = w[34];
  out[44] = w[35];
  out[45] = w[36];
  out[46] = w[37];
  out[47] = w[38];
  out[48] = w[43];
  out[49] = w[44];
  out[50] = w[45];
  out[51] = w[46];
  out[52] = w[47];
  out[53] = w[48];
  out[54] = w[49];
  out[55] = w[50];
  out[56] = w[55];
  out[57] = w[56];
  out[58] = w[57];
  out[59] = w[58];
  out[60] = w[59];
  out[61] = w[60];
  out[62] = w[61];
  out[63] = w[62];
  out[64] = w[11];
  out[65] = w[12];
  out[66] = 0.0;
  out[67] = w[13];
  out[68] = w[14];
  out[69] = 0.0;
  out[70] = w[15];
  out[71] = w[16];
  out[72] = 0.0;
  out[73] = w[17];
  out[74] = w[18];
  out[75] = 0.0;
  out[76] = w[27];
  out[77] = w[28];
  out[78] = w[7];
  out[79] = w[39];
  out[80] = w[40];
  out[81] = w[8];
  out[82] = w[51];
  out[83] = w[52];
  out[84] = w[9];
  out[85] = w[63];
  out[86] = w[64];
  out[87] = w[10];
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
  out[104] = w[19];
  out[105] = w[20];
  out[106] = w[21];
  out[107] = w[22];
  out[108] = w[23];
  out[109] = w[24];
  out[110] = w[25];
  out[111] = w[26];
  out[112] = -1.0;
  out[113] = w[0];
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
  out[128] = in[6] * -1.0 + w[1] * w[79] + in[13] * t245;
  out[129] = in[6] * w[0] + w[1] * w[80] + in[13] * t246;
  out[130] = in[6] + w[1] * w[81] + in[13] * t247;
  out[131] = w[1] * w[82] + in[13] * t248;
  out[132] = t250 + w[1] * w[73] + in[13] * w[90];
  out[133] = w[2] * w[0] + w[1] * w[74] + in[13] * w[91];
  out[134] = w[2] + w[1] * w[75] + in[13] * t241;
  out[135] = w[1] * w[76] + in[13] * t242;
  out[136] = in[7] * -1.0 + in[13] * w[79] + w[1] * t245;
  out[137] = in[7] * in[5] + in[13] * w[80] + w[1] * t246;
  out[138] = in[13] * w[81] + w[1] * t247;
  out[139] = in[7] + in[13] * w[82] + w[1] * t248;
  out[140] = t250 + in[13] * w[73] + w[1] * w[90];
  out[141] = w[2] * in[5] + in[13] * w[74] + w[1] * w[91];
  out[142] = in[13] * w[75] + w[1] * t241;
  out[143] = w[2] + in[13] * w[76] + w[1] * t242;
  out[144] = 0.0;
  out[145] = 0.0;
  out[146] = -in[8];
  out[147] = 0.0;
  out[148] = 0.0;
  out[149] = 0.0;
  out[150] = t251;
  out[151] = 0.0;
  out[152] = 0.0;
  out[153] = 0.0;
  out[154] = 0.0;
  out[155] = -in[9];
  out[156] = 0.0;
  out[157] = 0.0;
  out[158] = 0.0;
  out[159] = t252;
  out[160] = 0.0;
  out[161] = 0.0;
  out[162] = 0.0;
  out[163] = 0.0;
  out[164] = 0.0;
  out[165] = 0.0;
  out[166] = w[27];
  out[167] = w[28];
  out[168] = w[7];
  out[169] = 0.0;
  out[170] = 0.0;
  out[171] = 0.0;
  out[172] = 0.0;
  out[173] = 0.0;
  out[174] = 0.0;
  out[175] = w[2] * (w[67] + w[0] * w[13] + w[15]) + w[1] * w[77] + in[13] * t243;
  out[176] = w[2] * (w[68] + w[0] * w[14] + w[16]) + w[1] * w[78] + in[13] * t244;
  out[177] = w[1] * w[69] + in[13] * w[86];
  out[178] = w[2] * (w[67] + in[5] * w[13] + w[17]) + in[13] * w[77] + w[1] * t243;
  out[179] = w[2] * (w[68] + in[5] * w[14] + w[18]) + in[13] * w[78] + w[1] * t244;
  out[180] = in[13] * w[69] + w[1] * w[86];
  out[181] = t251 * w[15] + in[8];
  out[182] = t251 * w[16];
  out[183] = 0.0;
  out[184] = t252 * w[17];
  out[185] = t252 * w[18] + in[9];
  out[186] = 0.0;
  out[187] = 0.0;
  out[188] = 0.0;
  out[189] = 0.0;
  out[190] = 0.0;
  out[191] = 0.0;
  out[192] = 0.0;
  out[193] = w[11];
  out[194] = w[12];
  out[195] = 0.0;
  out[196] = 0.0;
  out[197] = 0.0;
  out[198] = 0.0;
  out[199] = 0.0;
  out[200] = 0.0;
  out[201] = 0.0;
  out[202] = w[1] * w[70] + in[13] * w[87];
  out[203] = w[1] * w[71] + in[13] * w[88];
  out[204] = 0.0;
  out[205] = in[13] * w[70] + w[1] * w[87];
  out[206] = in[13] * w[71] + w[1] * w[88];
  out[207] = 0.0;
  out[208] = in[10];
  out[209] = 0.0;
  out[210] = 0.0;
  out[211] = 0.0;
  out[212] = in[11];
  out[213] = 0.0;
  out[214] = w[3];
  out[215] = w[4];
  out[216] = w[1];
  out[217] = in[13];
  out[218] = w[5];
  out[219] = w[6];
  out[220] = in[13];
  out[221] = w[1];
  out[222] = w[29];
  out[223] = w[41];
  out[224] = w[53];
  out[225] = w[65];
  out[226] = w[30];
  out[227] = w[42];
  out[228] = w[54];
  out[229] = w[66];
  out[230] = 0.0;
  out[231] = 0.0;
  out[232] = w[29];
  out[233] = 0.0;
  out[234] = 0.0;
  out[235] = w[1] * w[83] + in[13] * w[89];
  out[236] = in[13] * w[83] + w[1] * w[89];
  out[237] = 0.0;
  out[238] = 0.0;
  out[239] = 0.0;
  out[240] = 0.0;
  out[241] = w[30];
  out[242] = 0.0;
  out[243] = 0.0;
  out[244] = w[1] * w[72] + in[13] * t249;
  out[245] = in[13] * w[72] + w[1] * t249;
  out[246] = 0.0;
  out[247] = 0.0;
}

}  // namespace
}  // namespace hisnet::generated::half_car_state_space

extern "C" void hisnet_half_car_state_space_mechanical(const double* in, double* out) noexcept {
  double w[92];
  hisnet::generated::half_car_state_space::mechanical_part0(in, out, w);
  hisnet::generated::half_car_state_space::mechanical_part1(in, out, w);
}
