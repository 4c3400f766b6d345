// `hisnet full-car`: the static stiffness table of the cross-axle and per-axle layouts, checked
// against the runtime model it reports (runtime/vehicle/full_car_port_model.h), the cross-axle
// trade (stiffer in roll, softer in warp), and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/load_cases/full_car_load_cases.h"
#include "runtime/vehicle/branch_operator.h"
#include "runtime/vehicle/full_car_port_model.h"
#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;
namespace rt = hisnet::runtime;

nlohmann::json run_json(const std::string& args) {
  const auto r = run_hisnet(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  return nlohmann::json::parse(r.output);
}

TEST(FullCarCli, ReportsTheModelsStaticStiffnessForBothLayouts) {
  const nlohmann::json j = run_json("full-car --json");
  ASSERT_EQ(j["layouts"].size(), 2u);
  const rt::VehicleParameters v = rt::VehicleParameters::defaults();
  const rt::FullCarParameters p = rt::FullCarParameters::with_front_axle(v);
  const rt::BranchOperator G = rt::benchmark_branch(v);
  namespace fc = rt::full_car;
  for (const auto& layout : j["layouts"]) {
    const bool cross = layout["layout"] == "cross-axle";
    const auto pipelines =
        cross ? rt::cross_axle_pipelines(v.R_u, v.R_l, G) : rt::per_axle_pipelines(v.R_u, v.R_l, G);
    const Eigen::MatrixXcd H = rt::full_car_port_frequency_response(p, pipelines, 0.0);
    const double roll = 1.0 / H(fc::kTheta, fc::kMx).real();
    EXPECT_NEAR(layout["roll_stiffness_Nm_per_rad"].get<double>(), roll, 1e-12 * roll);
    EXPECT_TRUE(layout["stable"].get<bool>());
    EXPECT_EQ(layout["states"], 14);  // the benchmark branch adds no states
  }
  const auto& cross = j["layouts"][0];
  const auto& per = j["layouts"][1];
  ASSERT_EQ(cross["layout"], "cross-axle");
  // docs/MODEL.md §3.8: twice the HIS roll stiffness, none in warp.
  EXPECT_GT(cross["roll_stiffness_Nm_per_rad"].get<double>(),
            1.2 * per["roll_stiffness_Nm_per_rad"].get<double>());
  EXPECT_LT(cross["warp_stiffness_N_per_m"].get<double>(),
            0.6 * per["warp_stiffness_N_per_m"].get<double>());
}

TEST(FullCarCli, ACandidateNetworkAddsItsStatesToEveryPipeline) {
  const nlohmann::json j =
      run_json("full-car --json --layout per-axle --network N17 --set R=6e8,I=9e7,C=5e-10");
  ASSERT_EQ(j["layouts"].size(), 1u);
  EXPECT_EQ(j["layouts"][0]["layout"], "per-axle");
  EXPECT_EQ(j["layouts"][0]["states"], 14 + 4 * 2);  // N17's remainder: 2 states per pipeline
  const auto text = run_hisnet("full-car --network N17 --set R=6e8,I=9e7,C=5e-10");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("cross-axle"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("roll (kN m/rad)"), std::string::npos) << text.output;
}

TEST(FullCarCli, ATimeScenarioReportsEveryOutputsPeakPerLayout) {
  const nlohmann::json bump = run_json("full-car --json --scenario bump --bump-corner FR");
  ASSERT_EQ(bump["layouts"].size(), 2u);
  for (const auto& layout : bump["layouts"]) {
    const auto& peak = layout["peak"];
    EXPECT_GT(peak["F_FR"].get<double>(), 100.0) << layout["layout"];  // the wheel on the bump
    EXPECT_GT(peak["F_FR"].get<double>(), peak["F_RL"].get<double>()) << layout["layout"];
  }
  const nlohmann::json braking = run_json("full-car --json --scenario braking --layout cross-axle");
  const auto& peak = braking["layouts"][0]["peak"];
  EXPECT_GT(peak["phi"].get<double>(), 1e-3);     // rad: the body pitches
  EXPECT_LT(peak["theta"].get<double>(), 1e-12);  // and does not roll
  const auto text = run_hisnet("full-car --scenario fishhook");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("theta"), std::string::npos) << text.output;
}

TEST(FullCarCli, BadInputIsRefusedWithItsName) {
  const auto asymmetric = run_hisnet("full-car --set k_R=30000");
  EXPECT_EQ(asymmetric.exit_code, 2) << asymmetric.output;
  EXPECT_NE(asymmetric.output.find("k_L/k_R"), std::string::npos) << asymmetric.output;
  const auto layout = run_hisnet("full-car --layout diagonal");
  EXPECT_NE(layout.exit_code, 0);
  EXPECT_NE(layout.output.find("--layout"), std::string::npos) << layout.output;
  const auto corner = run_hisnet("full-car --scenario bump --bump-corner XX");
  EXPECT_NE(corner.exit_code, 0);
  EXPECT_NE(corner.output.find("--bump-corner"), std::string::npos) << corner.output;
  const auto rear_across = run_hisnet("full-car --scenario bump --bump-corner RL --bump-across");
  EXPECT_EQ(rear_across.exit_code, 2) << rear_across.output;
  EXPECT_NE(rear_across.output.find("use FL or FR"), std::string::npos) << rear_across.output;
  const auto ignored = run_hisnet("full-car --scenario fishhook --bump-corner FL");
  EXPECT_EQ(ignored.exit_code, 2) << ignored.output;
  EXPECT_NE(ignored.output.find("apply to --scenario bump only"), std::string::npos)
      << ignored.output;
  const auto unknown = run_hisnet("full-car --network N99");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
}

// A full-car host (docs/MODEL.md §3.9) is its own layout. At s = 0 its pipe legs carry no
// pressure, so its static stiffness is the built-in layout's; over the bump their oil's inertia
// shows. A half-car host, --layout with a host and --replace without one are refused.
TEST(FullCarCli, AFullCarHostIsItsOwnLayout) {
  const std::string host = HISNET_SOURCE_DIR "/specs/hosts/his_cross_axle.net";
  const nlohmann::json j = run_json("full-car --host " + host + " --json");
  ASSERT_EQ(j["layouts"].size(), 1u);
  const nlohmann::json& h = j["layouts"][0];
  EXPECT_EQ(h["layout"], "host his_cross_axle");
  const nlohmann::json built_in = run_json("full-car --layout cross-axle --json")["layouts"][0];
  const nlohmann::json per_axle = run_json("full-car --host " HISNET_SOURCE_DIR
                                           "/specs/hosts/his_per_axle_full_car.net --json");
  const nlohmann::json per_axle_built_in =
      run_json("full-car --layout per-axle --json")["layouts"][0];
  for (const char* k :
       {"roll_stiffness_Nm_per_rad", "pitch_stiffness_Nm_per_rad", "warp_stiffness_N_per_m"}) {
    EXPECT_NEAR(h[k].get<double>(), built_in[k].get<double>(), 1e-9 * built_in[k].get<double>())
        << k;
    const double p = per_axle_built_in[k].get<double>();
    EXPECT_NEAR(per_axle["layouts"][0][k].get<double>(), p, 1e-9 * p) << "per-axle " << k;
  }
  const auto peak = [](const nlohmann::json& r) {
    return r["layouts"][0]["peak"]["F_FR"].get<double>();
  };
  const double legs = peak(run_json("full-car --host " + host + " --scenario bump --json"));
  const double none = peak(run_json("full-car --layout cross-axle --scenario bump --json"));
  EXPECT_GT(legs, 1.05 * none);  // the legs' oil adds mass to the wheel
  // A candidate at the accumulator inlets adds its states to each pipeline.
  const nlohmann::json n17 = run_json("full-car --host " + host +
                                      " --replace R_Aa --network N17 --set R=6.2e8,I=9e7,C=5e-10"
                                      " --json");
  EXPECT_EQ(n17["layouts"][0]["states"], 18);

  const auto refused = [](const std::string& args, const std::string& fragment) {
    const auto r = run_hisnet(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  };
  refused("full-car --host " + host + " --layout per-axle", "--layout with --host");
  refused("full-car --host " HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net",
          "a half-car host");
  refused("full-car --replace R_Aa", "--replace needs --host");
  // The half car's commands refuse a full-car host before compiling anything.
  refused("ss --host " + host, "a full-car host");
  refused("tf --host " + host + " --replace R_Aa --network N17", "a full-car host");
}

TEST(FullCarCli, TheRoadScenarioReportsTheModelsStationaryRmsForBothLayouts) {
  const nlohmann::json j =
      run_json("full-car --json --scenario road --road-class D --road-speed 25");
  ASSERT_EQ(j["layouts"].size(), 2u);
  const rt::VehicleParameters v = rt::VehicleParameters::defaults();
  const rt::FullCarParameters p = rt::FullCarParameters::with_front_axle(v);
  rt::RoughRoadOptions road;
  road.road_class = rt::RoadClass::kD;
  road.speed = 25.0;
  EXPECT_NEAR(j["wheelbase_delay_s"].get<double>(), p.wheelbase() / 25.0, 1e-12);
  for (const auto& layout : j["layouts"]) {
    const bool cross = layout["layout"] == "cross-axle";
    const rt::BranchOperator G = rt::benchmark_branch(v);
    const Eigen::VectorXd rms = rt::full_car_road_rms(
        rt::full_car_port_state_space(p, cross ? rt::cross_axle_pipelines(v.R_u, v.R_l, G)
                                               : rt::per_axle_pipelines(v.R_u, v.R_l, G)),
        p, road);
    EXPECT_NEAR(layout["rms"]["zdd_s"].get<double>(), rms(rt::full_car::kZddS),
                1e-12 * rms(rt::full_car::kZddS));
    EXPECT_NEAR(layout["rms"]["F_FL"].get<double>(), layout["rms"]["F_FR"].get<double>(),
                1e-9 * layout["rms"]["F_FR"].get<double>());  // mirror corners
  }
  const auto text = run_hisnet("full-car --scenario road");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("stationary RMS"), std::string::npos) << text.output;
  const auto wrong = run_hisnet("full-car --road-class D");
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.output.find("--road-class applies to --scenario road"), std::string::npos)
      << wrong.output;
  const auto bad = run_hisnet("full-car --scenario road --road-class Z");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--road-class Z"), std::string::npos) << bad.output;
}

TEST(FullCarCli, TheFrequencyScenarioIsTheStateSpacesResponseOnALogGrid) {
  const nlohmann::json j = run_json("full-car --json --scenario frequency --layout cross-axle");
  const auto& f = j["f_Hz"];
  ASSERT_EQ(f.size(), 200u);
  EXPECT_NEAR(f.front().get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(f.back().get<double>(), 30.0, 1e-9);
  // A second computation: the state-space realisation, C (sI - A)^-1 B + D + D1 s.
  const rt::VehicleParameters v = rt::VehicleParameters::defaults();
  const rt::FullCarParameters p = rt::FullCarParameters::with_front_axle(v);
  const rt::StateSpace ss = rt::full_car_port_state_space(
      p, rt::cross_axle_pipelines(v.R_u, v.R_l, rt::benchmark_branch(v)));
  namespace fc = rt::full_car;
  const auto& r = j["layouts"][0]["responses"];
  for (const std::size_t k : {0u, 77u, 150u, 199u}) {
    const std::complex<double> s(0.0, 2.0 * M_PI * f[k].get<double>());
    const Eigen::MatrixXcd X = (s * Eigen::MatrixXcd::Identity(ss.num_states(), ss.num_states()) -
                                ss.A.cast<std::complex<double>>())
                                   .partialPivLu()
                                   .solve(ss.B.cast<std::complex<double>>());
    const Eigen::MatrixXcd H = ss.C.cast<std::complex<double>>() * X +
                               ss.D.cast<std::complex<double>>() +
                               s * ss.D1.cast<std::complex<double>>();
    const double force = std::abs(H(fc::kFFR, fc::kZrFR));
    const double roll = std::abs(H(fc::kTheta, fc::kMx));
    EXPECT_NEAR(r["F_FR/z_rFR"]["magnitude"][k].get<double>(), force, 1e-8 * force) << k;
    EXPECT_NEAR(r["theta/M_x"]["magnitude"][k].get<double>(), roll, 1e-8 * roll) << k;
  }
  const auto csv = run_hisnet("full-car --scenario frequency");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_NE(csv.output.find("f_Hz,cross-axle:F_FR/z_rFR"), std::string::npos) << csv.output;
  EXPECT_NE(csv.output.find("per-axle:phi/M_y"), std::string::npos);
}

}  // namespace
