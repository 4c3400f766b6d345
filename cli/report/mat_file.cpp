#include "cli/report/mat_file.h"

#include <fcntl.h>
#include <matio.h>
#include <unistd.h>

#include <cctype>
#include <system_error>
#include <variant>

#include "cli/report/atomic_file.h"
#include "network/errors.h"
#include "support/safe_file.h"

namespace hisnet::cli::report {

namespace {

// matio takes the data pointers as void* even when it only reads them.
void* data_of(const double* p) { return const_cast<double*>(p); }

// Each make_* returns a new variable (nullptr when libmatio fails) that owns a copy of its
// data (MAT_F_DONT_COPY_DATA is never set); `name` is nullptr for a cell or struct member.
matvar_t* make_matrix(const char* name, const Eigen::MatrixXd& value) {
  // MATLAB's layout is column-major, as Eigen's default.
  std::size_t dims[2] = {static_cast<std::size_t>(value.rows()),
                         static_cast<std::size_t>(value.cols())};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data_of(value.data()), 0);
}

matvar_t* make_text(const char* name, const std::string& value) {
  std::size_t dims[2] = {1, value.size()};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(value.data()), 0);
}

matvar_t* make_texts(const char* name, const std::vector<std::string>& value) {
  std::size_t dims[2] = {value.size(), 1};
  matvar_t* cell = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  if (cell == nullptr) return nullptr;
  // Mat_VarSetCell returns the cell's previous element (none here), and NULL on failure too:
  // the preconditions are checked instead (an allocated cell, an index in range).
  if (!value.empty() && cell->data == nullptr) {
    Mat_VarFree(cell);
    return nullptr;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    matvar_t* s = make_text(nullptr, value[i]);
    if (s == nullptr) {
      Mat_VarFree(cell);
      return nullptr;
    }
    Mat_VarSetCell(cell, static_cast<int>(i), s);  // the cell owns s now
  }
  return cell;
}

matvar_t* make_structs(const char* name, const std::vector<const MatStruct*>& elements);

matvar_t* make_field(const MatStruct::Field& field) {
  if (const auto* m = std::get_if<Eigen::MatrixXd>(&field)) return make_matrix(nullptr, *m);
  if (const auto* t = std::get_if<std::string>(&field)) return make_text(nullptr, *t);
  if (const auto* c = std::get_if<std::vector<std::string>>(&field)) return make_texts(nullptr, *c);
  return make_structs(nullptr, {std::get<std::shared_ptr<const MatStruct>>(field).get()});
}

matvar_t* make_structs(const char* name, const std::vector<const MatStruct*>& elements) {
  const std::vector<std::string> names =
      elements.empty() ? std::vector<std::string>{} : elements.front()->field_names();
  for (const MatStruct* e : elements) {
    if (e->field_names() != names) {
      throw InternalError(std::string("MAT-file struct array '") + (name ? name : "") +
                          "': its elements have different fields");
    }
  }
  std::vector<const char*> field_names;
  for (const auto& n : names) field_names.push_back(n.c_str());
  field_names.push_back(nullptr);  // the list's end
  const std::size_t dims[2] = {elements.empty() ? 0u : 1u, elements.size()};
  matvar_t* var = Mat_VarCreateStruct2(name, 2, dims, field_names.data());
  if (var == nullptr) return nullptr;
  // As for cells: the field setter's return value is the previous field (none here).
  if (!elements.empty() && !names.empty() && var->data == nullptr) {
    Mat_VarFree(var);
    return nullptr;
  }
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto& fields = elements[i]->fields();
    for (std::size_t k = 0; k < fields.size(); ++k) {
      matvar_t* f = make_field(fields[k].second);
      if (f == nullptr) {
        Mat_VarFree(var);
        return nullptr;
      }
      Mat_VarSetStructFieldByIndex(var, k, i, f);  // the struct owns f now
    }
  }
  return var;
}

}  // namespace

bool mat_files_supported() { return true; }

bool MatFileWriter::valid_name(const std::string& name) { return MatStruct::valid_name(name); }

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
  // Checked now, not at the rename after a long run.
  std::error_code ec;
  if (file_->target.filename().empty() || std::filesystem::is_directory(file_->target, ec)) {
    file_->fail("is a directory; name the file, e.g. " + (file_->target / "study.mat").string());
  }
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
  file_->write(make_matrix(name.c_str(), value), name);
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
  file_->write(make_text(name.c_str(), value), name);
}

void MatFileWriter::texts(const std::string& name, const std::vector<std::string>& value) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  file_->write(make_texts(name.c_str(), value), name);
}

void MatFileWriter::structure(const std::string& name, const MatStruct& value) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  file_->write(make_structs(name.c_str(), {&value}), name);
}

void MatFileWriter::structures(const std::string& name, const std::vector<MatStruct>& elements) {
  if (!valid_name(name)) throw InternalError("MAT-file variable name '" + name + "'");
  std::vector<const MatStruct*> pointers;
  for (const auto& e : elements) pointers.push_back(&e);
  file_->write(make_structs(name.c_str(), pointers), name);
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
