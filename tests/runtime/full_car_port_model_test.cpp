// The 7-DOF full car driven by pipeline port operators (docs/MODEL.md §2.1, issue 17): its
// state space against its direct Laplace solve and against the half-car's, mirror symmetry,
// the static roll, pitch and warp stiffness of the cross-axle and per-axle layouts by hand, and
// the errors for bad pipelines and parameters.
#include "runtime/vehicle/full_car_port_model.h"

#include <gtest/gtest.h>

#include <complex>
#include <string>
#include <vector>

#include "runtime/errors.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/half_car_frequency_response.h"
#include "runtime/vehicle/half_car_model.h"
#include "tests/runtime/test_networks.h"

namespace hisnet::runtime {
namespace {

namespace fc = full_car;
namespace hc = half_car;
using Complex = std::complex<double>;

const std::vector<Complex> kPoints = {Complex(0.0, 0.7), Complex(0.0, 6.0), Complex(0.0, 55.0),
                                      Complex(0.0, 400.0), Complex(-3.0, 20.0)};

double relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).norm() / b.norm();
}

// Two layouts, each with the benchmark branch and with N17 (the state space then carries the
// remainder states of every pipeline).
std::vector<std::pair<std::string, std::vector<FullCarPipeline>>> layouts(
    const VehicleParameters& v) {
  const BranchOperator bench = benchmark_branch(v);
  const BranchOperator n17 = testing::n17_branch(v.C_A);
  return {{"cross-axle benchmark", cross_axle_pipelines(v.R_u, v.R_l, bench)},
          {"per-axle benchmark", per_axle_pipelines(v.R_u, v.R_l, bench)},
          {"cross-axle N17", cross_axle_pipelines(v.R_u, v.R_l, n17)},
          {"per-axle N17", per_axle_pipelines(v.R_u, v.R_l, n17)}};
}

TEST(FullCarPortModel, StateSpaceEqualsTheDirectLaplaceSolve) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters p = FullCarParameters::defaults();
  for (const auto& [name, pipelines] : layouts(v)) {
    const StateSpace ss = full_car_port_state_space(p, pipelines);
    ASSERT_EQ(ss.num_inputs(), 6) << name;
    ASSERT_EQ(ss.num_outputs(), 16) << name;
    EXPECT_TRUE(is_stable(ss)) << name;
    for (const Complex s : kPoints) {
      EXPECT_LT(relative_difference(frequency_response(ss, s),
                                    full_car_port_frequency_response(p, pipelines, s)),
                1e-10)
          << name << " at s = " << s;
    }
  }
}

// With a rigid body both axles share one roll angle, so cutting the cross-axle links does not
// split the full car into two independent half-cars. What is exact: two identical axles
// (a = b), each today's half-car, driven alike (the same road under front and rear wheels on a
// side, twice the roll moment) move exactly as the half-car with half the body, and do not pitch.
TEST(FullCarPortModel, TwoCopiesOfTheHalfCarDrivenAlikeReproduceTheHalfCar) {
  auto v = VehicleParameters::defaults();
  v.R_u = 3.1e8;  // unequal valves: each chamber must get its own (R_u upper, R_l lower)
  v.R_l = 1.7e8;
  FullCarParameters p = FullCarParameters::with_front_axle(v);
  p.a = p.b = 1.3;
  p.m_s = 2 * v.m_s;
  p.I_x = 2 * v.I_r;
  p.k_r = p.k_f;
  for (const auto& [name, G] :
       {std::pair{"benchmark", benchmark_branch(v)}, std::pair{"N17", testing::n17_branch(v.C_A)},
        std::pair{"N12", testing::n12_branch(v.C_A)}}) {
    const StateSpace ss = full_car_port_state_space(p, per_axle_pipelines(v.R_u, v.R_l, G));
    for (const Complex s : kPoints) {
      const Eigen::MatrixXcd F = frequency_response(ss, s);
      const Eigen::MatrixXcd H = half_car_frequency_response(v, G, G, s);  // independent
      // Full-car input combinations equal to the half-car's inputs z_rL, z_rR, M_x.
      Eigen::MatrixXcd Fin(16, 3);
      Fin.col(0) = F.col(fc::kZrFL) + F.col(fc::kZrRL);
      Fin.col(1) = F.col(fc::kZrFR) + F.col(fc::kZrRR);
      Fin.col(2) = 2.0 * F.col(fc::kMx);
      const std::vector<std::pair<int, int>> same = {
          {fc::kZs, hc::kZs},          {fc::kTheta, hc::kTheta},    {fc::kZddS, hc::kZddS},
          {fc::kDeltaFL, hc::kDeltaL}, {fc::kDeltaRL, hc::kDeltaL}, {fc::kDeltaFR, hc::kDeltaR},
          {fc::kDeltaRR, hc::kDeltaR}, {fc::kFFL, hc::kFL},         {fc::kFRL, hc::kFL},
          {fc::kFFR, hc::kFR},         {fc::kFRR, hc::kFR},         {fc::kFtFL, hc::kFtL},
          {fc::kFtRL, hc::kFtL},       {fc::kFtFR, hc::kFtR},       {fc::kFtRR, hc::kFtR}};
      for (const auto& [full, half] : same) {
        EXPECT_LT((Fin.row(full) - H.row(half)).norm(), 1e-9 * H.row(half).norm())
            << name << " " << fc::kOutputNames[full] << " at s = " << s;
      }
      EXPECT_LT(Fin.row(fc::kPhi).norm(),
                1e-10 * (Fin.row(fc::kZs).norm() + Fin.row(fc::kTheta).norm()))
          << name;
    }
  }
}

TEST(FullCarPortModel, MirroringLeftAndRightMirrorsTheResponse) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters p = FullCarParameters::defaults();
  for (const auto& [name, pipelines] : layouts(v)) {
    const StateSpace ss = full_car_port_state_space(p, pipelines);
    for (const Complex s : kPoints) {
      const Eigen::MatrixXcd F = frequency_response(ss, s);
      const double scale = F.norm();
      // Road under FL <-> FR (and RL <-> RR): corner outputs swap sides, roll changes sign.
      const std::vector<std::pair<int, int>> swaps = {
          {fc::kDeltaFL, fc::kDeltaFR}, {fc::kDeltaRL, fc::kDeltaRR}, {fc::kFFL, fc::kFFR},
          {fc::kFRL, fc::kFRR},         {fc::kFtFL, fc::kFtFR},       {fc::kFtRL, fc::kFtRR}};
      for (const auto& [in_left, in_right] :
           {std::pair{fc::kZrFL, fc::kZrFR}, std::pair{fc::kZrRL, fc::kZrRR}}) {
        for (const auto& [left, right] : swaps) {
          EXPECT_LT(std::abs(F(left, in_left) - F(right, in_right)), 1e-10 * scale) << name;
        }
        for (const int same : {fc::kZs, fc::kPhi, fc::kZddS}) {
          EXPECT_LT(std::abs(F(same, in_left) - F(same, in_right)), 1e-10 * scale) << name;
        }
        EXPECT_LT(std::abs(F(fc::kTheta, in_left) + F(fc::kTheta, in_right)), 1e-10 * scale)
            << name;
      }
    }
  }
}

// Statically each pipeline X adds (a_X^T d)^2 / C_A to the stiffness of a strut pattern d, where
// a_X (4) holds its chambers' signed areas (-A_u upper, +A_l lower, docs/MODEL.md §3.1, §3.8).
// For identical axles (a = b) roll, pitch and warp are uncoupled, and in each the tyres act in
// series with the suspension (4 k_t l^2 in roll, 4 k_t a^2 in pitch, k_t per corner in warp):
//   roll  d = -y theta:  cross-axle 8 l^2 (A_u + A_l)^2 / C_A, per-axle 4 l^2 (A_u + A_l)^2 / C_A
//   pitch d = -x phi:    cross-axle 0 (a = b), per-axle 4 a^2 (A_l - A_u)^2 / C_A
//   warp  d = (1,-1,-1,1) w: cross-axle 0, per-axle (A_u + A_l)^2 / C_A at each corner,
// on top of the springs: 4 k l^2 (roll), 4 k a^2 (pitch), k per corner (warp).
TEST(FullCarPortModel, StaticRollPitchAndWarpStiffnessMatchTheHandFormulas) {
  const auto v = VehicleParameters::defaults();
  FullCarParameters p = FullCarParameters::with_front_axle(v);
  p.a = p.b = 1.3;
  p.k_r = p.k_f;
  const double k = p.k_f, l = p.l_f, a = p.a, C = v.C_A, kt = p.k_tf;
  const auto series = [](double x, double y) { return 1.0 / (1.0 / x + 1.0 / y); };
  const double Au = p.upper_area(), Al = p.lower_area();
  const double sum2 = (Au + Al) * (Au + Al), rod2 = (Al - Au) * (Al - Au);
  const BranchOperator G = benchmark_branch(v);  // G(0) = 1/C_A
  struct Expected {
    std::string layout;
    std::vector<FullCarPipeline> pipelines;
    double roll, pitch, warp;
  };
  const std::vector<Expected> cases = {
      {"cross-axle", cross_axle_pipelines(v.R_u, v.R_l, G),
       series(4 * k * l * l + 8 * l * l * sum2 / C, 4 * kt * l * l),
       series(4 * k * a * a, 4 * kt * a * a), series(k, kt)},
      {"per-axle", per_axle_pipelines(v.R_u, v.R_l, G),
       series(4 * k * l * l + 4 * l * l * sum2 / C, 4 * kt * l * l),
       series(4 * k * a * a + 4 * a * a * rod2 / C, 4 * kt * a * a), series(k + sum2 / C, kt)}};
  std::vector<double> measured_roll, measured_warp;
  for (const Expected& e : cases) {
    const Eigen::MatrixXcd F = full_car_port_frequency_response(p, e.pipelines, 0.0);
    const double roll = 1.0 / F(fc::kTheta, fc::kMx).real();
    const double pitch = 1.0 / F(fc::kPhi, fc::kMy).real();
    // A static warp of the road, FL and RR up, FR and RL down: the FL tyre's force per unit.
    const Complex warp = F(fc::kFtFL, fc::kZrFL) - F(fc::kFtFL, fc::kZrFR) -
                         F(fc::kFtFL, fc::kZrRL) + F(fc::kFtFL, fc::kZrRR);
    EXPECT_NEAR(roll, e.roll, 1e-9 * e.roll) << e.layout;
    EXPECT_NEAR(pitch, e.pitch, 1e-9 * e.pitch) << e.layout;
    EXPECT_NEAR(warp.real(), e.warp, 1e-9 * e.warp) << e.layout;
    measured_roll.push_back(roll);
    measured_warp.push_back(warp.real());
    // And the state space agrees at s = 0.
    const Eigen::MatrixXcd S = frequency_response(full_car_port_state_space(p, e.pipelines), 0.0);
    EXPECT_NEAR(1.0 / S(fc::kTheta, fc::kMx).real(), e.roll, 1e-9 * e.roll) << e.layout;
  }
  // The cross-axle selling point: twice the per-axle roll stiffness from the HIS, no warp.
  EXPECT_GT(measured_roll[0], measured_roll[1]);
  EXPECT_LT(measured_warp[0], measured_warp[1]);
}

TEST(FullCarPortModel, BadPipelinesAndParametersAreRefusedByName) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters p = FullCarParameters::defaults();
  std::vector<FullCarPipeline> pipelines = per_axle_pipelines(v.R_u, v.R_l, benchmark_branch(v));
  const auto expect_model_error = [&](const std::vector<FullCarPipeline>& ps,
                                      const std::string& fragment) {
    try {
      (void)full_car_port_state_space(p, ps);
      FAIL() << "expected: " << fragment;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  std::vector<FullCarPipeline> missing = pipelines;
  missing.pop_back();  // rear B gone: RL lower and RR upper are sealed
  expect_model_error(missing, "chamber RL lower is the port of no pipeline");
  std::vector<FullCarPipeline> twice = pipelines;
  twice.push_back(pipelines[0]);
  expect_model_error(twice, "chamber FL upper is a port in both pipeline A and pipeline E");
  std::vector<FullCarPipeline> asymmetric = pipelines;
  asymmetric[1].num[1][0] *= 2;
  expect_model_error(asymmetric, "pipeline B: H[0][1]");
  EXPECT_THROW((void)star_pipeline({{fc::kFL, true}}, {1.0, 2.0}, benchmark_branch(v)), ModelError);

  FullCarParameters bad = p;
  bad.I_y = -1;
  try {
    (void)full_car_port_state_space(bad, pipelines);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("I_y"), std::string::npos) << e.what();
  }
  VehicleParameters lopsided = v;
  lopsided.k_R = 2 * v.k_L;
  try {
    (void)FullCarParameters::with_front_axle(lopsided);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("k_L/k_R"), std::string::npos) << e.what();
  }
}

TEST(FullCarParameters, TheDefaultFrontAxleIsTheHalfCar) {
  const auto v = VehicleParameters::defaults();
  const FullCarParameters d = FullCarParameters::defaults();
  const FullCarParameters f = FullCarParameters::with_front_axle(v);
  // The front axle carries m_s b / (a + b) = the half-car's 600 kg (to the defaults' rounding).
  EXPECT_NEAR(d.m_s * d.b / d.wheelbase(), v.m_s, 0.5);
  EXPECT_NEAR(d.I_x * d.b / d.wheelbase(), v.I_r, 0.5);
  EXPECT_NEAR(f.m_s, d.m_s, 0.5);
  EXPECT_EQ(d.l_f, v.l_L);
  EXPECT_EQ(d.k_f, v.k_L);
  EXPECT_EQ(d.D_b, v.D_b);
  // The rear spring gives the rear the front's ride frequency: k / (axle share of m_s) alike.
  EXPECT_NEAR(d.k_r / (d.m_s * d.a / d.wheelbase()), d.k_f / (d.m_s * d.b / d.wheelbase()),
              1e-3 * d.k_f / v.m_s);
  // Pitch inertia near the dynamic index 1 (I_y = m_s a b), typical of passenger cars.
  EXPECT_NEAR(d.I_y / (d.m_s * d.a * d.b), 1.0, 0.05);
  d.validate();
}

}  // namespace
}  // namespace hisnet::runtime
