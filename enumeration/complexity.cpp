#include "enumeration/complexity.h"

#include <cctype>
#include <charconv>
#include <limits>

#include "network/errors.h"

namespace hisnet {

int Complexity::count(ElementKind kind) const {
  switch (kind) {
    case ElementKind::Resistance:
      return R;
    case ElementKind::Inertance:
      return I;
    case ElementKind::Compliance:
      return C;
  }
  return 0;
}

std::string Complexity::to_string() const {
  std::string out;
  for (const auto& [letter, n] : {std::pair{'R', R}, std::pair{'I', I}, std::pair{'C', C}}) {
    if (n == 0) continue;
    if (!out.empty()) out += ',';
    out += letter;
    out += '=';
    out += std::to_string(n);
  }
  return out.empty() ? "R=0" : out;
}

namespace {

// A small cursor over the text; columns are 1-based.
class ComplexityParser {
 public:
  ComplexityParser(std::string_view text, const std::string& source)
      : text_(text), source_(source) {}

  Complexity parse() {
    Complexity c;
    bool seen[3] = {false, false, false};
    skip_space();
    if (at_end()) fail("empty element content; expected e.g. 'R=1,I=1,C=1'");
    for (;;) {
      skip_space();
      if (at_end()) fail("expected a kind letter (R, I or C) after ','");
      const size_t kind_at = pos_;
      const char letter = text_[pos_];
      if (letter != 'R' && letter != 'I' && letter != 'C') {
        fail("unknown element kind '" + std::string(1, letter) +
             "'; expected R (resistance), I (inertance) or C (compliance)");
      }
      ++pos_;
      const int index = letter == 'R' ? 0 : letter == 'I' ? 1 : 2;
      if (seen[index]) {
        pos_ = kind_at;
        fail("kind " + std::string(1, letter) + " is given twice");
      }
      seen[index] = true;
      skip_space();
      if (at_end() || text_[pos_] != '=') {
        fail("expected '=' after '" + std::string(1, letter) + "', as in '" +
             std::string(1, letter) + "=1'");
      }
      ++pos_;
      skip_space();
      const int n = count(letter);
      (index == 0 ? c.R : index == 1 ? c.I : c.C) = n;
      skip_space();
      if (at_end()) break;
      if (text_[pos_] != ',') {
        fail("unexpected '" + std::string(1, text_[pos_]) + "'; expected ',' between kinds");
      }
      ++pos_;
    }
    if (c.total() == 0) {
      throw ValueError(source_ +
                       ": every element count is zero; a network needs at least one "
                       "element, e.g. 'R=1'");
    }
    return c;
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  void skip_space() {
    while (!at_end() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(source_, 1, static_cast<int>(pos_) + 1, what);
  }

  // A non-negative decimal integer that ends at ',' or the end of the text.
  int count(char letter) {
    const size_t start = pos_;
    size_t end = pos_;
    while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) ||
                                  text_[end] == '.' || text_[end] == '-' || text_[end] == '+')) {
      ++end;
    }
    const std::string_view token = text_.substr(start, end - start);
    const std::string what = "count of " + std::string(1, letter) +
                             " must be a non-negative "
                             "integer; got '" +
                             std::string(token) + "'";
    if (token.empty()) fail("missing count after '" + std::string(1, letter) + "='");
    for (char ch : token) {
      if (!std::isdigit(static_cast<unsigned char>(ch))) fail(what);
    }
    int n = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), n);
    if (ec != std::errc() || ptr != token.data() + token.size() || n > kMaxElementCount) {
      fail("count of " + std::string(1, letter) + " is too large: '" + std::string(token) +
           "'; allowed range [0, " + std::to_string(kMaxElementCount) + "]");
    }
    pos_ = end;
    return n;
  }

  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
};

}  // namespace

Complexity parse_complexity(std::string_view text, const std::string& source) {
  return ComplexityParser(text, source).parse();
}

Complexity complexity_of(const SpNetwork& network) {
  const auto k = network.kind_counts();
  return Complexity{k[0], k[1], k[2]};
}

bool fits_within(const Complexity& inner, const Complexity& outer) {
  return inner.R <= outer.R && inner.I <= outer.I && inner.C <= outer.C;
}

}  // namespace hisnet
