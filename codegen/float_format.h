#pragma once

#include <string>

namespace hisnet::codegen {

/// Formats `value` as a C++ double literal that parses back to exactly the same bits: the
/// shortest round-trip decimal form (std::to_chars), with ".0" appended when that form has
/// neither a decimal point nor an exponent, so the literal is never an integer. Independent of
/// the global locale. Negative zero prints as "-0.0".
///
///     format_double(3.0)    == "3.0"
///     format_double(0.1)    == "0.1"
///     format_double(1e-9)   == "1e-09"
///     format_double(-2.5e300) == "-2.5e+300"
///
/// Throws std::invalid_argument for infinities and NaN, which have no literal form.
std::string format_double(double value);

}  // namespace hisnet::codegen
