#pragma once

#include <string>
#include <vector>

#include "codegen/ir.h"

namespace hisnet::codegen {

/// How a Program is printed as C++ statements.
struct PrintOptions {
  std::string input_array = "in";    ///< inputs are read as <input_array>[i]
  std::string output_array = "out";  ///< outputs are written as <output_array>[k]
  std::string temp_prefix = "t";     ///< temporaries are named <temp_prefix>0, 1, ... in order
  std::string indent = "  ";         ///< prefix of every statement line
  /// Fold operations used exactly once into the expression of their single user, so only
  /// shared subexpressions get a temporary. Off: every operation gets its own temporary.
  bool inline_single_use = true;
  /// Upper bound on the operations folded into one statement; a longer chain is cut by a
  /// temporary, which bounds line length and expression depth.
  int max_inline_operations = 16;
  /// Upper bound on the operations of one function body. Longer programs are split into parts
  /// (consecutive statements) that the emitter puts into separate non-inlined functions,
  /// because compilers' register allocation and scheduling are superlinear in function size.
  /// Temporaries used by a later part travel through a work array `<work_array>[]`. 0: never
  /// split.
  int max_operations_per_part = 1000;
  std::string work_array = "w";  ///< name of the work array shared by the parts
  /// Print no assignment for outputs that are the constant +0.0 (the caller zero-fills the
  /// output array first). For sparse outputs such as Jacobians: compilers spend time superlinear
  /// in the number of stores on alias analysis.
  bool skip_zero_outputs = false;
};

/// C++ text of one operation whose operands are already given as C++ expressions (`operands`
/// holds arity(node.op) strings, each parenthesised as needed by the caller or not: this
/// function adds the parentheses that precedence and evaluation order require, using
/// `operand_precedence`). Exhaustive over Op.
///
/// Precedences: 1 for + and -, 2 for * and /, 3 for unary minus and negative literals, 4 for
/// atoms (inputs, temporaries, non-negative literals, function calls).
struct PrintedExpression {
  std::string text;
  int precedence = 4;
};
PrintedExpression print_operation(const Node& node, const std::vector<PrintedExpression>& operands,
                                  const PrintOptions& options = {});

/// One function body's worth of statements.
struct PrintedPart {
  std::string text;             ///< statements, one per line, each ending in '\n'
  int operations = 0;           ///< IR operations computed in this part
  bool reads_inputs = false;    ///< reads the input array
  bool writes_outputs = false;  ///< writes the output array
  bool uses_work = false;       ///< reads or writes the work array
};

/// Result of print_statements().
struct PrintedStatements {
  /// The statements in order, split into parts of at most max_operations_per_part operations
  /// (one part when the program is small enough). Output assignments are all in the last part.
  std::vector<PrintedPart> parts;
  int work_size = 0;    ///< doubles in the work array (0 when there is one part)
  int temporaries = 0;  ///< temporaries declared
  int statements = 0;   ///< lines printed (temporaries plus output assignments)

  /// All parts concatenated: the complete body when there is one part.
  std::string text() const;
  bool reads_inputs() const;
};

/// Prints the whole program as statements:
///
///     <indent>const double t0 = in[0] + in[1];
///     <indent>out[0] = t0 * t0;
///
/// Unreachable nodes are skipped. Evaluation order is exactly the program's: operands are never
/// regrouped (a + (b + c) keeps its parentheses). Temporaries are numbered in emission order.
/// Outputs are assigned after all temporaries, so in[] is read completely before out[] is
/// written (but `in` and `out` must not overlap). A temporary needed by a later part is also
/// stored in the work array: `const double t7 = w[0] = ...;`, read there as `w[0]`.
/// Throws CodegenBug for an invalid program.
PrintedStatements print_statements(const Program& program, const PrintOptions& options = {});

}  // namespace hisnet::codegen
