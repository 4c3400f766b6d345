#pragma once
/// \file
/// The written forms of a design study (study/design_study.h): report.json, report.md
/// and the ranked table printed on the terminal.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/design_study.h"

namespace hisnet::cli::report {

/// Context of a study that the core does not know.
struct StudyContext {
  std::string elements;            ///< "R=1,I=1,C=1"
  std::string host;                ///< host netlist, or empty
  std::vector<std::string> sites;  ///< replaced host elements
  std::string out_dir;
  std::vector<std::string> files;  ///< written files (relative to out_dir)
  std::string plot_note;           ///< why plots are missing, if they are
  std::string best_trace_label;
};

/// report.json: settings, benchmark, optimised_benchmark, candidates (ranked, each with rank),
/// best (id or null), timing.
nlohmann::ordered_json report_json(const study::DesignReport& r, const StudyContext& c);

/// report.md (Markdown).
std::string report_markdown(const study::DesignReport& r, const StudyContext& c);

/// The ranked table for the terminal.
std::string ranked_table(const study::DesignReport& r);

/// J's unit, its objective output's: "N", "m" or "m/s^2" (cli/ride_objective.h).
std::string objective_unit(const study::DesignReport& r);

/// "R = 7.24e+08 Pa s/m^3 (c = 9.41e+03 N s/m)" for every parameter, with bound marks.
std::string values_text(const study::CandidateResult& c);

}  // namespace hisnet::cli::report
