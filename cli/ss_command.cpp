#include "cli/ss_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/host_placement.h"
#include "cli/model_settings.h"
#include "cli/network_model_argument.h"
#include "cli/report/mat_file.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::cli {

namespace {

struct SsOptions {
  std::string network = "R";
  std::vector<std::string> set;
  std::string vehicle;
  HostPlacement placement;
  bool json = false;
  std::string mat;  ///< --mat FILE ("" = none)
};

// --mat FILE: the matrices, names, poles and verdict for MATLAB/Octave (ss(A, B, C, D)) and
// scipy.io.loadmat (README.md, "MATLAB, Octave and Python").
void write_ss_mat(const std::string& path, const std::string& network,
                  const runtime::StateSpace& ss, const Eigen::VectorXcd& p,
                  runtime::Stability verdict) {
  report::MatFileWriter mat(path, "--mat");
  report::write_state_space(mat, ss);
  mat.text("network", network);
  mat.matrix("poles_re", p.real());
  mat.matrix("poles_im", p.imag());
  mat.scalar("stable", verdict == runtime::Stability::kStable ? 1.0 : 0.0);
  mat.scalar("marginal", verdict == runtime::Stability::kMarginal ? 1.0 : 0.0);
  mat.commit();
  std::cerr << "wrote " << path << " (A " << ss.A.rows() << " x " << ss.A.cols()
            << ", B, C, D, D1, state_names, input_names, output_names, network, poles_re, "
               "poles_im, stable, marginal)\n";
}

// %.6g, with -0 shown as 0 (the generated matrices carry signed zeros; JSON keeps them).
std::string number(double x) { return fmt::format("{:.6g}", x == 0.0 ? 0.0 : x); }

// Rows as arrays; nlohmann writes each double in its shortest round-trip form.
nlohmann::ordered_json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(row);
  }
  return rows;
}

// An aligned table: the first column left-aligned (labels), the others right-aligned, two
// spaces apart.
void print_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> width(header.size());
  for (size_t k = 0; k < header.size(); ++k) width[k] = header[k].size();
  for (const auto& row : rows) {
    for (size_t k = 0; k < row.size() && k < width.size(); ++k) {
      width[k] = std::max(width[k], row[k].size());
    }
  }
  const auto print_row = [&](const std::vector<std::string>& cells) {
    std::string line;
    for (size_t k = 0; k < cells.size(); ++k) {
      if (k == 0) {
        line += fmt::format("{:<{}}", cells[k], width[k]);
      } else {
        line += fmt::format("  {:>{}}", cells[k], width[k]);
      }
    }
    std::cout << line << "\n";
  };
  print_row(header);
  for (const auto& row : rows) print_row(row);
}

void print_matrix(const std::string& title, const Eigen::MatrixXd& m,
                  const std::vector<std::string>& row_names,
                  const std::vector<std::string>& column_names) {
  std::cout << "\n" << title << "\n";
  std::vector<std::string> header{""};
  header.insert(header.end(), column_names.begin(), column_names.end());
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::vector<std::string> row{row_names[static_cast<size_t>(i)]};
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(number(m(i, k)));
    rows.push_back(row);
  }
  print_table(header, rows);
}

std::string names_line(const std::vector<std::string>& names) {
  std::string line;
  for (const auto& n : names) line += (line.empty() ? "" : " ") + n;
  return line;
}

// One row per real pole and per complex pair (shown once, by its member with Im > 0: the
// eigenvalues of a real A come in exact conjugate pairs).
void print_poles(const Eigen::VectorXcd& p) {
  std::vector<std::vector<std::string>> rows;
  int real = 0, pairs = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const std::complex<double> z = p(i);
    if (z.imag() < 0) continue;
    const double magnitude = std::abs(z);
    const bool is_real = z.imag() == 0;
    (is_real ? real : pairs) += 1;
    rows.push_back({is_real ? "real" : "pair", number(z.real()),
                    is_real ? "0" : "+/-" + number(z.imag()), number(magnitude / (2 * M_PI)),
                    magnitude > 0 ? number(-z.real() / magnitude) : "-"});
  }
  std::cout << fmt::format(
      "\npoles: {} ({} real, {} complex pairs), sorted by real part; f_n = |p| / (2 pi), "
      "zeta = -Re(p) / |p|\n",
      p.size(), real, pairs);
  print_table({"kind", "real", "imag", "f_n (Hz)", "zeta"}, rows);
}

void run_ss(const SsOptions& o) {
  const NetworkModelArgument network = model_for_placement(o.network, o.placement);
  const runtime::NetworkModel& model = network.model;
  const ModelSettings settings = read_model_settings(o.vehicle, o.set);
  if (network.netlist) check_netlist_values(*network.netlist, settings.element_values);
  const auto bound = model.bind(settings.vehicle, settings.element_values);
  const runtime::StateSpace ss = model.state_space(settings.vehicle, bound);
  const Eigen::VectorXcd p = runtime::poles(ss);
  std::string why;
  const runtime::Stability verdict = runtime::stability(p, &why);
  const bool stable = verdict == runtime::Stability::kStable;
  const bool marginal = verdict == runtime::Stability::kMarginal;
  if (!o.mat.empty()) write_ss_mat(o.mat, model.expr(), ss, p, verdict);

  if (o.json) {
    nlohmann::ordered_json poles = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < p.size(); ++i) poles.push_back({p(i).real(), p(i).imag()});
    nlohmann::ordered_json j{{"network", model.expr()},  {"states", ss.state_names},
                             {"inputs", ss.input_names}, {"outputs", ss.output_names},
                             {"A", matrix_json(ss.A)},   {"B", matrix_json(ss.B)},
                             {"C", matrix_json(ss.C)},   {"D", matrix_json(ss.D)},
                             {"D1", matrix_json(ss.D1)}, {"poles", poles},
                             {"stable", stable}};
    if (!stable) j["unstable_reason"] = why;
    if (marginal) j["marginal"] = true;
    std::cout << j.dump(2) << "\n";
    return;
  }

  std::cout << fmt::format(
      "x' = A x + B u, y = C x + D u + D1 u' of {} ({}): {} states, {} inputs, {} outputs\n",
      model.id(), model.expr(), ss.num_states(), ss.num_inputs(), ss.num_outputs());
  std::cout << "states:  " << names_line(ss.state_names) << "\n";
  std::cout << "inputs:  " << names_line(ss.input_names) << "\n";
  std::cout << "outputs: " << names_line(ss.output_names) << "\n";
  const auto shape = [](const Eigen::MatrixXd& m) {
    return fmt::format("{} x {}", m.rows(), m.cols());
  };
  print_matrix("A (" + shape(ss.A) + "; row i: d/dt of state i)", ss.A, ss.state_names,
               ss.state_names);
  print_matrix("B (" + shape(ss.B) + "; row i: d/dt of state i)", ss.B, ss.state_names,
               ss.input_names);
  print_matrix("C (" + shape(ss.C) + ")", ss.C, ss.output_names, ss.state_names);
  print_matrix("D (" + shape(ss.D) + ")", ss.D, ss.output_names, ss.input_names);
  print_matrix("D1 (" + shape(ss.D1) + "; columns: input rates)", ss.D1, ss.output_names,
               ss.input_names);
  print_poles(p);
  std::cout << "\n"
            << (stable     ? std::string("stable: yes (every pole has Re(p) < 0)")
                : marginal ? "stable: marginal (" + why + ")"
                           : "stable: no (" + why + ")")
            << "\n";
}

}  // namespace

void add_ss_command(CLI::App& app) {
  auto o = std::make_shared<SsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ss", "The half-car state space x' = A x + B u, y = C x + D u + D1 u', poles, stability");
  add_model_options(*cmd, o->network, o->set, o->vehicle);
  add_host_placement_options(*cmd, o->placement);
  cmd->add_flag("--json", o->json, "print JSON (full-precision numbers)");
  cmd->add_option("--mat", o->mat,
                  "also write A, B, C, D, D1, the state/input/output names (cell arrays), the "
                  "network, the poles and the verdict to a MAT-file (MATLAB, Octave, scipy)")
      ->type_name("FILE");
  cmd->callback([o]() { run_ss(*o); });
}

}  // namespace hisnet::cli
