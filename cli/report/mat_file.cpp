#include "cli/report/mat_file.h"

#include <fcntl.h>
#include <matio.h>
#include <unistd.h>

#include <cctype>
#include <system_error>

#include "cli/report/atomic_file.h"
#include "network/errors.h"
#include "support/safe_file.h"

namespace hisnet::cli::report {

namespace {

// matio takes the data pointers as void* even when it only reads them.
void* data_of(const double* p) { return const_cast<double*>(p); }

}  // namespace

bool mat_files_supported() { return true; }

bool MatFileWriter::valid_name(const std::string& name) {
  if (name.empty() || name.size() > 63 || !std::isalpha(static_cast<unsigned char>(name[0])))
    return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

struct MatFileWriter::File {
  std::filesystem::path target, temp;
  mat_t* mat = nullptr;
  std::string option;

  [[noreturn]] void fail(const std::string& why) const {
    throw UserError(option + " " + target.string() + ": " + why);
  }
  void write(matvar_t* var, const std::string& name) {
    if (var == nullptr) fail("libmatio could not create the variable '" + name + "'");
    const int rc = Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
    Mat_VarFree(var);
    if (rc != 0) fail("libmatio could not write the variable '" + name + "'");
  }
};

MatFileWriter::MatFileWriter(std::filesystem::path target, const std::string& option)
    : file_(std::make_unique<File>()) {
  file_->target = std::move(target);
  file_->option = option;
  std::filesystem::path dir = file_->target.parent_path();
  if (dir.empty()) dir = ".";
  std::string error;
  const support::TempFile t =
      support::create_temp_file(dir, file_->target.filename().string(), 0644, error);
  if (t.fd < 0) file_->fail(error);
  ::close(t.fd);  // matio opens it by name; the name is unpredictable and the file ours
  file_->temp = t.path;
  file_->mat = Mat_CreateVer(file_->temp.c_str(), "hisnet (MATLAB 5.0 MAT-file)", MAT_FT_MAT5);
  if (file_->mat == nullptr) {
    std::filesystem::remove(file_->temp);
    file_->fail("libmatio could not create the file");
  }
}

MatFileWriter::~MatFileWriter() {
  if (!file_) return;
  if (file_->mat != nullptr) Mat_Close(file_->mat);
  if (!file_->temp.empty()) {
    std::error_code ec;
    std::filesystem::remove(file_->temp, ec);
  }
}

void MatFileWriter::matrix(const std::string& name, const Eigen::MatrixXd& value) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  // MATLAB's layout is column-major, as Eigen's default.
  std::size_t dims[2] = {static_cast<std::size_t>(value.rows()),
                         static_cast<std::size_t>(value.cols())};
  file_->write(
      Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data_of(value.data()), 0),
      name);
}

void MatFileWriter::vector(const std::string& name, const std::vector<double>& value) {
  matrix(name,
         Eigen::Map<const Eigen::VectorXd>(value.data(), static_cast<Eigen::Index>(value.size())));
}

void MatFileWriter::scalar(const std::string& name, double value) {
  matrix(name, Eigen::MatrixXd::Constant(1, 1, value));
}

void MatFileWriter::text(const std::string& name, const std::string& value) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  std::size_t dims[2] = {1, value.size()};
  file_->write(Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                             const_cast<char*>(value.data()), 0),
               name);
}

void MatFileWriter::texts(const std::string& name, const std::vector<std::string>& value) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  std::size_t dims[2] = {value.size(), 1};
  matvar_t* cell = Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  if (cell == nullptr) file_->fail("libmatio could not create the cell array '" + name + "'");
  for (std::size_t i = 0; i < value.size(); ++i) {
    std::size_t d[2] = {1, value[i].size()};
    // MAT_F_DONT_COPY_DATA is not set: the cell owns a copy, freed with it.
    matvar_t* s = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, d,
                                const_cast<char*>(value[i].data()), 0);
    if (s == nullptr || Mat_VarSetCell(cell, static_cast<int>(i), s) != nullptr) {
      Mat_VarFree(cell);
      file_->fail("libmatio could not fill the cell array '" + name + "'");
    }
  }
  file_->write(cell, name);
}

void MatFileWriter::commit() {
  if (Mat_Close(file_->mat) != 0) {
    file_->mat = nullptr;
    file_->fail("libmatio could not finish the file");
  }
  file_->mat = nullptr;
  const int fd = ::open(file_->temp.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced) file_->fail("cannot fsync the written file");
  replace_file(file_->temp, file_->target);  // throws UserError naming the path
  file_->temp.clear();
}

}  // namespace hisnet::cli::report
