#include "cli/network_input.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "cli/strict_numbers.h"
#include "network/errors.h"
#include "runtime/numerics/number_format.h"

namespace hisnet::cli {

bool names_netlist_file(const std::string& argument) {
  const bool looks_like_file = argument.find('/') != std::string::npos ||
                               (argument.size() > 4 && argument.ends_with(".net"));
  std::error_code ec;
  return std::filesystem::is_regular_file(argument, ec) || looks_like_file;
}

NetworkInput read_network_argument(const std::string& argument) {
  if (names_netlist_file(argument)) {
    return {Netlist::read_file(argument), std::nullopt, argument};
  }
  SpNetwork sp = parse_sp_network(argument, "<expression>");
  return {Netlist::from_sp_network(sp), sp, sp.to_string()};
}

namespace {
std::optional<double> to_double(std::string_view s) { return parse_decimal(s); }
}  // namespace

std::map<std::string, double> parse_assignments(const std::string& text,
                                                const std::string& option) {
  return parse_assignment_list({text}, option);
}

std::map<std::string, double> parse_assignment_list(const std::vector<std::string>& items,
                                                    const std::string& option) {
  std::map<std::string, double> out;
  for (const std::string& text : items) {
    size_t start = 0;
    while (start <= text.size()) {
      size_t end = text.find(',', start);
      if (end == std::string::npos) end = text.size();
      const std::string item = text.substr(start, end - start);
      start = end + 1;
      if (item.empty()) {
        if (end == text.size()) break;
        continue;
      }
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw ValueError(option + " expects NAME=VALUE, got '" + item + "'");
      }
      const std::string name = item.substr(0, eq);
      const std::string value = item.substr(eq + 1);
      const auto v = to_double(value);
      if (!v) {
        throw ValueError(option + " " + name + ": '" + value +
                         "' is not a number; a value must be finite and decimal, 0 or of magnitude "
                         "2.2e-308 to 1.8e308 (a double's normal range; e.g. 2.5e8)");
      }
      if (!out.emplace(name, *v).second) {
        throw ValueError(option + " " + name + ": given twice (" +
                         runtime::format_number(out.at(name)) + " and " + value +
                         "); give each name once");
      }
      if (end == text.size()) break;
    }
  }
  return out;
}

std::string format_complex(std::complex<double> z) {
  return runtime::format_number(z.real()) + (std::signbit(z.imag()) ? "-" : "+") +
         runtime::format_number(std::abs(z.imag())) + "j";
}

std::complex<double> parse_complex(const std::string& text) {
  const auto bad = [&]() {
    return ValueError("'" + text + "' is not a complex number; write e.g. 0+9.42j, 9.42j or 1.5");
  };
  if (text.empty()) throw bad();
  const char last = text.back();
  if (last != 'j' && last != 'i') {
    const auto v = to_double(text);
    if (!v || !std::isfinite(*v)) throw bad();
    return {*v, 0.0};
  }
  const std::string body = text.substr(0, text.size() - 1);
  // Split at the last sign that is not the leading one and not part of an exponent.
  size_t split = std::string::npos;
  for (size_t i = body.size(); i-- > 1;) {
    if ((body[i] == '+' || body[i] == '-') && body[i - 1] != 'e' && body[i - 1] != 'E') {
      split = i;
      break;
    }
  }
  double re = 0, im = 0;
  if (split == std::string::npos) {
    const std::string im_text = body.empty() || body == "+" ? "1" : body == "-" ? "-1" : body;
    const auto v = to_double(im_text);
    if (!v) throw bad();
    im = *v;
  } else {
    const auto r = to_double(body.substr(0, split));
    std::string im_text = body.substr(split);
    if (im_text == "+") im_text = "1";
    if (im_text == "-") im_text = "-1";
    const auto v = to_double(im_text);
    if (!r || !v) throw bad();
    re = *r;
    im = *v;
  }
  if (!std::isfinite(re) || !std::isfinite(im)) throw bad();
  return {re, im};
}

}  // namespace hisnet::cli
