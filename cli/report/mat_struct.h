#pragma once
/// \file
/// A MATLAB struct as a value: named fields in order, each a double matrix, a char row, a cell
/// array of char rows or a nested struct. MatFileWriter (mat_file.h) writes one as a struct
/// variable, or several with the same fields as a 1 x n struct array (`design --mat`'s
/// candidates: s.candidates(k).A in MATLAB, loadmat(...)["candidates"][0, k]["A"] in scipy).

#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace hisnet::cli::report {

class MatStruct {
 public:
  using Field = std::variant<Eigen::MatrixXd, std::string, std::vector<std::string>,
                             std::shared_ptr<const MatStruct>>;

  /// Each adds a field; the name must be a MATLAB identifier (MatFileWriter::valid_name) not
  /// used yet in this struct, else InternalError (the names are the writer's, not the user's).
  MatStruct& matrix(const std::string& name, Eigen::MatrixXd value);
  MatStruct& vector(const std::string& name, const std::vector<double>& value);
  MatStruct& scalar(const std::string& name, double value);
  MatStruct& text(const std::string& name, std::string value);
  MatStruct& texts(const std::string& name, std::vector<std::string> value);
  MatStruct& structure(const std::string& name, MatStruct value);

  const std::vector<std::pair<std::string, Field>>& fields() const { return fields_; }
  std::vector<std::string> field_names() const;

  /// A MATLAB identifier: a letter, then letters, digits or '_', at most 63 characters.
  static bool valid_name(const std::string& name);

  /// `text` made a MATLAB identifier: characters other than letters, digits and '_' become
  /// '_', a leading non-letter gets an 'x' before it, and it is cut to 63 characters (element
  /// names such as R@R_Au become R_R_Au).
  static std::string identifier(const std::string& text);
  /// identifier(text), made different from every name in `used` by a suffix _2, _3, ... (the
  /// base cut so that the whole stays within 63 characters); appended to `used`. Two names
  /// that differ only in characters identifier() replaces ("R.1", "R_1") stay two fields.
  static std::string unique_identifier(const std::string& text, std::vector<std::string>& used);

 private:
  MatStruct& add(const std::string& name, Field value);
  std::vector<std::pair<std::string, Field>> fields_;
};

}  // namespace hisnet::cli::report
