#pragma once
/// \file
/// MAT-files for MATLAB, GNU Octave and Python (`scipy.io.loadmat`), written with libmatio
/// (Debian libmatio-dev) in the level-5 format every one of them reads. A file is written
/// atomically like every result file (atomic_file.h): to a temporary file with an unpredictable
/// name in the target's folder, fsync'd, then renamed over the target on commit(); a writer
/// destroyed without commit() leaves the target as it was. A build without libmatio
/// (HISNET_WITH_MATIO=OFF) has the same class, whose constructor throws a UserError saying how
/// to get a build with it (mat_file_unavailable.cpp).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cli/report/mat_struct.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::cli::report {

/// Whether this build writes MAT-files.
bool mat_files_supported();

class MatFileWriter {
 public:
  /// Starts the file that will replace `target`. Throws UserError naming `option` and the
  /// path when its folder cannot take it (or MAT-files are not supported by this build).
  MatFileWriter(std::filesystem::path target, const std::string& option);
  ~MatFileWriter();
  MatFileWriter(const MatFileWriter&) = delete;
  MatFileWriter& operator=(const MatFileWriter&) = delete;

  /// A double matrix (an empty one is 0 x 0 ... as its shape says: rows x 0 or 0 x cols).
  void matrix(const std::string& name, const Eigen::MatrixXd& value);
  /// A column vector.
  void vector(const std::string& name, const std::vector<double>& value);
  /// A 1 x 1 double.
  void scalar(const std::string& name, double value);
  /// A char row vector.
  void text(const std::string& name, const std::string& value);
  /// A cell array (n x 1) of char row vectors, as MATLAB's ss() takes for StateName etc.
  void texts(const std::string& name, const std::vector<std::string>& value);
  /// A struct (1 x 1).
  void structure(const std::string& name, const MatStruct& value);
  /// A 1 x n struct array; every element must have the same field names in the same order
  /// (InternalError otherwise). An empty list is a 0 x 0 struct array without fields.
  void structures(const std::string& name, const std::vector<MatStruct>& elements);
  /// Closes the file and renames it over the target. Throws UserError naming the path.
  void commit();

  /// Variable names must be MATLAB identifiers (a letter, then letters, digits, '_'; at most
  /// 63 characters): the writer's callers pass fixed names, so a bad one is a bug.
  static bool valid_name(const std::string& name);

 private:
  struct File;
  std::unique_ptr<File> file_;
};

/// The state space as `ss` and `simulate` write it: A, B, C, D, D1 and state_names,
/// input_names, output_names (cell arrays), ready for MATLAB's ss(A, B, C, D).
inline void write_state_space(MatFileWriter& mat, const runtime::StateSpace& ss) {
  mat.matrix("A", ss.A);
  mat.matrix("B", ss.B);
  mat.matrix("C", ss.C);
  mat.matrix("D", ss.D);
  mat.matrix("D1", ss.D1);
  mat.texts("state_names", ss.state_names);
  mat.texts("input_names", ss.input_names);
  mat.texts("output_names", ss.output_names);
}

}  // namespace hisnet::cli::report
