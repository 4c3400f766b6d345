#pragma once
/// \file
/// User text quoted back in messages, made safe to print: a netlist line or a command-line
/// token can hold control characters (a newline ends the message line and starts a forged one;
/// an escape sequence drives the terminal) or bytes that are not UTF-8 (a byte cut from a
/// multi-byte character). Both are shown as C-style escapes; valid UTF-8 is kept as it is.

#include <string>
#include <string_view>

namespace hisnet {

/// `text` with every control character written as \n, \r, \t or \xNN, every byte that does not
/// belong to a well-formed UTF-8 sequence as \xNN, and a backslash kept as it is. When
/// keep_newlines is set, '\n' is kept (for messages that are multi-line by design).
std::string printable(std::string_view text, bool keep_newlines = false);

/// The whole UTF-8 character starting at text[pos] (1-4 bytes), or the single byte when it does
/// not start a well-formed sequence; for "unexpected 'X'" messages that must not split a
/// character.
std::string_view character_at(std::string_view text, std::size_t pos);

}  // namespace hisnet
