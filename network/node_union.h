#pragma once
/// \file
/// Connected parts of a network's nodes: union-find with path compression, iterative so that a
/// chain of any length (a 100 000-element netlist) cannot overflow the stack, and near-linear in
/// the number of elements.

#include <string>
#include <unordered_map>

namespace hisnet {

class NodeUnion {
 public:
  /// The representative node of `node`'s part (the node itself when first seen).
  const std::string& find(const std::string& node);
  /// Joins the parts of `a` and `b`.
  void join(const std::string& a, const std::string& b);
  /// True when `a` and `b` are in one part.
  bool joined(const std::string& a, const std::string& b) { return find(a) == find(b); }

 private:
  std::unordered_map<std::string, std::string> parent_;
};

}  // namespace hisnet
