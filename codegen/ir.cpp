#include "codegen/ir.h"

#include <bit>
#include <cmath>
#include <string>

#include "codegen/errors.h"

namespace hisnet::codegen {

int arity(Op op) noexcept {
  switch (op) {
    case Op::Input:
    case Op::Constant:
      return 0;
    case Op::Neg:
    case Op::Sqrt:
    case Op::Exp:
    case Op::Log:
      return 1;
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
      return 2;
  }
  return -1;  // unreachable for valid enum values
}

std::string_view op_name(Op op) noexcept {
  switch (op) {
    case Op::Input:
      return "input";
    case Op::Constant:
      return "constant";
    case Op::Add:
      return "add";
    case Op::Sub:
      return "sub";
    case Op::Mul:
      return "mul";
    case Op::Div:
      return "div";
    case Op::Neg:
      return "neg";
    case Op::Sqrt:
      return "sqrt";
    case Op::Exp:
      return "exp";
    case Op::Log:
      return "log";
  }
  return "invalid";
}

void validate(const Program& program) {
  auto fail = [](const std::string& what) { throw CodegenBug("codegen::validate(): " + what); };
  if (program.num_inputs < 0) fail("negative num_inputs");
  const int n = static_cast<int>(program.nodes.size());
  for (int i = 0; i < n; ++i) {
    const Node& node = program.nodes[i];
    const int expected = arity(node.op);
    if (expected < 0) fail("node " + std::to_string(i) + " has an invalid op");
    if (static_cast<int>(node.args.size()) != expected) {
      fail("node " + std::to_string(i) + " (" + std::string(op_name(node.op)) + ") has " +
           std::to_string(node.args.size()) + " operands, expected " + std::to_string(expected));
    }
    for (int a : node.args) {
      if (a < 0 || a >= i) {
        fail("node " + std::to_string(i) + " refers to node " + std::to_string(a) +
             ", which does not precede it");
      }
    }
    if (node.op == Op::Input && (node.input_index < 0 || node.input_index >= program.num_inputs)) {
      fail("node " + std::to_string(i) + " reads input " + std::to_string(node.input_index) +
           " of " + std::to_string(program.num_inputs));
    }
  }
  for (int o : program.outputs) {
    if (o < 0 || o >= n) fail("output refers to missing node " + std::to_string(o));
  }
}

std::vector<bool> reachable_nodes(const Program& program) {
  std::vector<bool> live(program.nodes.size(), false);
  for (int o : program.outputs) live[o] = true;
  for (int i = static_cast<int>(program.nodes.size()) - 1; i >= 0; --i) {
    if (!live[i]) continue;
    for (int a : program.nodes[i].args) live[a] = true;
  }
  return live;
}

ProgramStats stats(const Program& program) {
  ProgramStats result;
  const std::vector<bool> live = reachable_nodes(program);
  for (std::size_t i = 0; i < program.nodes.size(); ++i) {
    if (!live[i]) continue;
    const Op op = program.nodes[i].op;
    ++result.op_counts[op];
    if (op != Op::Input && op != Op::Constant) ++result.operations;
  }
  return result;
}

std::vector<double> evaluate(const Program& program, const std::vector<double>& inputs) {
  validate(program);
  if (static_cast<int>(inputs.size()) != program.num_inputs) {
    throw CodegenBug("codegen::evaluate(): " + std::to_string(inputs.size()) + " inputs for " +
                     std::to_string(program.num_inputs));
  }
  std::vector<double> v(program.nodes.size(), 0.0);
  for (std::size_t i = 0; i < program.nodes.size(); ++i) {
    const Node& n = program.nodes[i];
    auto arg = [&](int k) { return v[n.args[k]]; };
    switch (n.op) {
      case Op::Input:
        v[i] = inputs[n.input_index];
        break;
      case Op::Constant:
        v[i] = n.value;
        break;
      case Op::Add:
        v[i] = arg(0) + arg(1);
        break;
      case Op::Sub:
        v[i] = arg(0) - arg(1);
        break;
      case Op::Mul:
        v[i] = arg(0) * arg(1);
        break;
      case Op::Div:
        v[i] = arg(0) / arg(1);
        break;
      case Op::Neg:
        v[i] = -arg(0);
        break;
      case Op::Sqrt:
        v[i] = std::sqrt(arg(0));
        break;
      case Op::Exp:
        v[i] = std::exp(arg(0));
        break;
      case Op::Log:
        v[i] = std::log(arg(0));
        break;
    }
  }
  std::vector<double> out;
  out.reserve(program.outputs.size());
  for (int o : program.outputs) out.push_back(v[o]);
  return out;
}

ProgramBuilder::ProgramBuilder(int num_inputs) { program_.num_inputs = num_inputs; }

int ProgramBuilder::input(int index) {
  if (index < 0 || index >= program_.num_inputs) {
    throw CodegenBug("ProgramBuilder::input(): index " + std::to_string(index) + " out of range");
  }
  Node node;
  node.op = Op::Input;
  node.input_index = index;
  return intern(std::move(node));
}

int ProgramBuilder::constant(double value) {
  Node node;
  node.op = Op::Constant;
  node.value = value;
  return intern(std::move(node));
}

int ProgramBuilder::unary(Op op, int arg) {
  if (arity(op) != 1) {
    throw CodegenBug("ProgramBuilder::unary(): " + std::string(op_name(op)) + " is not unary");
  }
  Node node;
  node.op = op;
  node.args = {arg};
  return intern(std::move(node));
}

int ProgramBuilder::binary(Op op, int lhs, int rhs) {
  if (arity(op) != 2) {
    throw CodegenBug("ProgramBuilder::binary(): " + std::string(op_name(op)) + " is not binary");
  }
  Node node;
  node.op = op;
  node.args = {lhs, rhs};
  return intern(std::move(node));
}

void ProgramBuilder::add_output(int node) {
  if (node < 0 || node >= static_cast<int>(program_.nodes.size())) {
    throw CodegenBug("ProgramBuilder::add_output(): no node " + std::to_string(node));
  }
  program_.outputs.push_back(node);
}

int ProgramBuilder::intern(Node node) {
  for (int a : node.args) {
    if (a < 0 || a >= static_cast<int>(program_.nodes.size())) {
      throw CodegenBug("ProgramBuilder: operand " + std::to_string(a) + " does not exist");
    }
  }
  Key key{static_cast<int>(node.op), node.args, std::bit_cast<std::uint64_t>(node.value),
          node.input_index};
  auto [it, inserted] = index_.try_emplace(std::move(key), static_cast<int>(program_.nodes.size()));
  if (inserted) program_.nodes.push_back(std::move(node));
  return it->second;
}

}  // namespace hisnet::codegen
