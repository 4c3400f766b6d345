#pragma once
/// \file
/// `hisnet design` as a value: everything the command will do — which candidates, the vehicle,
/// the study's options, the outputs and the optional physical stage — built from the flags
/// (design_command.cpp) and validated entirely by validate() before any long work. Errors
/// name the option the user gave (OptionNames: "--physical-budget: 5 is out of range ...").

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/host_placement.h"
#include "cli/model_settings.h"
#include "cli/option_names.h"
#include "physical/physical_parameters.h"
#include "study/design_study.h"
#include "study/physical_study.h"

namespace hisnet::cli {

struct DesignRequest {
  // The candidates: an enumeration of `elements` (only the ids in `only`, if given), or the
  // networks given with --network. host/replace name the placement (only the case study's).
  std::string elements = "R=1,I=1,C=1";
  bool elements_given = false;
  std::vector<std::string> networks;
  std::string host;
  std::string replace;
  bool mirror = true;       ///< --no-mirror clears it (cli/host_placement.h)
  bool port_model = false;  ///< --port-model
  bool one_set = true;      ///< --values-per-site clears it
  /// The placement of host/replace/mirror/port_model/one_set.
  HostPlacement placement() const { return {host, replace, mirror, port_model, one_set}; }
  std::string only;
  /// The most candidates one run optimises (--max-candidates): a guard against starting an
  /// hour-scale sweep by a typo; raise it for R=2,I=2,C=2 (1923 candidates) and beyond.
  std::uint64_t max_candidates = kDefaultMaxCandidates;
  static constexpr std::uint64_t kDefaultMaxCandidates = 500;
  static constexpr std::uint64_t kMaxMaxCandidates = 1000000;

  ModelSettings settings;        ///< the vehicle (--vehicle, --set)
  study::DesignOptions options;  ///< load cases, bounds, search, seed, threads

  // The outputs of the network stage.
  std::filesystem::path out = "hisnet-out";
  /// --mat FILE: the table and every design's optimised state space (report/design_mat.h);
  /// empty: none.
  std::filesystem::path mat;
  bool fresh = false;  ///< ignore (delete) the results stored in out/runs.jsonl
  bool json = false;   ///< print report.json instead of the table (and no progress notes)
  bool plots = true;   ///< run gnuplot on the written scripts
  /// Size the study instead of running it (design_dry_run.h): nothing is written.
  bool dry_run = false;

  /// The optional physical stage on the best candidate (run after the network stage's
  /// outputs are written; report.json then gains "physical").
  struct Physical {
    bool enabled = false;
    study::PhysicalStageOptions options;
    physical::PhysicalParameters params;
  } physical;

  OptionNames names;  ///< which option gave each field (for the messages of validate())

  /// Checks every option and their combinations; throws a UserError naming the option.
  void validate() const;
  /// Checks the --host/--replace placement (reads the host file): design needs sites.
  void validate_placement() const;
};

}  // namespace hisnet::cli
