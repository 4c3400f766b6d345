#pragma once

#include <cstdint>
#include <map>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace hisnet::codegen {

/// The closed set of operations of the straight-line program IR. Printers switch over it
/// exhaustively (no default), so adding an op makes every printer fail to compile under -Wswitch
/// until it handles the new op.
enum class Op {
  Input,     ///< in[input_index]
  Constant,  ///< the double `value`
  Add,       ///< args[0] + args[1]
  Sub,       ///< args[0] - args[1]
  Mul,       ///< args[0] * args[1]
  Div,       ///< args[0] / args[1]
  Neg,       ///< -args[0]
  Sqrt,      ///< std::sqrt(args[0])
  Exp,       ///< std::exp(args[0])
  Log,       ///< std::log(args[0])
};

/// Number of operands an op takes (0, 1 or 2).
int arity(Op op) noexcept;

/// Stable lower-case name of an op ("add", "sqrt", ...), used in messages and statistics.
std::string_view op_name(Op op) noexcept;

/// One instruction. `args` index earlier nodes of the same Program; `value` is meaningful only
/// for Constant and `input_index` only for Input (both are zero otherwise).
struct Node {
  Op op = Op::Constant;
  std::vector<int> args;
  double value = 0.0;
  int input_index = 0;

  friend bool operator==(const Node&, const Node&) = default;
};

/// A straight-line program: nodes in topological order (every argument precedes its user),
/// `outputs[k]` is the node written to out[k], inputs are read from in[0 .. num_inputs).
struct Program {
  std::vector<Node> nodes;
  std::vector<int> outputs;
  int num_inputs = 0;

  friend bool operator==(const Program&, const Program&) = default;
};

/// Throws CodegenBug unless `program` is well formed: arities match, arguments refer to earlier
/// nodes, input indices lie in [0, num_inputs), outputs refer to existing nodes.
void validate(const Program& program);

/// Evaluates the program directly (an interpreter, for tests and reference values): returns the
/// outputs for `inputs` (which must have num_inputs entries). Uses the same double operations
/// as the printed C++, so results agree bit for bit with a compiled evaluator built without
/// -ffast-math or FMA contraction.
std::vector<double> evaluate(const Program& program, const std::vector<double>& inputs);

/// Number of reachable nodes per op, for reports and tests.
struct ProgramStats {
  std::map<Op, int> op_counts;  // keyed by enum value, so iteration order is fixed
  int operations = 0;           ///< reachable nodes that are neither Input nor Constant
};
ProgramStats stats(const Program& program);

/// For every node, whether it is reachable from an output.
std::vector<bool> reachable_nodes(const Program& program);

/// Builds a Program with hash-consing: asking twice for the same (op, operands) returns the same
/// node, so shared subexpressions are computed once. No algebra is applied, not even
/// commutativity (a+b and b+a are different nodes): the program computes exactly the operations
/// requested, in the requested operand order. Canonical operand order is the job of lower().
class ProgramBuilder {
 public:
  explicit ProgramBuilder(int num_inputs);

  int input(int index);
  /// Constants are keyed by bit pattern: 0.0 and -0.0 are different nodes.
  int constant(double value);
  int unary(Op op, int arg);
  int binary(Op op, int lhs, int rhs);
  void add_output(int node);

  const Program& program() const noexcept { return program_; }
  /// Moves the program out; the builder must not be used afterwards.
  Program take() && { return std::move(program_); }

 private:
  int intern(Node node);

  // Content key of a node: (op, args, value bits, input index). A std::map keyed by content, used
  // only for lookups: iteration order never reaches the output.
  using Key = std::tuple<int, std::vector<int>, std::uint64_t, int>;
  std::map<Key, int> index_;
  Program program_;
};

}  // namespace hisnet::codegen
