#include "cli/enumerate_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "enumeration/bridge.h"
#include "enumeration/catalogue.h"
#include "enumeration/generic_network.h"
#include "enumeration/placement.h"
#include "network/errors.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/polynomial_form.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::cli {

namespace {

using Json = nlohmann::ordered_json;

struct EnumerateOptions {
  std::string elements;
  bool exact = false;
  bool labelled = false;
  bool bridges = false;
  bool generic = false;
  bool json = false;
  bool accumulator = false;
  bool no_impedance = false;  ///< skip Z(s): enumeration alone streams ~10^6 networks/s
  bool count_only = false;    ///< print the counts of networks and families only
  std::uint64_t limit = kDefaultNetworkLimit;
  std::string host;
  std::string replace;
};

std::string poly(const GiNaC::ex& e) { return symbolic::PolynomialForm::from_ex(e).to_string(); }

Json rational_json(const symbolic::RationalFunction& f) {
  return Json{{"num", poly(f.num)}, {"den", poly(f.den)}};
}

std::string rational_text(const symbolic::RationalFunction& f) {
  return "(" + poly(f.num) + ") / (" + poly(f.den) + ")";
}

Json content_json(const Complexity& c) { return Json{{"R", c.R}, {"I", c.I}, {"C", c.C}}; }

// The host and its sites, when --host is given.
struct Host {
  Netlist netlist;
  std::vector<std::string> sites;
};

Json matrix_json(const symbolic::ImpedanceMatrix& z) {
  Json rows = Json::array();
  for (const auto& row : z.Z) {
    Json r = Json::array();
    for (const auto& f : row) r.push_back(rational_json(f));
    rows.push_back(std::move(r));
  }
  return Json{{"ports", z.ports}, {"parameters", z.parameters}, {"Z", std::move(rows)}};
}

void print_matrix(const symbolic::ImpedanceMatrix& z, const std::string& indent) {
  for (size_t a = 0; a < z.ports.size(); ++a) {
    for (size_t b = a; b < z.ports.size(); ++b) {
      std::cout << indent << "Z[" << z.ports[a] << "," << z.ports[b]
                << "] = " << rational_text(z.Z[a][b]) << "\n";
    }
  }
}

void run_generic(const Complexity& content, bool json) {
  const auto list = generic_networks(content);
  const ElementKind free_kind = default_free_kind(content);
  if (json) {
    std::cout << "{\"elements\":" << content_json(content).dump() << ",\"free_kind\":\""
              << kind_letter(free_kind) << "\",\"count\":" << list.size() << ",\"generic\":[\n";
    for (size_t i = 0; i < list.size(); ++i) {
      const auto& g = list[i];
      Json slots = Json::array();
      for (const auto& s : g.slots) {
        slots.push_back({{"name", s.name},
                         {"position", s.position == SlotPosition::Series ? "series" : "parallel"},
                         {"unused", s.unused == ValueLimit::Zero ? "0" : "inf"},
                         {"round", s.round}});
      }
      const Json item{{"id", g.id},
                      {"backbone", g.backbone.to_string()},
                      {"expr", g.network.to_string()},
                      {"slots", std::move(slots)}};
      std::cout << "  " << item.dump() << (i + 1 < list.size() ? ",\n" : "\n");
    }
    std::cout << "]}\n";
    return;
  }
  std::cout << content.to_string() << ": " << list.size() << " generic networks, free kind "
            << kind_letter(free_kind) << " (" << kind_name(free_kind) << ")\n";
  for (const auto& g : list) {
    std::cout << g.id << "  " << g.network.to_string() << "\n    backbone "
              << g.backbone.to_string() << "; unused slots:";
    for (size_t k = 0; k < g.slots.size(); ++k) {
      const auto& s = g.slots[k];
      std::cout << (k ? ", " : " ") << s.name
                << (s.unused == ValueLimit::Zero ? " -> 0" : " -> inf");
    }
    std::cout << "\n";
  }
}

// Streams every network of the catalogue (one JSON line or text line each, written as found).
void stream_networks(const Complexity& content, const EnumerationOptions& eo,
                     const EnumerateOptions& o, const std::optional<Host>& host) {
  std::uint64_t written = 0;
  enumerate_networks(content, eo, [&](const EnumeratedNetwork& e) {
    symbolic::SymbolTable symbols;
    std::optional<symbolic::RationalFunction> z;
    if (!o.no_impedance) z = symbolic::sp_impedance(e.network, symbols);
    std::optional<symbolic::ImpedanceMatrix> hz;
    if (host && !o.no_impedance) {
      symbolic::SymbolTable host_symbols;
      hz = symbolic::nodal_impedance(place_candidate(host->netlist, host->sites, e.network),
                                     host_symbols);
    }
    if (o.json) {
      // Written by hand (ids, expressions and counts need no escaping): this line is the hot
      // path when hundreds of thousands of networks stream out.
      std::string line = written ? ",\n  " : "  ";
      line += "{\"id\":\"" + e.id + "\",\"expr\":\"" + e.network.to_string() +
              "\",\"elements\":{\"R\":" + std::to_string(e.content.R) +
              ",\"I\":" + std::to_string(e.content.I) + ",\"C\":" + std::to_string(e.content.C) +
              "},\"family\":\"" + e.family_id + "\"";
      if (e.family_by_limit) line += ",\"family_by_limit\":true";
      if (z) line += ",\"Z\":" + rational_json(*z).dump();
      if (hz) line += ",\"host_Z\":" + matrix_json(*hz).dump();
      line += "}";
      std::cout << line;
    } else {
      std::cout << e.id << "  " << e.network.to_string() << "  family " << e.family_id
                << (e.family_by_limit ? " (limit)" : "");
      if (z) std::cout << "  Z = " << rational_text(*z);
      std::cout << "\n";
      if (hz) print_matrix(*hz, "    ");
    }
    ++written;
  });
  if (o.json) std::cout << (written ? "\n" : "") << "]";
}

// The bridge (non-series-parallel) networks of the content, after the catalogue.
void stream_bridges(const Complexity& content, const EnumerationOptions& eo,
                    const EnumerateOptions& o, std::uint64_t bridge_count) {
  if (o.json) {
    std::cout << ",\"bridge_count\":" << bridge_count << ",\"bridges\":[\n";
  } else {
    std::cout << bridge_count << " bridge networks\n";
  }
  std::uint64_t b_written = 0;
  enumerate_bridges(content, eo, [&](const BridgeNetwork& b) {
    symbolic::SymbolTable symbols;
    const auto z = symbolic::nodal_impedance(b.netlist, symbols);
    if (o.json) {
      Json item{{"id", b.id},
                {"edges", b.edges},
                {"key", b.key},
                {"elements", content_json(b.content)},
                {"netlist", b.netlist.to_text()},
                {"Z", rational_json(z.Z[0][0])}};
      std::cout << (b_written ? ",\n  " : "  ") << item.dump();
    } else {
      std::cout << b.id << "  " << b.edges << "  Z = " << rational_text(z.Z[0][0]) << "\n";
    }
    ++b_written;
  });
  if (o.json) std::cout << (b_written ? "\n" : "") << "]";
}

// --count-only: how many networks and families (what a design study over them optimises).
void print_counts(const Complexity& content, EnumerationOptions eo, bool json) {
  eo.limit = 0;
  std::set<std::string> families;
  std::uint64_t count = 0;
  enumerate_networks(content, eo, [&](const EnumeratedNetwork& e) {
    ++count;
    families.insert(e.family_id);
  });
  if (json) {
    std::cout << Json{{"elements", content_json(content)},
                      {"mode", to_string(eo.mode)},
                      {"labelled", eo.labelled},
                      {"family_context", to_string(*eo.families)},
                      {"count", count},
                      {"families", families.size()}}
                     .dump()
              << "\n";
    return;
  }
  std::cout << content.to_string() << " (" << to_string(eo.mode)
            << (eo.labelled ? ", labelled" : "") << "): " << count << " networks in "
            << families.size() << " families (" << to_string(*eo.families) << ")\n";
}

void run_enumerate(const EnumerateOptions& o) {
  const Complexity content = parse_complexity(o.elements, "--elements");
  if (o.generic) {
    run_generic(content, o.json);
    return;
  }
  std::optional<Host> host;
  if (!o.host.empty()) {
    host = Host{Netlist::read_file(o.host), parse_element_list(o.replace, "--replace")};
    // Checks every site before any output.
    (void)family_context_of_sites(host->netlist, host->sites);
  }
  EnumerationOptions eo;
  eo.mode = o.exact ? EnumerationMode::Exact : EnumerationMode::UpTo;
  eo.labelled = o.labelled;
  eo.limit = o.limit;
  eo.families = o.accumulator ? FamilyContext::SeriesCompliance
                : host        ? family_context_of_sites(host->netlist, host->sites)
                              : FamilyContext::Standalone;
  if (o.count_only) return print_counts(content, eo, o.json);
  const std::uint64_t count = count_networks(content, eo.mode, eo.labelled);
  check_output_limit(count, eo.limit,
                     std::string("the ") + to_string(eo.mode) + " catalogue of " +
                         content.to_string() + (eo.labelled ? " (labelled)" : ""));
  std::optional<std::uint64_t> bridge_count;
  if (o.bridges) bridge_count = count_bridges(content, eo.mode, eo.labelled);

  if (o.json) {
    Json head{{"elements", content_json(content)},
              {"mode", to_string(eo.mode)},
              {"labelled", eo.labelled},
              {"family_context", to_string(*eo.families)}};
    if (host) head["host"] = Json{{"netlist", o.host}, {"replace", host->sites}};
    std::string text = head.dump();
    text.pop_back();  // reopen the object to stream the lists
    std::cout << text << ",\"count\":" << count << ",\"networks\":[\n";
  } else {
    std::cout << content.to_string() << " (" << to_string(eo.mode)
              << (eo.labelled ? ", labelled" : "") << "): " << count << " networks; families "
              << to_string(*eo.families) << "\n";
  }
  stream_networks(content, eo, o, host);
  if (bridge_count) stream_bridges(content, eo, o, *bridge_count);
  if (o.json) std::cout << "}\n";
}

}  // namespace

void add_enumerate_command(CLI::App& app) {
  auto opts = std::make_shared<EnumerateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "enumerate", "List every series-parallel candidate network of an element content");
  cmd->add_option("--elements", opts->elements, "element content, e.g. R=1,I=1,C=1")->required();
  cmd->add_flag("--exact", opts->exact, "only networks that use every element (default: up to)");
  cmd->add_flag("--labelled", opts->labelled, "treat every element as distinct");
  cmd->add_flag("--bridges", opts->bridges,
                "also list non-series-parallel (bridge) networks of 5 or more elements");
  cmd->add_flag("--generic", opts->generic,
                "print the generic networks (structure-immittance) instead of the catalogue");
  cmd->add_flag("--json", opts->json, "write JSON (streamed)");
  cmd->add_flag("--no-impedance", opts->no_impedance,
                "leave out Z(s) (closed forms cost ~1 ms each; enumeration alone is ~1 us)");
  cmd->add_option("--limit", opts->limit, "most networks to list (default 100000; 0 for no limit)");
  cmd->add_flag("--count-only", opts->count_only,
                "print only how many networks and families there are (no listing, no limit)");
  cmd->add_flag("--accumulator", opts->accumulator,
                "candidates sit in series with a compliance: merge series compliances into it");
  auto* host = cmd->add_option("--host", opts->host, "host netlist to place each candidate in")
                   ->check(CLI::ExistingFile);
  auto* replace =
      cmd->add_option("--replace", opts->replace, "host elements to replace, e.g. R_Aa,R_Ba");
  host->needs(replace);
  replace->needs(host);
  cmd->callback([opts]() { run_enumerate(*opts); });
}

}  // namespace hisnet::cli
