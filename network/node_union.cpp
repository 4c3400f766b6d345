#include "network/node_union.h"

namespace hisnet {

const std::string& NodeUnion::find(const std::string& node) {
  auto it = parent_.find(node);
  if (it == parent_.end()) it = parent_.emplace(node, node).first;
  // Walk to the root, then point every node on the way straight at it.
  std::string root = it->first;
  while (parent_.at(root) != root) root = parent_.at(root);
  std::string x = node;
  while (x != root) {
    std::string& up = parent_.at(x);
    std::string next = up;
    up = root;
    x = std::move(next);
  }
  return parent_.find(root)->first;
}

void NodeUnion::join(const std::string& a, const std::string& b) {
  const std::string ra = find(a);
  const std::string& rb = find(b);
  if (ra != rb) parent_.at(ra) = rb;
}

}  // namespace hisnet
