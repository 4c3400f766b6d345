// MAT-files (issue 18): `hisnet ss --mat FILE` writes what MATLAB's ss(A, B, C, D) and
// scipy.io.loadmat need, read back here with libmatio itself, equal to `ss --json` to the bit;
// the writer is atomic and a folder that cannot take the file is a clear error.
#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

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

 private:
  mat_t* mat_;
};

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

TEST(MatFile, VariableNamesAreMatlabIdentifiers) {
  EXPECT_TRUE(MatFileWriter::valid_name("state_names"));
  EXPECT_FALSE(MatFileWriter::valid_name("1x"));
  EXPECT_FALSE(MatFileWriter::valid_name("a-b"));
  EXPECT_FALSE(MatFileWriter::valid_name(std::string(64, 'a')));
}

}  // namespace
