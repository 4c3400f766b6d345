#include "cli/model_settings.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>
#include <vector>

#include "cli/network_input.h"
#include "network/element.h"
#include "network/errors.h"
#include "network/text_file.h"

namespace hisnet::cli {

namespace {

// "line L, column C" of a byte offset.
std::pair<int, int> line_and_column(const std::string& text, size_t at) {
  at = std::min(at, text.size());
  int line = 1, col = 1;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// Rejects a key given twice in one object (nlohmann keeps the last one silently).
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& path) : path_(path) {}
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) keys_.emplace_back();
    if (event == E::object_end && !keys_.empty()) keys_.pop_back();
    if (event == E::key && !keys_.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!keys_.back().insert(key).second) {
        throw UserError(path_ + ": key '" + key + "' is given twice in one object; give it once");
      }
    }
    return true;
  }

 private:
  std::string path_;
  std::vector<std::set<std::string>> keys_;
};

}  // namespace

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  const std::string text = read_text_file(path, what);
  try {
    return nlohmann::json::parse(text, DuplicateKeyCheck(path));
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into line and column.
    const auto [line, col] = line_and_column(text, e.byte == 0 ? 0 : e.byte - 1);
    throw ParseError(path, line, col, "invalid JSON");
  } catch (const nlohmann::json::exception& e) {
    // out_of_range (a number such as 1e400 that no double holds) and the like.
    std::string detail = e.what();
    if (const auto close = detail.find("] "); close != std::string::npos) {
      detail = detail.substr(close + 2);
    }
    throw UserError(path + ": invalid " + what + " JSON: " + detail +
                    " (numbers must be finite doubles, |x| < 1.8e308)");
  }
}

ModelSettings read_model_settings(const std::string& vehicle_file,
                                  const std::vector<std::string>& set_options) {
  ModelSettings s;
  if (!vehicle_file.empty()) {
    s.vehicle = runtime::VehicleParameters::from_json(read_json_file(vehicle_file, "vehicle"),
                                                      vehicle_file);
  }
  const auto names = runtime::VehicleParameters::names();
  for (const auto& [name, value] : parse_assignment_list(set_options, "--set")) {
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      s.vehicle.set(name, value);
    } else {
      // An element coupled to the vehicle: a physically meaningful magnitude (its kind is its
      // first letter; an unknown name is reported by the model's bind()).
      if (is_valid_element_name(name)) {
        try {
          check_coupled_value(name, kind_of_element_name(name), value);
        } catch (const ValueError& e) {
          throw e.named("--set " + name);
        }
      }
      s.element_values[name] = value;
    }
  }
  s.vehicle.validate();
  return s;
}

}  // namespace hisnet::cli
