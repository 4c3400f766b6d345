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

/// Natural order of names: "R2" < "R10", ties broken by plain comparison.
bool natural_less(std::string_view a, std::string_view b);

}  // namespace hisnet
