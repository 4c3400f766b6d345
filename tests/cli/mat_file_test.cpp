// MAT-files (issue 18): `hisnet ss --mat FILE` writes what MATLAB's ss(A, B, C, D) and
// scipy.io.loadmat need, read back here with libmatio itself, equal to `ss --json` to the bit;
// the writer is atomic and a folder that cannot take the file is a clear error.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

#include <Eigen/Dense>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/report/mat_file.h"
#include "network/errors.h"
#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using hisnet::cli::report::MatFileWriter;
using hisnet::cli::report::MatStruct;
using hisnet::testing::run_hisnet;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hisnet-mat-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A MAT-file opened for reading with libmatio; variables read whole.
class MatReader {
 public:
  explicit MatReader(const fs::path& p) : mat_(Mat_Open(p.c_str(), MAT_ACC_RDONLY)) {}
  ~MatReader() {
    if (mat_) Mat_Close(mat_);
  }
  bool ok() const { return mat_ != nullptr; }
  // rows x cols and the column-major data of a double matrix (empty when absent).
  std::vector<double> doubles(const std::string& name, std::size_t& rows, std::size_t& cols) {
    matvar_t* v = Mat_VarRead(mat_, name.c_str());
    std::vector<double> out;
    rows = cols = 0;
    if (v && v->class_type == MAT_C_DOUBLE && v->rank == 2 && !v->isComplex) {
      rows = v->dims[0];
      cols = v->dims[1];
      const auto* d = static_cast<const double*>(v->data);
      if (d) out.assign(d, d + rows * cols);
    }
    Mat_VarFree(v);
    return out;
  }
  std::string text_of(matvar_t* v) {
    if (!v || v->class_type != MAT_C_CHAR || v->data == nullptr) return "";
    return std::string(static_cast<const char*>(v->data), v->dims[0] * v->dims[1]);
  }
  std::string text(const std::string& name) {
    matvar_t* v = Mat_VarRead(mat_, name.c_str());
    std::string s = text_of(v);
    Mat_VarFree(v);
    return s;
  }
  std::vector<std::string> texts(const std::string& name) {
    matvar_t* v = Mat_VarRead(mat_, name.c_str());
    std::vector<std::string> out;
    if (v && v->class_type == MAT_C_CELL) {
      for (std::size_t i = 0; i < v->dims[0] * v->dims[1]; ++i)
        out.push_back(text_of(Mat_VarGetCell(v, static_cast<int>(i))));
    }
    Mat_VarFree(v);
    return out;
  }

 public:
  /// A variable read whole (struct members included); free with Mat_VarFree.
  matvar_t* read(const std::string& name) { return Mat_VarRead(mat_, name.c_str()); }

 private:
  mat_t* mat_;
};

// Member `field` of element `index` of a struct (array) variable, or nullptr.
matvar_t* member(matvar_t* s, const std::string& field, std::size_t index = 0) {
  if (!s || s->class_type != MAT_C_STRUCT) return nullptr;
  return Mat_VarGetStructFieldByName(s, field.c_str(), index);
}

std::vector<double> doubles_of(matvar_t* v) {
  if (!v || v->class_type != MAT_C_DOUBLE || v->data == nullptr) return {};
  const auto* d = static_cast<const double*>(v->data);
  return std::vector<double>(d, d + v->dims[0] * v->dims[1]);
}

std::string text_of_member(matvar_t* v) {
  if (!v || v->class_type != MAT_C_CHAR || v->data == nullptr) return "";
  return std::string(static_cast<const char*>(v->data), v->dims[0] * v->dims[1]);
}

std::vector<std::string> texts_of(matvar_t* v) {
  std::vector<std::string> out;
  if (v && v->class_type == MAT_C_CELL) {
    for (std::size_t i = 0; i < v->dims[0] * v->dims[1]; ++i)
      out.push_back(text_of_member(Mat_VarGetCell(v, static_cast<int>(i))));
  }
  return out;
}

std::vector<double> column_major(const nlohmann::json& rows) {
  std::vector<double> out;
  const std::size_t r = rows.size(), c = r ? rows[0].size() : 0;
  for (std::size_t k = 0; k < c; ++k)
    for (std::size_t i = 0; i < r; ++i) out.push_back(rows[i][k].get<double>());
  return out;
}

TEST(MatFile, SsWritesTheMatricesAndNamesThatSsJsonPrints) {
  const fs::path dir = fresh_dir("ss");
  const std::string net = "--network N17 --set R=1e8,I=1e6,C=1e-11";
  const auto r = run_hisnet("ss " + net + " --mat " + (dir / "n17.mat").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto js = run_hisnet("ss " + net + " --json");
  ASSERT_EQ(js.exit_code, 0) << js.output;
  const auto j = nlohmann::json::parse(js.output);
  MatReader mat(dir / "n17.mat");
  ASSERT_TRUE(mat.ok());
  for (const char* m : {"A", "B", "C", "D", "D1"}) {
    std::size_t rows = 0, cols = 0;
    const std::vector<double> got = mat.doubles(m, rows, cols);
    EXPECT_EQ(rows, j.at(m).size()) << m;
    EXPECT_EQ(got, column_major(j.at(m))) << m;  // bit for bit
  }
  EXPECT_EQ(mat.texts("state_names"), j.at("states").get<std::vector<std::string>>());
  EXPECT_EQ(mat.texts("input_names"), j.at("inputs").get<std::vector<std::string>>());
  EXPECT_EQ(mat.texts("output_names"), j.at("outputs").get<std::vector<std::string>>());
  EXPECT_EQ(mat.text("network"), j.at("network").get<std::string>());
  std::size_t rows = 0, cols = 0;
  const std::vector<double> re = mat.doubles("poles_re", rows, cols);
  ASSERT_EQ(re.size(), j.at("poles").size());
  for (std::size_t i = 0; i < re.size(); ++i) EXPECT_EQ(re[i], j.at("poles")[i][0].get<double>());
  EXPECT_EQ(mat.doubles("stable", rows, cols), std::vector<double>{1.0});
  EXPECT_EQ(mat.doubles("marginal", rows, cols), std::vector<double>{0.0});
  fs::remove_all(dir);
}

TEST(MatFile, SimulateWritesTheHistoriesWithTheStateSpaceAndTheJsonPeaks) {
  const fs::path dir = fresh_dir("simulate");
  const std::string args = "simulate --network N17 --set R=1e8,I=1e6,C=1e-11 --scenario bump";
  const auto r = run_hisnet(args + " --json --mat " + (dir / "bump.mat").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  MatReader mat(dir / "bump.mat");
  ASSERT_TRUE(mat.ok());
  const std::size_t samples = j.at("samples").get<std::size_t>();
  std::size_t rows = 0, cols = 0;
  const std::vector<double> t = mat.doubles("t", rows, cols);
  ASSERT_EQ(rows, samples);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), static_cast<double>(samples - 1) * j.at("step_s").get<double>());
  const auto inputs = mat.texts("input_names");
  (void)mat.doubles("u", rows, cols);
  EXPECT_EQ(rows, samples);
  EXPECT_EQ(cols, inputs.size());
  (void)mat.doubles("du", rows, cols);
  EXPECT_EQ(cols, inputs.size());
  const auto outputs = mat.texts("output_names");
  (void)mat.doubles("y", rows, cols);
  EXPECT_EQ(rows, samples);
  ASSERT_EQ(cols, outputs.size());
  const std::vector<double> peak = mat.doubles("peak", rows, cols);
  ASSERT_EQ(peak.size(), outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    EXPECT_EQ(peak[i], j.at("outputs").at(outputs[i]).at("peak").get<double>()) << outputs[i];
  }
  (void)mat.doubles("A", rows, cols);
  EXPECT_EQ(rows, mat.texts("state_names").size());
  EXPECT_EQ(mat.text("scenario"), "bump");
  fs::remove_all(dir);
}

TEST(MatFile, AFolderThatCannotTakeTheFileIsAClearErrorNamingIt) {
  const auto r = run_hisnet("ss --mat /proc/hisnet-no-such-folder/x.mat");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mat /proc/hisnet-no-such-folder/x.mat"), std::string::npos)
      << r.output;
  // simulate finds it before simulating, so a --csv beside it is not written either.
  const fs::path dir = fresh_dir("early");
  const auto s = run_hisnet("simulate --scenario bump --csv " + (dir / "run.csv").string() +
                            " --mat /proc/hisnet-no-such-folder/x.mat");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("--mat /proc/hisnet-no-such-folder/x.mat"), std::string::npos)
      << s.output;
  EXPECT_FALSE(fs::exists(dir / "run.csv"));
  fs::remove_all(dir);
}

TEST(MatFile, AWriterDestroyedBeforeCommitLeavesTheTargetAsItWas) {
  const fs::path dir = fresh_dir("atomic");
  const fs::path target = dir / "keep.mat";
  std::ofstream(target) << "mine\n";
  {
    MatFileWriter w(target, "--mat");
    w.scalar("x", 1.0);
  }  // no commit
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "mine");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);  // no temporary left
  {
    MatFileWriter w(target, "--mat");
    w.vector("v", {1.0, 2.0, 3.0});
    w.texts("empty", {});
    w.text("blank", "");
    w.commit();
  }
  MatReader mat(target);
  ASSERT_TRUE(mat.ok());
  std::size_t rows = 0, cols = 0;
  EXPECT_EQ(mat.doubles("v", rows, cols), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(rows, 3u);
  EXPECT_EQ(cols, 1u);
  EXPECT_TRUE(mat.texts("empty").empty());
  fs::remove_all(dir);
}

TEST(MatFile, StructsAndStructArraysKeepTheirFieldsInOrder) {
  const fs::path dir = fresh_dir("struct");
  MatStruct inner;
  inner.scalar("R_R_Au", 2.5);
  MatStruct one;
  one.text("id", "N17").matrix("A", Eigen::MatrixXd::Identity(2, 2)).structure("values", inner);
  MatStruct two;
  two.text("id", "N9").matrix("A", Eigen::MatrixXd::Zero(0, 0)).structure("values", MatStruct{});
  {
    MatFileWriter mat(dir / "s.mat", "--mat");
    mat.structure("one", one);
    mat.structures("list", {one, two});
    mat.structures("none", {});
    mat.commit();
  }
  MatReader r(dir / "s.mat");
  ASSERT_TRUE(r.ok());
  matvar_t* list = r.read("list");
  ASSERT_NE(list, nullptr);
  EXPECT_EQ(list->class_type, MAT_C_STRUCT);
  EXPECT_EQ(list->dims[0], 1u);
  EXPECT_EQ(list->dims[1], 2u);
  EXPECT_EQ(text_of_member(member(list, "id", 1)), "N9");
  EXPECT_EQ(doubles_of(member(list, "A", 0)), (std::vector<double>{1, 0, 0, 1}));
  EXPECT_EQ(doubles_of(member(member(list, "values", 0), "R_R_Au")), std::vector<double>{2.5});
  Mat_VarFree(list);
  matvar_t* none = r.read("none");
  ASSERT_NE(none, nullptr);
  EXPECT_EQ(none->dims[1], 0u);
  Mat_VarFree(none);
  matvar_t* single = r.read("one");
  ASSERT_NE(single, nullptr);
  EXPECT_EQ(single->dims[0] * single->dims[1], 1u);
  EXPECT_EQ(text_of_member(member(single, "id")), "N17");
  EXPECT_EQ(doubles_of(member(member(single, "values"), "R_R_Au")), std::vector<double>{2.5});
  Mat_VarFree(single);
  fs::remove_all(dir);
}

TEST(MatFile, AStructArrayOfDifferentFieldsIsABug) {
  const fs::path dir = fresh_dir("struct-bad");
  MatStruct a, b;
  a.scalar("x", 1);
  b.scalar("y", 1);
  MatFileWriter mat(dir / "s.mat", "--mat");
  EXPECT_THROW(mat.structures("list", {a, b}), hisnet::InternalError);
  EXPECT_THROW(MatStruct().scalar("x", 1).scalar("x", 2), hisnet::InternalError);
  EXPECT_EQ(MatStruct::identifier("R@R_Au"), "R_R_Au");
  EXPECT_EQ(MatStruct::identifier("1st"), "x1st");
  // Names identifier() would merge stay apart.
  std::vector<std::string> used;
  EXPECT_EQ(MatStruct::unique_identifier("R.1", used), "R_1");
  EXPECT_EQ(MatStruct::unique_identifier("R_1", used), "R_1_2");
  EXPECT_EQ(MatStruct::unique_identifier(std::string(70, 'a'), used), std::string(63, 'a'));
  EXPECT_EQ(MatStruct::unique_identifier(std::string(64, 'a'), used), std::string(61, 'a') + "_2");
  fs::remove_all(dir);
}

TEST(MatFile, DesignWritesTheTableAndEachCandidatesOptimisedStateSpace) {
  const fs::path dir = fresh_dir("design");
  const auto r = run_hisnet(
      "design --network N4 --network N9 --budget 400 --threads 2 --no-plots "
      "--out " +
      (dir / "study").string() + " --mat " + (dir / "study.mat").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report_file(dir / "study" / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  MatReader mat(dir / "study.mat");
  ASSERT_TRUE(mat.ok());

  // The table: benchmark, optimised benchmark, then the candidates by rank, as report.json.
  matvar_t* table = mat.read("table");
  ASSERT_NE(table, nullptr);
  const std::vector<double> J = doubles_of(member(table, "J"));
  const std::vector<std::string> ids = texts_of(member(table, "id"));
  ASSERT_EQ(J.size(), 2 + report["candidates"].size());
  EXPECT_EQ(J[0], report["benchmark"]["J"].get<double>());
  EXPECT_EQ(J[1], report["optimised_benchmark"]["J"].get<double>());
  for (std::size_t k = 0; k < report["candidates"].size(); ++k) {
    EXPECT_EQ(ids[2 + k], report["candidates"][k]["id"].get<std::string>());
    EXPECT_EQ(J[2 + k], report["candidates"][k]["J"].get<double>());
  }
  Mat_VarFree(table);

  // Each candidate's struct: its values and the state space that `ss` prints at them.
  matvar_t* cands = mat.read("candidates");
  ASSERT_NE(cands, nullptr);
  ASSERT_EQ(cands->dims[1], report["candidates"].size());
  for (std::size_t k = 0; k < report["candidates"].size(); ++k) {
    const auto& c = report["candidates"][k];
    EXPECT_EQ(text_of_member(member(cands, "id", k)), c["id"].get<std::string>());
    std::string set;
    for (const auto& [name, v] : c["values"].items()) {
      set += (set.empty() ? "" : ",") + name + "=" + fmt::format("{:.17g}", v.get<double>());
      EXPECT_EQ(doubles_of(member(member(cands, "values", k), name)),
                std::vector<double>{v.get<double>()});
    }
    const auto ss = run_hisnet("ss --network \"" + c["network"].get<std::string>() + "\" --set " +
                               set + " --json");
    ASSERT_EQ(ss.exit_code, 0) << ss.output;
    const auto js = nlohmann::json::parse(ss.output);
    EXPECT_EQ(doubles_of(member(cands, "A", k)), column_major(js["A"])) << c["id"];
    EXPECT_EQ(doubles_of(member(cands, "D1", k)), column_major(js["D1"])) << c["id"];
    EXPECT_EQ(texts_of(member(cands, "state_names", k)),
              js["states"].get<std::vector<std::string>>());
    EXPECT_EQ(doubles_of(member(cands, "stable", k)),
              std::vector<double>{js["stable"].get<bool>() ? 1.0 : 0.0});
  }
  Mat_VarFree(cands);
  EXPECT_EQ(mat.text("best"), report["best"].get<std::string>());
  EXPECT_EQ(mat.text("vehicle_model"), "half-car");
  EXPECT_EQ(mat.text("J_unit"), "N");
  matvar_t* half_table = mat.read("table");
  EXPECT_EQ(member(half_table, "peak_pitch_deg"), nullptr) << "a full-car column on the half car";
  Mat_VarFree(half_table);
  for (const char* reference : {"benchmark", "optimised_benchmark"}) {
    matvar_t* b = mat.read(reference);
    ASSERT_NE(b, nullptr) << reference;
    EXPECT_EQ(doubles_of(member(b, "J")),
              std::vector<double>{report[reference]["J"].get<double>()});
    EXPECT_EQ(doubles_of(member(member(b, "values"), "R")),
              std::vector<double>{report[reference]["values"]["R"].get<double>()});
    EXPECT_EQ(member(b, "A") ? member(b, "A")->dims[0] : 0u, 8u)
        << reference;  // the benchmark's 8 states
    Mat_VarFree(b);
  }
  // report.json lists the file.
  bool listed = false;
  for (const auto& f : report["files"])
    listed = listed || f.get<std::string>() == (dir / "study.mat").string();
  EXPECT_TRUE(listed) << report["files"].dump();
  fs::remove_all(dir);
}

// The full car's study (docs/MODEL.md §5.8): the 7-DOF state spaces the study evaluated, with
// each design's pitch and warp; the warp stiffness recomputed from the MAT-file's own matrices
// (the DC gain of F_tFL under a unit warp) equals the study's.
TEST(MatFile, FullCarDesignWritesTheSevenDofStateSpacesWithPitchAndWarp) {
  const fs::path dir = fresh_dir("full-car");
  const auto r = run_hisnet(
      "design --vehicle-model full-car --only N1,N5,N7 --budget 300 --threads 1 --seed 2 "
      "--no-plots --out " +
      (dir / "study").string() + " --mat " + (dir / "fc.mat").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report_file(dir / "study" / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  MatReader mat(dir / "fc.mat");
  ASSERT_TRUE(mat.ok());
  EXPECT_EQ(mat.text("vehicle_model"), "full-car");
  EXPECT_EQ(mat.text("J_unit"), "N");
  std::size_t rows = 0, cols = 0;
  EXPECT_EQ(mat.doubles("pitch_ref_deg", rows, cols),
            std::vector<double>{report["settings"]["pitch_ref_deg"].get<double>()});
  EXPECT_EQ(mat.doubles("warp_limit_N_per_m", rows, cols),
            std::vector<double>{report["settings"]["warp_limit_N_per_m"].get<double>()});

  matvar_t* table = mat.read("table");
  ASSERT_NE(table, nullptr);
  const std::vector<double> pitch = doubles_of(member(table, "peak_pitch_deg"));
  ASSERT_EQ(pitch.size(), 2 + report["candidates"].size());
  EXPECT_EQ(pitch[0], report["benchmark"]["full_car"]["peak_pitch_deg"].get<double>());
  Mat_VarFree(table);

  matvar_t* cands = mat.read("candidates");
  ASSERT_NE(cands, nullptr);
  ASSERT_EQ(cands->dims[1], report["candidates"].size());
  int at_limit = 0;
  for (std::size_t k = 0; k < report["candidates"].size(); ++k) {
    const auto& c = report["candidates"][k];
    // An optimum at a limit (N5 R | I with I -> inf is N1 R, on the full car) has the matrices of
    // the network it reduces to, not empty ones.
    const bool limit = c.value("at_limit", false);
    at_limit += limit ? 1 : 0;
    EXPECT_EQ(text_of_member(member(cands, "state_space_of", k)),
              limit ? c["reduces_to"].get<std::string>() : c["id"].get<std::string>());
    EXPECT_EQ(text_of_member(member(cands, "ss_message", k)), "") << c["id"];
    const auto outputs = texts_of(member(cands, "output_names", k));
    ASSERT_EQ(outputs.size(), 16u) << c["id"];
    const auto inputs = texts_of(member(cands, "input_names", k));
    ASSERT_EQ(inputs.size(), 6u);
    EXPECT_EQ(doubles_of(member(cands, "warp_stiffness_N_per_m", k)),
              std::vector<double>{c["full_car"]["warp_stiffness_N_per_m"].get<double>()});
    matvar_t* A = member(cands, "A", k);
    ASSERT_NE(A, nullptr);
    const auto n = static_cast<Eigen::Index>(A->dims[0]);
    EXPECT_GE(n, 14) << "the 14 mechanical states and the branch's";
    const std::vector<double> a = doubles_of(A), b = doubles_of(member(cands, "B", k)),
                              cm = doubles_of(member(cands, "C", k)),
                              d = doubles_of(member(cands, "D", k));
    const Eigen::MatrixXd Bm = Eigen::Map<const Eigen::MatrixXd>(b.data(), n, 6);
    const Eigen::MatrixXd Cm = Eigen::Map<const Eigen::MatrixXd>(cm.data(), 16, n);
    const Eigen::MatrixXd Dm = Eigen::Map<const Eigen::MatrixXd>(d.data(), 16, 6);
    const Eigen::MatrixXd Am = Eigen::Map<const Eigen::MatrixXd>(a.data(), n, n);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
    w << 1.0, -1.0, -1.0, 1.0, 0.0, 0.0;  // FL and RR up, FR and RL down
    const auto out = static_cast<Eigen::Index>(std::find(outputs.begin(), outputs.end(), "F_tFL") -
                                               outputs.begin());
    ASSERT_LT(out, 16);
    const Eigen::VectorXd x = Am.fullPivLu().solve(Bm * w);
    const double warp = Dm.row(out).dot(w) - Cm.row(out).dot(x);
    const double expected = c["full_car"]["warp_stiffness_N_per_m"].get<double>();
    EXPECT_NEAR(warp, expected, 1e-9 * std::abs(expected)) << c["id"];
  }
  EXPECT_GE(at_limit, 1) << "no optimum at a limit: the case this test also covers is missing";
  Mat_VarFree(cands);
  fs::remove_all(dir);
}

TEST(MatFile, DesignRefusesAMatFileItCannotWriteBeforeTheStudy) {
  const fs::path dir = fresh_dir("design-bad");
  const auto r = run_hisnet("design --network N4 --budget 400 --out " + (dir / "study").string() +
                            " --mat /proc/hisnet-no-such-folder/x.mat");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--mat /proc/hisnet-no-such-folder/x.mat"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "study" / "runs.jsonl"));
  const auto d = run_hisnet("design --dry-run --mat " + (dir / "x.mat").string());
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.output.find("a dry run (--dry-run) writes nothing"), std::string::npos) << d.output;
  // A directory as the target is refused at once too, not at the rename after the study.
  const auto g = run_hisnet("design --network N4 --budget 400 --out " + (dir / "study2").string() +
                            " --mat " + dir.string());
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.output.find("--mat " + dir.string() + ": is a directory"), std::string::npos)
      << g.output;
  EXPECT_FALSE(fs::exists(dir / "study2" / "runs.jsonl"));
  fs::remove_all(dir);
}

TEST(MatFile, VariableNamesAreMatlabIdentifiers) {
  EXPECT_TRUE(MatFileWriter::valid_name("state_names"));
  EXPECT_FALSE(MatFileWriter::valid_name("1x"));
  EXPECT_FALSE(MatFileWriter::valid_name("a-b"));
  EXPECT_FALSE(MatFileWriter::valid_name(std::string(64, 'a')));
}

}  // namespace
