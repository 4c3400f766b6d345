#include "codegen/cpp_printer.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>

#include "codegen/errors.h"
#include "codegen/float_format.h"

namespace hisnet::codegen {
namespace {

constexpr int kSumPrecedence = 1;
constexpr int kProductPrecedence = 2;
constexpr int kUnaryPrecedence = 3;
constexpr int kAtomPrecedence = 4;

std::string wrap_if(bool parenthesise, const std::string& text) {
  return parenthesise ? "(" + text + ")" : text;
}

// Left operands of left-associative operators need parentheses only for lower precedence;
// right operands also for equal precedence, since a - (b - c) != a - b - c.
PrintedExpression binary(const std::vector<PrintedExpression>& operands, const char* op,
                         int precedence) {
  const PrintedExpression& lhs = operands[0];
  const PrintedExpression& rhs = operands[1];
  return {wrap_if(lhs.precedence < precedence, lhs.text) + " " + op + " " +
              wrap_if(rhs.precedence <= precedence, rhs.text),
          precedence};
}

PrintedExpression call(const char* function, const std::vector<PrintedExpression>& operands) {
  return {std::string(function) + "(" + operands[0].text + ")", kAtomPrecedence};
}

bool is_atom(Op op) { return op == Op::Input || op == Op::Constant; }

}  // namespace

PrintedExpression print_operation(const Node& node, const std::vector<PrintedExpression>& operands,
                                  const PrintOptions& options) {
  if (static_cast<int>(operands.size()) != arity(node.op)) {
    throw CodegenBug("codegen::print_operation(): " + std::string(op_name(node.op)) + " got " +
                     std::to_string(operands.size()) + " operands");
  }
  switch (node.op) {
    case Op::Input:
      return {options.input_array + "[" + std::to_string(node.input_index) + "]", kAtomPrecedence};
    case Op::Constant: {
      std::string text = format_double(node.value);
      const int precedence = text.front() == '-' ? kUnaryPrecedence : kAtomPrecedence;
      return {std::move(text), precedence};
    }
    case Op::Add:
      return binary(operands, "+", kSumPrecedence);
    case Op::Sub:
      return binary(operands, "-", kSumPrecedence);
    case Op::Mul:
      return binary(operands, "*", kProductPrecedence);
    case Op::Div:
      return binary(operands, "/", kProductPrecedence);
    case Op::Neg:
      // Operands that are themselves negations get parentheses: never "--x" or "- -x".
      return {"-" + wrap_if(operands[0].precedence <= kUnaryPrecedence, operands[0].text),
              kUnaryPrecedence};
    case Op::Sqrt:
      return call("std::sqrt", operands);
    case Op::Exp:
      return call("std::exp", operands);
    case Op::Log:
      return call("std::log", operands);
  }
  throw CodegenBug("codegen::print_operation(): invalid op");
}

std::string PrintedStatements::text() const {
  std::string all;
  for (const PrintedPart& part : parts) all += part.text;
  return all;
}

bool PrintedStatements::reads_inputs() const {
  for (const PrintedPart& part : parts) {
    if (part.reads_inputs) return true;
  }
  return false;
}

PrintedStatements print_statements(const Program& program, const PrintOptions& options) {
  validate(program);
  const int n = static_cast<int>(program.nodes.size());
  const std::vector<bool> live = reachable_nodes(program);
  std::vector<int> uses(n, 0);
  for (int i = 0; i < n; ++i) {
    if (!live[i]) continue;
    for (int a : program.nodes[i].args) ++uses[a];
  }
  for (int o : program.outputs) ++uses[o];

  // Decide which operations get a temporary. cost[i] is the number of operations printed in
  // the expression of node i when it is inlined; it never exceeds max_inline_operations.
  const int max_ops = std::max(1, options.max_inline_operations);
  std::vector<bool> temporary(n, false);
  std::vector<int> cost(n, 0);
  for (int i = 0; i < n; ++i) {
    const Node& node = program.nodes[i];
    if (!live[i] || is_atom(node.op)) continue;
    if (!options.inline_single_use) {
      temporary[i] = true;
      cost[i] = 1;
      continue;
    }
    auto inlined_cost = [&](int a) { return temporary[a] ? 0 : cost[a]; };
    int total = 1;
    for (int a : node.args) total += inlined_cost(a);
    while (total > max_ops) {
      // Cut the most expensive inlined operand (first one on ties).
      int worst = -1;
      for (int a : node.args) {
        if (inlined_cost(a) > 0 && (worst < 0 || inlined_cost(a) > inlined_cost(worst))) worst = a;
      }
      total -= inlined_cost(worst);
      temporary[worst] = true;
    }
    cost[i] = total;
    if (uses[i] > 1) temporary[i] = true;
  }

  // Statements: one per temporary in node order, then one per output. Each statement's cost is
  // the operations it prints; consecutive statements fill parts up to the bound.
  struct Statement {
    int node;
    int output;  // -1 for a temporary
    int cost;
  };
  std::vector<Statement> statements;
  for (int i = 0; i < n; ++i) {
    if (temporary[i]) statements.push_back({i, -1, cost[i]});
  }
  for (std::size_t k = 0; k < program.outputs.size(); ++k) {
    const int o = program.outputs[k];
    const Node& node = program.nodes[static_cast<std::size_t>(o)];
    if (options.skip_zero_outputs && node.op == Op::Constant &&
        std::bit_cast<std::uint64_t>(node.value) == 0) {
      continue;  // +0.0; -0.0 is assigned
    }
    statements.push_back({o, static_cast<int>(k), temporary[o] ? 0 : cost[o]});
  }
  const int part_limit = options.max_operations_per_part;
  std::vector<int> part_of(statements.size(), 0);
  int parts = 1;
  {
    int filled = 0;
    for (std::size_t s = 0; s < statements.size(); ++s) {
      if (part_limit > 0 && filled > 0 && filled + statements[s].cost > part_limit &&
          statements[s].output < 0) {
        ++parts;
        filled = 0;
      }
      filled += statements[s].cost;
      part_of[s] = parts - 1;
    }
    // Outputs stay together with the last temporaries: they are already in the last part.
  }

  // Temporaries read by a later part than the one defining them go through the work array.
  std::vector<int> defining_part(n, -1);
  for (std::size_t s = 0; s < statements.size(); ++s) {
    if (statements[s].output < 0) defining_part[statements[s].node] = part_of[s];
  }
  std::vector<int> work_slot(n, -1);
  std::vector<bool> used_locally(n, parts == 1);
  PrintedStatements result;
  if (parts > 1) {
    // Walk the operands each statement prints (through inlined nodes): temporaries of another
    // part go through the work array.
    std::vector<bool> spilled(n, false);
    auto use = [&](int a, int part) {
      if (defining_part[a] != part) {
        spilled[a] = true;
      } else {
        used_locally[a] = true;
      }
    };
    auto mark = [&](auto&& self, int i, int part) -> void {
      for (int a : program.nodes[i].args) {
        if (temporary[a]) {
          use(a, part);
        } else {
          self(self, a, part);
        }
      }
    };
    for (std::size_t s = 0; s < statements.size(); ++s) {
      const Statement& st = statements[s];
      if (st.output >= 0 && temporary[st.node]) {
        use(st.node, part_of[s]);
      } else {
        mark(mark, st.node, part_of[s]);
      }
    }
    for (int i = 0; i < n; ++i) {
      if (spilled[i]) work_slot[i] = result.work_size++;
    }
  }

  result.parts.resize(parts);
  std::vector<int> temp_number(n, -1);
  int current_part = 0;
  auto reference = [&](int a) -> std::string {
    if (work_slot[a] >= 0 && defining_part[a] != current_part) {
      result.parts[current_part].uses_work = true;
      return options.work_array + "[" + std::to_string(work_slot[a]) + "]";
    }
    return options.temp_prefix + std::to_string(temp_number[a]);
  };
  // Recursion depth is bounded by max_inline_operations.
  auto expression = [&](auto&& self, int i) -> PrintedExpression {
    const Node& node = program.nodes[i];
    if (node.op == Op::Input) result.parts[current_part].reads_inputs = true;
    std::vector<PrintedExpression> operands;
    operands.reserve(node.args.size());
    for (int a : node.args) {
      if (temporary[a]) {
        operands.push_back({reference(a), kAtomPrecedence});
      } else {
        operands.push_back(self(self, a));
      }
    }
    return print_operation(node, operands, options);
  };
  for (std::size_t s = 0; s < statements.size(); ++s) {
    const Statement& st = statements[s];
    current_part = part_of[s];
    PrintedPart& part = result.parts[current_part];
    part.operations += st.cost;
    if (st.output < 0) {
      const std::string text = expression(expression, st.node).text;
      temp_number[st.node] = result.temporaries++;
      std::string line = options.indent;
      if (used_locally[st.node]) {
        line +=
            "const double " + options.temp_prefix + std::to_string(temp_number[st.node]) + " = ";
      }
      if (work_slot[st.node] >= 0) {
        part.uses_work = true;
        line += options.work_array + "[" + std::to_string(work_slot[st.node]) + "] = ";
      }
      part.text += line + text + ";\n";
    } else {
      const std::string text =
          temporary[st.node] ? reference(st.node) : expression(expression, st.node).text;
      part.writes_outputs = true;
      part.text += options.indent + options.output_array + "[" + std::to_string(st.output) +
                   "] = " + text + ";\n";
    }
    ++result.statements;
  }
  return result;
}

}  // namespace hisnet::codegen
