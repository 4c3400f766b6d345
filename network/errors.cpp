#include "network/errors.h"

#include "network/printable_text.h"

namespace hisnet {

ParseError::ParseError(std::string source, int line, int column, const std::string& what)
    // The source (a path) and the message (which quotes the text) are both the user's bytes.
    : UserError(printable(source) + ":" + std::to_string(line) + ":" + std::to_string(column) +
                ": " + printable(what)),
      source_(std::move(source)),
      line_(line),
      column_(column) {}

}  // namespace hisnet
