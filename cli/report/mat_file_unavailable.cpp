// MAT-files in a build without libmatio (HISNET_WITH_MATIO=OFF): every writer says how to get
// a build that has them.
#include "cli/report/mat_file.h"

#include "network/errors.h"

namespace hisnet::cli::report {

bool mat_files_supported() { return false; }

bool MatFileWriter::valid_name(const std::string& name) { return MatStruct::valid_name(name); }

struct MatFileWriter::File {};

MatFileWriter::MatFileWriter(std::filesystem::path target, const std::string& option) {
  throw UserError(option + " " + target.string() +
                  ": this hisnet was built without MAT-file support; install libmatio-dev "
                  "(scripts/install-deps.sh does) and rebuild (HISNET_WITH_MATIO=ON)");
}

MatFileWriter::~MatFileWriter() = default;
void MatFileWriter::matrix(const std::string&, const Eigen::MatrixXd&) {}
void MatFileWriter::vector(const std::string&, const std::vector<double>&) {}
void MatFileWriter::scalar(const std::string&, double) {}
void MatFileWriter::text(const std::string&, const std::string&) {}
void MatFileWriter::texts(const std::string&, const std::vector<std::string>&) {}
void MatFileWriter::structure(const std::string&, const MatStruct&) {}
void MatFileWriter::structures(const std::string&, const std::vector<MatStruct>&) {}
void MatFileWriter::commit() {}

}  // namespace hisnet::cli::report
