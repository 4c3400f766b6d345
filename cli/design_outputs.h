#pragma once
/// \file
/// The written outputs of one `hisnet design` run. report.json and report.md are written as
/// soon as the network stage has finished — before the optional stages (the time histories
/// and plots, the physical stage) run — and rewritten after each of them, every time to a
/// temporary file renamed over the old one: whatever fails later, the folder holds a complete
/// report of the network stage.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/design_request.h"
#include "cli/report/design_report.h"
#include "cli/report/plots.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"

namespace hisnet::cli {

class DesignOutputs {
 public:
  /// `request` and `report` must outlive this object.
  DesignOutputs(const DesignRequest& request, const study::DesignReport& report);

  /// Writes report.json and report.md (each atomically).
  void write() const;
  /// Simulates the benchmark, the optimised benchmark and the best candidate and writes their
  /// time histories (CSV), gnuplot scripts and (unless request.plots is false) images; the
  /// report lists the files. `candidates` are the study's, in the report's order.
  void add_plots(const runtime::NetworkModel& benchmark,
                 const std::vector<study::DesignCandidate>& candidates);
  /// Writes request.mat (report/design_mat.h: the table and every design's optimised state
  /// space) and lists it among the files.
  void add_mat(const runtime::NetworkModel& benchmark,
               const std::vector<study::DesignCandidate>& candidates);
  /// The physical stage's entry of report.json ("physical").
  void set_physical(nlohmann::json physical);

  /// report.json as it stands.
  nlohmann::ordered_json json() const;
  /// The ranked table and the list of written files, as printed on the terminal.
  std::string summary() const;

 private:
  const DesignRequest& request_;
  const study::DesignReport& report_;
  report::StudyContext context_;
  report::PlotFiles plots_;
  std::optional<nlohmann::json> physical_;
};

}  // namespace hisnet::cli
