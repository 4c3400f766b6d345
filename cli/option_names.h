#pragma once
/// \file
/// Which command-line option gives each option field. The core validates its options structs
/// and reports a bad value under the field's name ("bump.height = 0.7 is out of range ...",
/// hisnet::ValueError::name()); a request records, where each flag is bound to its field, the
/// option the user typed, and re-throws the error under it ("--bump-height: 0.7 is out of
/// range ..."). There is no table of messages to keep in step with the core: a flag names its
/// field when it is defined (add_field_option).

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <string>

namespace hisnet::cli {

class OptionNames {
 public:
  /// `option` (e.g. "--bump-height") gives the value the core calls `field` ("bump.height").
  void add(const std::string& field, const std::string& option);
  /// The option of a field, or empty when no option gives it.
  std::string option_for(const std::string& field) const;
  /// Runs `check`; a hisnet::ValueError naming a field that an option gives is re-thrown under
  /// the option's name (ValueError::named), any other error as it is. `prefix` is put before
  /// the error's name to find its field (two structs with a field of the same name, e.g. the
  /// study's and the physical stage's "budget": fields "budget" and "physical.budget").
  void check(const std::function<void()>& check, const std::string& prefix = "") const;

 private:
  std::map<std::string, std::string> option_of_;
};

/// cmd->add_option(option, value, help) with its default shown, and names.add(field, option).
template <class T>
CLI::Option* add_field_option(CLI::App* cmd, OptionNames& names, const std::string& option,
                              const std::string& field, T& value, const std::string& help) {
  names.add(field, option);
  return cmd->add_option(option, value, help)->capture_default_str();
}

}  // namespace hisnet::cli
