#include "cli/model_settings.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/network_input.h"
#include "network/errors.h"

namespace hisnet::cli {

ModelSettings read_model_settings(const std::string& vehicle_file,
                                  const std::vector<std::string>& set_options) {
  ModelSettings s;
  if (!vehicle_file.empty()) {
    std::ifstream in(vehicle_file);
    if (!in) throw Error("cannot read vehicle file '" + vehicle_file + "'");
    std::stringstream buf;
    buf << in.rdbuf();
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(buf.str());
    } catch (const nlohmann::json::parse_error& e) {
      // nlohmann reports a byte offset; turn it into line and column.
      const std::string text = buf.str();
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
      throw ParseError(vehicle_file, line, col, "invalid JSON");
    }
    s.vehicle = runtime::VehicleParameters::from_json(j, vehicle_file);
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
