#include "codegen/emitter.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <set>
#include <string_view>

#include "codegen/errors.h"
#include "codegen/spec_hash.h"

namespace hisnet::codegen {
namespace {

bool is_identifier(std::string_view s) {
  if (s.empty()) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(s.front())) return false;
  for (char c : s) {
    if (!alpha(c) && !digit(c)) return false;
  }
  return true;
}

// A C++ namespace such as "hisnet::generated" (empty means the global namespace).
bool is_namespace(std::string_view s) {
  if (s.empty()) return true;
  std::size_t start = 0;
  while (true) {
    const std::size_t sep = s.find("::", start);
    if (!is_identifier(s.substr(start, sep == std::string_view::npos ? sep : sep - start))) {
      return false;
    }
    if (sep == std::string_view::npos) return true;
    start = sep + 2;
  }
}

bool has_control_characters(std::string_view s) {
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  }
  return false;
}

[[noreturn]] void invalid(const std::string& what) {
  throw CodegenError("codegen::emit(): " + what);
}

void check(const EmitOptions& options, const std::vector<EvaluatorFunction>& functions) {
  const std::string& path = options.spec_path;
  if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos ||
      path.find(':') != std::string::npos || path == ".." || path.rfind("../", 0) == 0 ||
      path.find("/../") != std::string::npos || has_control_characters(path)) {
    invalid("spec_path must be a repository-relative path; got '" + path + "'");
  }
  for (const std::string* text : {&options.generator_version, &options.regenerate_command}) {
    if (text->empty() || has_control_characters(*text)) {
      invalid("generator_version and regenerate_command must be one non-empty line; got '" + *text +
              "'");
    }
  }
  if (!is_namespace(options.cpp_namespace)) {
    invalid("cpp_namespace is not a C++ namespace; got '" + options.cpp_namespace + "'");
  }
  if (!options.symbol_prefix.empty() && !is_identifier(options.symbol_prefix)) {
    invalid("symbol_prefix is not a C identifier; got '" + options.symbol_prefix + "'");
  }
  std::set<std::string> seen;
  for (const EvaluatorFunction& f : functions) {
    if (!is_identifier(f.name) || f.name.rfind("__", 0) == 0) {
      invalid("function name is not a C identifier; got '" + f.name + "'");
    }
    if (f.name == "abi_version" || f.name == "spec_hash" || f.name == "metadata") {
      invalid("function name '" + f.name + "' is reserved for the metadata entry points");
    }
    if (!seen.insert(f.name).second) invalid("function name '" + f.name + "' appears twice");
    if (f.jacobian && !seen.insert(f.name + "_jacobian").second) {
      invalid("function name '" + f.name + "_jacobian' appears twice (a function and a Jacobian)");
    }
    validate(f.program);
    if (f.jacobian) {
      const JacobianFunction& jac = *f.jacobian;
      validate(jac.program);
      if (jac.program.num_inputs != f.program.num_inputs) {
        invalid(fmt::format("function '{}': its Jacobian reads {} inputs, the function {}", f.name,
                            jac.program.num_inputs, f.program.num_inputs));
      }
      if (jac.inputs.empty()) invalid("function '" + f.name + "': a Jacobian needs an input");
      std::set<int> columns;
      for (int j : jac.inputs) {
        if (j < 0 || j >= f.program.num_inputs || !columns.insert(j).second) {
          invalid(fmt::format("function '{}': Jacobian input {} is not a distinct input index",
                              f.name, j));
        }
      }
      if (jac.program.outputs.size() != f.program.outputs.size() * jac.inputs.size()) {
        invalid(fmt::format("function '{}': Jacobian has {} outputs for {} outputs x {} inputs",
                            f.name, jac.program.outputs.size(), f.program.outputs.size(),
                            jac.inputs.size()));
      }
    }
    if (static_cast<int>(f.input_names.size()) != f.program.num_inputs) {
      invalid(fmt::format("function '{}': {} input names for {} inputs", f.name,
                          f.input_names.size(), f.program.num_inputs));
    }
    if (f.output_names.size() != f.program.outputs.size()) {
      invalid(fmt::format("function '{}': {} output names for {} outputs", f.name,
                          f.output_names.size(), f.program.outputs.size()));
    }
    for (const auto* names : {&f.input_names, &f.output_names}) {
      for (const std::string& n : *names) {
        if (n.empty() || has_control_characters(n)) {
          invalid("function '" + f.name + "': input and output names must be non-empty lines");
        }
      }
    }
  }
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else {
      out += c;  // control characters were rejected by check()
    }
  }
  return out + "\"";
}

// A C++ string literal for `s` (which contains no control characters).
std::string cpp_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string json_array(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ',';
    out += json_string(names[i]);
  }
  return out + "]";
}

// Names of the Jacobian's columns.
std::vector<std::string> jacobian_input_names(const EvaluatorFunction& f) {
  std::vector<std::string> names;
  for (int j : f.jacobian->inputs) names.push_back(f.input_names[static_cast<std::size_t>(j)]);
  return names;
}

std::string function_json(const EmitOptions& options, const EvaluatorFunction& f) {
  std::string jacobian;
  if (f.jacobian) {
    jacobian = fmt::format(
        ",\"jacobian\":{{\"symbol\":{},\"num_outputs\":{},\"operations\":{},\"inputs\":{}}}",
        json_string(options.symbol_prefix + f.name + "_jacobian"),
        f.jacobian->program.outputs.size(), stats(f.jacobian->program).operations,
        json_array(jacobian_input_names(f)));
  }
  return fmt::format(
      "{{\"name\":{},\"symbol\":{},\"num_inputs\":{},\"num_outputs\":{},\"operations\":{},"
      "\"inputs\":{},\"outputs\":{}{}}}",
      json_string(f.name), json_string(options.symbol_prefix + f.name), f.program.num_inputs,
      f.program.outputs.size(), stats(f.program).operations, json_array(f.input_names),
      json_array(f.output_names), jacobian);
}

std::string metadata_head(const EmitOptions& options) {
  return fmt::format(
      "{{\"abi_version\":{},\"generator_version\":{},\"spec_path\":{},\"spec_hash\":{},"
      "\"symbol_prefix\":{},\"functions\":[",
      kAbiVersion, json_string(options.generator_version), json_string(options.spec_path),
      json_string(spec_hash(options.spec_text, options.generator_version)),
      json_string(options.symbol_prefix));
}

std::string banner(const EmitOptions& options, const std::vector<EvaluatorFunction>& functions) {
  std::string out;
  out += "// GENERATED FILE — DO NOT EDIT.\n";
  out += "// Spec: " + options.spec_path + "\n";
  out += "// Generator: " + options.generator_version + "\n";
  out += "// Spec hash: " + spec_hash(options.spec_text, options.generator_version) + "\n";
  out += "// Regenerate: " + options.regenerate_command + "\n";
  out += "//\n";
  out +=
      "// Evaluators (extern \"C\", noexcept, allocation-free; `in` and `out` must not overlap):\n";
  for (const EvaluatorFunction& f : functions) {
    out += fmt::format("//   {}{}: {} inputs, {} outputs, {} operations\n", options.symbol_prefix,
                       f.name, f.program.num_inputs, f.program.outputs.size(),
                       stats(f.program).operations);
    if (f.jacobian) {
      out += fmt::format(
          "//   {}{}_jacobian: {} inputs, {} outputs (d of {} outputs / d {} inputs), {} "
          "operations\n",
          options.symbol_prefix, f.name, f.program.num_inputs, f.jacobian->program.outputs.size(),
          f.program.outputs.size(), f.jacobian->inputs.size(),
          stats(f.jacobian->program).operations);
    }
  }
  return out;
}

// The extern "C" declarations of every entry point (the header's block, repeated in the
// self-contained source so -Wmissing-declarations is satisfied).
std::string declarations(const EmitOptions& options,
                         const std::vector<EvaluatorFunction>& functions) {
  const std::string& prefix = options.symbol_prefix;
  std::string out = "extern \"C\" {\n";
  out += fmt::format("int {}abi_version() noexcept;\n", prefix);
  out += fmt::format("const char* {}spec_hash() noexcept;\n", prefix);
  out += fmt::format("const char* {}metadata() noexcept;\n", prefix);
  for (const EvaluatorFunction& f : functions) {
    out += fmt::format("void {}{}(const double* in, double* out) noexcept;\n", prefix, f.name);
    if (f.jacobian) {
      out += fmt::format("void {}{}_jacobian(const double* in, double* out) noexcept;\n", prefix,
                         f.name);
    }
  }
  out += "}  // extern \"C\"\n";
  return out;
}

std::string open_namespace(const std::string& ns) {
  return ns.empty() ? "" : "namespace " + ns + " {\n";
}
std::string close_namespace(const std::string& ns) {
  return ns.empty() ? "" : "}  // namespace " + ns + "\n";
}

}  // namespace

std::string metadata_json(const EmitOptions& options,
                          const std::vector<EvaluatorFunction>& functions) {
  check(options, functions);
  std::string out = metadata_head(options);
  for (std::size_t i = 0; i < functions.size(); ++i) {
    if (i > 0) out += ',';
    out += function_json(options, functions[i]);
  }
  return out + "]}";
}

std::string emit_source(const EmitOptions& options,
                        const std::vector<EvaluatorFunction>& functions) {
  check(options, functions);
  const std::string& prefix = options.symbol_prefix;
  std::string out = banner(options, functions);
  // <cmath> only when a function calls into it, so polynomial evaluators include nothing.
  bool needs_cmath = false;
  for (const EvaluatorFunction& f : functions) {
    for (const Program* p : {&f.program, f.jacobian ? &f.jacobian->program : nullptr}) {
      if (p == nullptr) continue;
      const ProgramStats s = stats(*p);
      needs_cmath = needs_cmath || s.op_counts.count(Op::Sqrt) || s.op_counts.count(Op::Exp) ||
                    s.op_counts.count(Op::Log);
    }
  }
  out += needs_cmath ? "\n#include <cmath>\n\n" : "\n";
  out += declarations(options, functions) + "\n";

  // Metadata strings, one literal piece per function so no line grows with the file.
  out += open_namespace(options.cpp_namespace);
  out += "namespace {\n\n";
  out += "constexpr char kSpecHash[] = " +
         cpp_string(spec_hash(options.spec_text, options.generator_version)) + ";\n\n";
  out += "constexpr char kMetadata[] =\n";
  out += "    " + cpp_string(metadata_head(options)) + "\n";
  for (std::size_t i = 0; i < functions.size(); ++i) {
    out += "    " + cpp_string((i > 0 ? "," : "") + function_json(options, functions[i])) + "\n";
  }
  out += "    \"]}\";\n\n";
  out += "}  // namespace\n";
  out += close_namespace(options.cpp_namespace);
  const std::string qualifier = options.cpp_namespace.empty() ? "" : options.cpp_namespace + "::";

  out += fmt::format("\nextern \"C\" int {}abi_version() noexcept {{ return {}; }}\n", prefix,
                     kAbiVersion);
  out += fmt::format("extern \"C\" const char* {}spec_hash() noexcept {{ return {}kSpecHash; }}\n",
                     prefix, qualifier);
  out += fmt::format("extern \"C\" const char* {}metadata() noexcept {{ return {}kMetadata; }}\n",
                     prefix, qualifier);

  const PrintOptions& print = options.print;
  const std::string signature_args =
      fmt::format("const double* {}, double* {}", print.input_array, print.output_array);
  // Marks the parameters a body does not touch, for -Wunused-parameter.
  auto unused = [&](bool reads, bool writes, bool work, bool has_work) {
    std::string text;
    if (!reads) text += print.indent + "(void)" + print.input_array + ";\n";
    if (!writes) text += print.indent + "(void)" + print.output_array + ";\n";
    if (has_work && !work) text += print.indent + "(void)" + print.work_array + ";\n";
    return text;
  };
  // One extern "C" function `<prefix><name>` computing `program`, after `comment`. With
  // zero_fill, out[] is zero-filled by one loop and only the entries that are not the
  // constant +0.0 are assigned (sparse Jacobians; see PrintOptions::skip_zero_outputs).
  auto emit_function = [&](const std::string& name, const Program& program,
                           const std::string& comment, bool zero_fill) {
    out += "\n" + comment;
    PrintOptions print_this = print;
    print_this.skip_zero_outputs = zero_fill;
    const PrintedStatements body = print_statements(program, print_this);
    const std::string fill =
        zero_fill ? fmt::format("{0}for (int k = 0; k < {1}; ++k) {2}[k] = 0.0;\n", print.indent,
                                program.outputs.size(), print.output_array)
                  : "";
    if (body.parts.size() == 1) {
      const PrintedPart& part = body.parts.front();
      out += fmt::format("extern \"C\" void {}{}({}) noexcept {{\n", prefix, name, signature_args);
      out += unused(part.reads_inputs, part.writes_outputs || zero_fill, false, false);
      out += fill;
      out += part.text;
      out += "}\n";
      return;
    }
    // A large body: bounded parts in non-inlined functions, sharing a work array on the stack.
    out += "// Split into " + std::to_string(body.parts.size()) + " parts of at most " +
           std::to_string(print.max_operations_per_part) + " operations.\n";
    out += open_namespace(options.cpp_namespace) + "namespace {\n";
    for (std::size_t k = 0; k < body.parts.size(); ++k) {
      const PrintedPart& part = body.parts[k];
      out += fmt::format("\n[[gnu::noinline]] void {}_part{}({}, double* {}) noexcept {{\n", name,
                         k, signature_args, print.work_array);
      out += unused(part.reads_inputs, part.writes_outputs, part.uses_work, true);
      out += part.text;
      out += "}\n";
    }
    out += "\n}  // namespace\n" + close_namespace(options.cpp_namespace);
    out += fmt::format("\nextern \"C\" void {}{}({}) noexcept {{\n", prefix, name, signature_args);
    out += fmt::format("{}double {}[{}];\n", print.indent, print.work_array,
                       std::max(1, body.work_size));
    out += fill;
    for (std::size_t k = 0; k < body.parts.size(); ++k) {
      out += fmt::format("{}{}{}_part{}({}, {}, {});\n", print.indent, qualifier, name, k,
                         print.input_array, print.output_array, print.work_array);
    }
    out += "}\n";
  };
  for (const EvaluatorFunction& f : functions) {
    std::string comment;
    for (std::size_t i = 0; i < f.input_names.size(); ++i) {
      comment += fmt::format("// {}[{}] = {}\n", print.input_array, i, f.input_names[i]);
    }
    for (std::size_t k = 0; k < f.output_names.size(); ++k) {
      comment += fmt::format("// {}[{}] = {}\n", print.output_array, k, f.output_names[k]);
    }
    emit_function(f.name, f.program, comment, false);
    if (!f.jacobian) continue;
    const std::vector<int>& columns = f.jacobian->inputs;
    comment = fmt::format(
        "// Jacobian of {0}{1}: {2}[i * {3} + j] = d y_i / d {4}[c_j], y_i = {2}[i] of {0}{1}\n"
        "// (i < {5}); exact (differentiated symbolically, not by finite differences). Columns:\n",
        prefix, f.name, print.output_array, columns.size(), print.input_array,
        f.program.outputs.size());
    for (std::size_t j = 0; j < columns.size(); ++j) {
      comment += fmt::format("//   j = {}: {}[{}] = {}\n", j, print.input_array, columns[j],
                             f.input_names[static_cast<std::size_t>(columns[j])]);
    }
    // Jacobians are sparse (most entries are structurally 0): zero-filled, then the rest.
    const Program& jp = f.jacobian->program;
    const auto zeros = std::count_if(jp.outputs.begin(), jp.outputs.end(), [&](int o) {
      const Node& node = jp.nodes[static_cast<std::size_t>(o)];
      return node.op == Op::Constant && std::bit_cast<std::uint64_t>(node.value) == 0;
    });
    const bool sparse = zeros > 0;
    if (sparse) {
      comment += fmt::format("// {} of the {} entries are 0 (the fill loop); the others follow.\n",
                             zeros, jp.outputs.size());
    }
    emit_function(f.name + "_jacobian", f.jacobian->program, comment, sparse);
  }
  return out;
}

std::string emit_header(const EmitOptions& options,
                        const std::vector<EvaluatorFunction>& functions) {
  check(options, functions);
  std::string out = banner(options, functions);
  out += "\n#pragma once\n\n#include <array>\n#include <string_view>\n\n";
  out += open_namespace(options.cpp_namespace);
  out += "\ninline constexpr std::string_view kSpecHash = " +
         cpp_string(spec_hash(options.spec_text, options.generator_version)) + ";\n";
  out += fmt::format("inline constexpr int kAbiVersion = {};\n", kAbiVersion);
  for (const EvaluatorFunction& f : functions) {
    out += "\nnamespace " + f.name + " {\n";
    auto names = [&](const char* what, const std::vector<std::string>& list) {
      out += fmt::format("inline constexpr std::array<std::string_view, {}> {} = {{", list.size(),
                         what);
      for (std::size_t i = 0; i < list.size(); ++i) {
        out += (i > 0 ? ", " : "") + cpp_string(list[i]);
      }
      out += "};\n";
    };
    names("kInputNames", f.input_names);
    names("kOutputNames", f.output_names);
    if (f.jacobian) {
      // The columns of <prefix><name>_jacobian: out[i * size + j] = d out_i / d in[indices[j]].
      names("kJacobianInputNames", jacobian_input_names(f));
      const std::vector<int>& columns = f.jacobian->inputs;
      out += fmt::format("inline constexpr std::array<int, {}> kJacobianInputIndices = {{",
                         columns.size());
      for (std::size_t j = 0; j < columns.size(); ++j) {
        out += (j > 0 ? ", " : "") + std::to_string(columns[j]);
      }
      out += "};\n";
    }
    out += "}  // namespace " + f.name + "\n";
  }
  out += "\n" + close_namespace(options.cpp_namespace);
  out += "\n" + declarations(options, functions);
  return out;
}

std::vector<GeneratedFile> emit_files(const std::string& directory, const std::string& stem,
                                      const EmitOptions& options,
                                      const std::vector<EvaluatorFunction>& functions) {
  if (!is_identifier(stem)) invalid("file stem is not an identifier; got '" + stem + "'");
  const std::string base = directory.empty() ? stem : directory + "/" + stem;
  return {{base + ".h", emit_header(options, functions)},
          {base + ".cpp", emit_source(options, functions)}};
}

}  // namespace hisnet::codegen
