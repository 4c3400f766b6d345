#pragma once

#include <optional>
#include <string>
#include <vector>

#include "codegen/cpp_printer.h"
#include "codegen/generated_file.h"
#include "codegen/ir.h"
#include "codegen/version.h"

namespace hisnet::codegen {

/// The exact Jacobian of an evaluator with respect to some of its inputs, emitted as
/// `extern "C" void <prefix><name>_jacobian(const double* in, double* out) noexcept`: the same
/// inputs as the evaluator; out[i * inputs.size() + j] = d out_i / d in[inputs[j]] (row-major,
/// one row per output of the evaluator, one column per differentiated input).
struct JacobianFunction {
  /// num_inputs as the evaluator's; outputs.size() == evaluator outputs × inputs.size().
  Program program;
  /// Indices of the differentiated inputs (distinct, in [0, num_inputs)), in column order.
  std::vector<int> inputs;

  friend bool operator==(const JacobianFunction&, const JacobianFunction&) = default;
};

/// One evaluator to emit: `extern "C" void <prefix><name>(const double* in, double* out)`.
/// input_names has program.num_inputs entries, output_names one per program output; they appear
/// in comments and in the metadata. With `jacobian`, the file also gets <prefix><name>_jacobian.
struct EvaluatorFunction {
  std::string name;  ///< a C identifier
  Program program;
  std::vector<std::string> input_names;
  std::vector<std::string> output_names;
  std::optional<JacobianFunction> jacobian = std::nullopt;
};

/// Everything that goes into a generated file besides the functions.
struct EmitOptions {
  std::string spec_path;  ///< relative to the repository root, e.g. "specs/half_car.net"
  std::string spec_text;  ///< canonical spec text; only its hash is emitted
  std::string generator_version = kGeneratorVersion;
  std::string regenerate_command = "make regenerate";
  std::string cpp_namespace = "hisnet::generated";  ///< C++ namespace of the constants
  std::string symbol_prefix = "hisnet_";  ///< prefix of every extern "C" symbol of the file
  PrintOptions print;                     ///< statement printing
};

/// Emits one self-contained C++17 source file, in this fixed order:
///  1. banner: "// GENERATED FILE — DO NOT EDIT.", spec path, generator version, spec hash
///     (spec_hash(spec_text, generator_version)), regenerate command, one line per function;
///  2. includes (<cmath>, only if sqrt, exp or log is used);
///  3. the extern "C" declarations of all entry points (as in the header);
///  4. the metadata strings in `cpp_namespace` (file-local);
///  5. extern "C" metadata entry points:
///       int <prefix>abi_version() noexcept;          // == kAbiVersion
///       const char* <prefix>spec_hash() noexcept;    // the spec hash
///       const char* <prefix>metadata() noexcept;     // metadata_json()
///  6. one extern "C" evaluator per function, in the given order, each with a comment mapping
///     in[i] and out[k] to names, followed by its Jacobian <prefix><name>_jacobian when the
///     function has one (its comment names the differentiated inputs and the layout; the
///     output names are implied; out[] is zero-filled by one loop and only the entries that
///     are not structurally 0 are assigned, which keeps sparse Jacobians cheap to compile).
///     Evaluators are noexcept, allocate nothing and touch no globals. A body longer than
///     print.max_operations_per_part operations is split into
///     [[gnu::noinline]] part functions (file-local, in cpp_namespace) that share a work array
///     on the caller's stack (8 bytes per temporary crossing a part boundary).
/// No timestamps, host names or absolute paths; LF line endings and one final newline. The
/// output compiles cleanly with -Wall -Wextra -Wpedantic -Werror. Throws CodegenError for
/// invalid options (absolute spec path, bad identifiers, name counts that do not match).
std::string emit_source(const EmitOptions& options,
                        const std::vector<EvaluatorFunction>& functions);

/// Emits the matching header: banner, #pragma once, `inline constexpr std::string_view
/// kSpecHash`, `kAbiVersion`, per-function input/output name arrays in namespace
/// <cpp_namespace>::<name> (with a Jacobian also kJacobianInputNames and kJacobianInputIndices,
/// its columns), and the extern "C" declarations.
std::string emit_header(const EmitOptions& options,
                        const std::vector<EvaluatorFunction>& functions);

/// The JSON text returned by <prefix>metadata():
/// {"abi_version":1,"generator_version":"...","spec_path":"...","spec_hash":"...",
///  "symbol_prefix":"...","functions":[{"name":"...","symbol":"...","num_inputs":N,
///  "num_outputs":M,"operations":K,"inputs":[...],"outputs":[...]}]}
/// A function with a Jacobian has one more key after "outputs":
///  "jacobian":{"symbol":"..._jacobian","num_outputs":M*J,"operations":K',"inputs":[J names]}
/// Keys appear in exactly this order; there is no whitespace.
std::string metadata_json(const EmitOptions& options,
                          const std::vector<EvaluatorFunction>& functions);

/// The two files of one evaluator set, "<stem>.h" and "<stem>.cpp" below `directory` (both
/// repository-relative), ready for write_files() or check_files().
std::vector<GeneratedFile> emit_files(const std::string& directory, const std::string& stem,
                                      const EmitOptions& options,
                                      const std::vector<EvaluatorFunction>& functions);

}  // namespace hisnet::codegen
