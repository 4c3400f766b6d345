#include "network/element.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "network/errors.h"

namespace hisnet {

bool is_valid_element_name(std::string_view name) {
  if (name.empty()) return false;
  if (name[0] != 'R' && name[0] != 'I' && name[0] != 'C') return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

ElementKind kind_of_element_name(std::string_view name) {
  if (name.empty()) throw ValueError("empty element name; expected R..., I... or C...");
  switch (name[0]) {
    case 'R':
      return ElementKind::Resistance;
    case 'I':
      return ElementKind::Inertance;
    case 'C':
      return ElementKind::Compliance;
    default:
      throw ValueError("unknown element kind '" + std::string(1, name[0]) + "' in name '" +
                       std::string(name) +
                       "'; an element name starts with R (resistance), I (inertance) or C "
                       "(compliance)");
  }
}

char kind_letter(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return 'R';
    case ElementKind::Inertance:
      return 'I';
    case ElementKind::Compliance:
      return 'C';
  }
  return '?';
}

const char* kind_unit(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return "Pa s/m^3";
    case ElementKind::Inertance:
      return "kg/m^4";
    case ElementKind::Compliance:
      return "m^3/Pa";
  }
  return "?";
}

const char* kind_name(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return "resistance";
    case ElementKind::Inertance:
      return "inertance";
    case ElementKind::Compliance:
      return "compliance";
  }
  return "?";
}

int kind_rank(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return 0;
    case ElementKind::Inertance:
      return 1;
    case ElementKind::Compliance:
      return 2;
  }
  return 3;
}

ValueRange coupled_value_range(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return {1e1, 1e15};
    case ElementKind::Inertance:
      return {1e-1, 1e14};
    case ElementKind::Compliance:
      return {1e-17, 1e-3};
  }
  return {0, 0};
}

void check_coupled_value(const std::string& element, ElementKind kind, double value) {
  const ValueRange r = coupled_value_range(kind);
  if (std::isfinite(value) && value >= r.lo && value <= r.hi) return;
  std::ostringstream os;
  os << value << " is out of range [" << r.lo << ", " << r.hi << "] (" << kind_unit(kind)
     << ") for a " << kind_name(kind)
     << " coupled to the vehicle; beyond it the element acts as a short or an open (docs/MODEL.md "
        "\u00a74.1)";
  throw ValueError(element, os.str());
}

bool natural_less(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i]));
    const bool db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      // Compare the digit runs as numbers (strip leading zeros, then length, then text).
      std::string_view ra = a.substr(i, ie - i), rb = b.substr(j, je - j);
      while (ra.size() > 1 && ra[0] == '0') ra.remove_prefix(1);
      while (rb.size() > 1 && rb[0] == '0') rb.remove_prefix(1);
      if (ra.size() != rb.size()) return ra.size() < rb.size();
      if (ra != rb) return ra < rb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;
}

}  // namespace hisnet
