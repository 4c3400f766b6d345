#pragma once
/// \file
/// One registry of GiNaC symbols per derivation. GiNaC tells symbols apart by serial number, not
/// by name, so every symbol of a derivation must come from the same table. Output order never
/// depends on creation order: printers and the code generator sort by name.

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace hisnet::symbolic {

class SymbolTable {
 public:
  SymbolTable();
  /// The Laplace variable s.
  const GiNaC::symbol& s() const { return s_; }
  /// The symbol with this name, created on first use. "s" is reserved.
  const GiNaC::symbol& get(const std::string& name);
  /// The symbol with this name; throws ValueError when it was never created.
  const GiNaC::symbol& at(const std::string& name) const;
  bool contains(const std::string& name) const { return symbols_.count(name) > 0; }
  /// Names of all symbols except s, sorted.
  std::vector<std::string> names() const;

 private:
  GiNaC::symbol s_;
  std::map<std::string, GiNaC::symbol> symbols_;
};

}  // namespace hisnet::symbolic
