// `hisnet ss`: the state space of a bound half-car. Its JSON is checked against `hisnet tf`
// (C (jwI - A)^-1 B + D + jw D1 from the printed matrices equals the transfer function), its
// poles against the eigenvalues of the printed A, and its errors against the other commands'.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/run_command.h"

namespace {

using hisnet::testing::run_hisnet;
using cd = std::complex<double>;

constexpr const char* kN17 = "--network N17 --set R=1e8,I=1e6,C=1e-10";

nlohmann::json run_json(const std::string& args) {
  const auto r = run_hisnet(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  return nlohmann::json::parse(r.output);
}

Eigen::MatrixXd matrix(const nlohmann::json& rows, Eigen::Index n_rows, Eigen::Index n_cols) {
  EXPECT_EQ(rows.size(), static_cast<size_t>(n_rows));
  Eigen::MatrixXd m(n_rows, n_cols);
  for (Eigen::Index i = 0; i < n_rows; ++i) {
    const auto& row = rows.at(static_cast<size_t>(i));
    EXPECT_EQ(row.size(), static_cast<size_t>(n_cols)) << "row " << i;
    for (Eigen::Index k = 0; k < n_cols; ++k)
      m(i, k) = row.at(static_cast<size_t>(k)).get<double>();
  }
  return m;
}

Eigen::Index index_of(const nlohmann::json& names, const std::string& name) {
  const auto list = names.get<std::vector<std::string>>();
  const auto it = std::find(list.begin(), list.end(), name);
  EXPECT_NE(it, list.end()) << name;
  return static_cast<Eigen::Index>(it - list.begin());
}

TEST(SsCommand, N17HasTwelveNamedStatesAndMatchesTheTransferFunction) {
  const auto j = run_json(std::string("ss ") + kN17 + " --json");
  EXPECT_EQ(j["network"], "C | (R + I)");
  const std::vector<std::string> states{"z_s",    "theta",  "z_uL",   "z_uR",   "v_z_s",  "v_theta",
                                        "v_z_uL", "v_z_uR", "eta_A1", "eta_A2", "eta_B1", "eta_B2"};
  EXPECT_EQ(j["states"].get<std::vector<std::string>>(), states);
  EXPECT_EQ(j["inputs"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"z_rL", "z_rR", "M_x"}));
  ASSERT_EQ(j["outputs"].size(), 9u);
  const Eigen::Index n = 12, m = 3, p = 9;
  const Eigen::MatrixXd A = matrix(j["A"], n, n), B = matrix(j["B"], n, m),
                        C = matrix(j["C"], p, n), D = matrix(j["D"], p, m),
                        D1 = matrix(j["D1"], p, m);
  const Eigen::Index out = index_of(j["outputs"], "F_R"), in = index_of(j["inputs"], "z_rR");
  for (const std::string w : {"9.42", "62.8"}) {
    const cd s(0.0, std::stod(w));
    const Eigen::MatrixXcd resolvent = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<cd>();
    const Eigen::MatrixXcd H = C.cast<cd>() * resolvent.partialPivLu().solve(B.cast<cd>()) +
                               D.cast<cd>() + s * D1.cast<cd>();
    const auto tf = run_json(std::string("tf ") + kN17 + " --output F_R --input z_rR --eval 0+" +
                             w + "j --json");
    const cd expected(tf["value"][0].get<double>(), tf["value"][1].get<double>());
    EXPECT_LE(std::abs(H(out, in) - expected), 1e-8 * std::abs(expected))
        << "w = " << w << ": ss " << H(out, in) << ", tf " << expected;
  }
}

TEST(SsCommand, BenchmarkHasEightStatesAndIsStable) {
  const auto j = run_json("ss --network benchmark --json");
  EXPECT_EQ(j["states"].size(), 8u);
  EXPECT_EQ(j["A"].size(), 8u);
  EXPECT_EQ(j["poles"].size(), 8u);
  EXPECT_EQ(j["stable"], true);
  EXPECT_FALSE(j.contains("unstable_reason"));
}

// runtime::poles sorts by real part, then imaginary part.
void expect_poles_are_eigenvalues_of_a(const nlohmann::json& j) {
  const auto n = static_cast<Eigen::Index>(j["states"].size());
  const Eigen::MatrixXd A = matrix(j["A"], n, n);
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
  std::vector<cd> eig(solver.eigenvalues().data(), solver.eigenvalues().data() + n);
  std::sort(eig.begin(), eig.end(), [](cd a, cd b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  ASSERT_EQ(j["poles"].size(), static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& pole = j["poles"][static_cast<size_t>(i)];
    ASSERT_EQ(pole.size(), 2u);
    const cd p(pole[0].get<double>(), pole[1].get<double>());
    const cd e = eig[static_cast<size_t>(i)];
    EXPECT_LE(std::abs(p - e), 1e-9 * std::max(1.0, std::abs(e)))
        << "pole " << i << ": " << p << " vs eigenvalue " << e;
  }
}

TEST(SsCommand, PolesAreTheSortedEigenvaluesOfA) {
  expect_poles_are_eigenvalues_of_a(run_json(std::string("ss ") + kN17 + " --json"));
  expect_poles_are_eigenvalues_of_a(run_json("ss --network benchmark --json"));
}

TEST(SsCommand, TextHasNamesMatricesPolesAndStability) {
  const auto r = run_hisnet(std::string("ss ") + kN17);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* fragment :
       {"of N17 (C | (R + I)): 12 states, 3 inputs, 9 outputs", "inputs:  z_rL z_rR M_x", "eta_B2",
        "\nA (12 x 12", "\nB (12 x 3", "\nC (9 x 12)", "\nD (9 x 3)", "\nD1 (9 x 3", "poles: 12 (",
        "f_n (Hz)", "zeta", "stable: yes"}) {
    EXPECT_NE(r.output.find(fragment), std::string::npos) << fragment << "\n" << r.output;
  }
}

TEST(SsCommandErrors, UnknownSetNameExitsTwoNamingIt) {
  const auto r = run_hisnet(std::string("ss ") + kN17 + ",X_q=5 --json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no parameter 'X_q'"), std::string::npos) << r.output;
}

TEST(SsCommandErrors, BadValuesExitTwo) {
  const auto range = run_hisnet("ss --set k_L=-5");
  EXPECT_EQ(range.exit_code, 2) << range.output;
  EXPECT_NE(range.output.find("k_L = -5 is out of range"), std::string::npos) << range.output;
  const auto missing = run_hisnet("ss --network N17 --set R=1e8,I=1e6");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("parameter 'C' has no value"), std::string::npos) << missing.output;
}

}  // namespace
