#include "cli/report/mat_struct.h"

#include <cctype>

#include "network/errors.h"

namespace hisnet::cli::report {

MatStruct& MatStruct::add(const std::string& name, Field value) {
  if (!valid_name(name)) {
    throw InternalError("MAT-file struct field name '" + name + "'");
  }
  for (const auto& [n, v] : fields_) {
    if (n == name) throw InternalError("MAT-file struct field '" + name + "' given twice");
  }
  fields_.emplace_back(name, std::move(value));
  return *this;
}

MatStruct& MatStruct::matrix(const std::string& name, Eigen::MatrixXd value) {
  return add(name, std::move(value));
}

MatStruct& MatStruct::vector(const std::string& name, const std::vector<double>& value) {
  return add(name, Eigen::MatrixXd(Eigen::Map<const Eigen::VectorXd>(
                       value.data(), static_cast<Eigen::Index>(value.size()))));
}

MatStruct& MatStruct::scalar(const std::string& name, double value) {
  return add(name, Eigen::MatrixXd::Constant(1, 1, value));
}

MatStruct& MatStruct::text(const std::string& name, std::string value) {
  return add(name, std::move(value));
}

MatStruct& MatStruct::texts(const std::string& name, std::vector<std::string> value) {
  return add(name, std::move(value));
}

MatStruct& MatStruct::structure(const std::string& name, MatStruct value) {
  return add(name, std::make_shared<const MatStruct>(std::move(value)));
}

std::vector<std::string> MatStruct::field_names() const {
  std::vector<std::string> names;
  names.reserve(fields_.size());
  for (const auto& [n, v] : fields_) names.push_back(n);
  return names;
}

bool MatStruct::valid_name(const std::string& name) {
  if (name.empty() || name.size() > 63 || std::isalpha(static_cast<unsigned char>(name[0])) == 0)
    return false;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

std::string MatStruct::identifier(const std::string& text) {
  std::string id;
  for (const char c : text) {
    id += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' ? c : '_';
  }
  if (id.empty() || std::isalpha(static_cast<unsigned char>(id[0])) == 0) id = "x" + id;
  if (id.size() > 63) id.resize(63);
  return id;
}

}  // namespace hisnet::cli::report

namespace hisnet::cli::report {

std::string MatStruct::unique_identifier(const std::string& text, std::vector<std::string>& used) {
  const std::string base = identifier(text);
  const auto taken = [&](const std::string& name) {
    for (const auto& u : used) {
      if (u == name) return true;
    }
    return false;
  };
  std::string name = base;
  for (int k = 2; taken(name); ++k) {
    const std::string suffix = "_" + std::to_string(k);
    name = base.substr(0, 63 - suffix.size()) + suffix;
  }
  used.push_back(name);
  return name;
}

}  // namespace hisnet::cli::report
