#pragma once
/// \file
/// Hydraulic element kinds and their laws in the impedance convention Z = Δp/Q
/// (docs/MODEL.md §4):  resistance R: Z = R [Pa·s/m³];  inertance I: Z = I·s [kg/m⁴];
/// compliance C: Z = 1/(C·s) [m³/Pa].

#include <string>
#include <string_view>

namespace hisnet {

enum class ElementKind { Resistance, Inertance, Compliance };

/// The kind named by the first letter of an element name: R, I or C (`R1`, `Ra`, `C_acc`).
/// Throws ValueError for any other first letter or an ill-formed name.
ElementKind kind_of_element_name(std::string_view name);

/// True when `name` is a valid element name: a letter R, I or C followed by letters, digits or '_'.
bool is_valid_element_name(std::string_view name);

/// "R", "I" or "C".
char kind_letter(ElementKind kind);

/// SI unit of an element value of this kind, e.g. "Pa s/m^3".
const char* kind_unit(ElementKind kind);

/// Human-readable name: "resistance", "inertance", "compliance".
const char* kind_name(ElementKind kind);

/// Rank used by the canonical order: R < I < C.
int kind_rank(ElementKind kind);

/// The values an element may take when it is coupled to the vehicle (hisnet tf, ss, simulate,
/// realise, design): R in [10, 1e15] Pa s/m^3, I in [0.1, 1e14] kg/m^4, C in [1e-17, 1e-3]
/// m^3/Pa: four decades beyond each side of the design study's default ranges (docs/MODEL.md
/// §4.1 says where they come from). Outside them an element is numerically a short or an open
/// (its time constants with the vehicle leave what a 2 ms step and a 1000 s window resolve),
/// which hisnet models as a limit, not a value.
struct ValueRange {
  double lo, hi;
};
ValueRange coupled_value_range(ElementKind kind);

/// Throws ValueError "<element> = <value> is out of range [lo, hi] (<unit>) for an element
/// coupled to the vehicle ..." unless value is in coupled_value_range(kind).
void check_coupled_value(const std::string& element, ElementKind kind, double value);

/// Natural order of names: "R2" < "R10", ties broken by plain comparison.
bool natural_less(std::string_view a, std::string_view b);

}  // namespace hisnet
