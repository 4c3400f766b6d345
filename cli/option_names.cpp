#include "cli/option_names.h"

#include "network/errors.h"

namespace hisnet::cli {

void OptionNames::add(const std::string& field, const std::string& option) {
  option_of_[field] = option;
}

std::string OptionNames::option_for(const std::string& field) const {
  const auto it = option_of_.find(field);
  return it == option_of_.end() ? std::string() : it->second;
}

void OptionNames::check(const std::function<void()>& check, const std::string& prefix) const {
  try {
    check();
  } catch (const ValueError& e) {
    const std::string option = option_for(prefix + e.name());
    if (e.name().empty() || option.empty()) throw;
    throw e.named(option);
  }
}

}  // namespace hisnet::cli
