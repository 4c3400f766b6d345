#include "cli/model_settings.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/network_input.h"
#include "network/errors.h"

namespace hisnet::cli {

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + what + " file '" + path + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into line and column.
    const size_t at = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, col = 1;
    for (size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw ParseError(path, line, col, "invalid JSON");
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
  for (const auto& item : set_options) {
    for (const auto& [name, value] : parse_assignments(item)) {
      if (std::find(names.begin(), names.end(), name) != names.end()) {
        s.vehicle.set(name, value);
      } else {
        s.element_values[name] = value;
      }
    }
  }
  s.vehicle.validate();
  return s;
}

}  // namespace hisnet::cli
