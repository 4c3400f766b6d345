#include "symbolic/symbol_table.h"

#include "network/errors.h"

namespace hisnet::symbolic {

SymbolTable::SymbolTable() : s_("s") {}

const GiNaC::symbol& SymbolTable::get(const std::string& name) {
  if (name == "s") throw ValueError("'s' is the Laplace variable and cannot name a parameter");
  auto it = symbols_.find(name);
  if (it == symbols_.end()) it = symbols_.emplace(name, GiNaC::symbol(name)).first;
  return it->second;
}

const GiNaC::symbol& SymbolTable::at(const std::string& name) const {
  if (name == "s") return s_;
  auto it = symbols_.find(name);
  if (it == symbols_.end()) throw ValueError("unknown symbol '" + name + "'");
  return it->second;
}

std::vector<std::string> SymbolTable::names() const {
  std::vector<std::string> out;
  for (const auto& [name, sym] : symbols_) out.push_back(name);
  return out;
}

}  // namespace hisnet::symbolic
