// The design record's core (study/design_record.h): one schema, one reader, for every study.
#include "study/design_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/errors.h"
#include "study/candidate_result.h"

namespace hisnet::study {
namespace {

DesignRecord sample_record() {
  DesignRecord r;
  r.id = "N17";
  r.role = "candidate";
  r.network = "C | (R + I)";
  r.J = 3704.74;
  r.peak_roll_deg = 2.5;
  r.feasible = true;
  r.improvement_vs_benchmark_pct = 15.6;
  r.improvement_vs_optimised_benchmark_pct = 5.3;
  r.parameters = {"R", "I", "C", "C_A"};
  r.values = {{"R", 3.4e8},
              {"I", std::numeric_limits<double>::infinity()},
              {"C", 5.7e-10},
              {"C_A", 7.9e-10}};
  r.units = {{"R", "Pa s/m^3"}, {"I", "kg/m^4"}, {"C", "m^3/Pa"}, {"C_A", "m^3/Pa"}};
  r.on_bound = {{"I", "infinity"}};
  r.status = "converged";
  r.message = "ok";
  r.evaluations = 1234;
  r.seconds = 1.5;
  r.seed = 18446744073709551615ull;
  r.config_hash = "abc";
  return r;
}

TEST(DesignRecord, RoundTripsEveryCoreFieldThroughJson) {
  const DesignRecord r = sample_record();
  const DesignRecord back = DesignRecord::from_json(nlohmann::json::parse(r.to_json().dump()));
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.role, r.role);
  EXPECT_EQ(back.network, r.network);
  EXPECT_EQ(back.J, r.J);
  EXPECT_EQ(back.peak_roll_deg, r.peak_roll_deg);
  EXPECT_EQ(back.feasible, r.feasible);
  EXPECT_EQ(back.improvement_vs_benchmark_pct, r.improvement_vs_benchmark_pct);
  EXPECT_EQ(back.improvement_vs_optimised_benchmark_pct, r.improvement_vs_optimised_benchmark_pct);
  EXPECT_EQ(back.parameters, r.parameters);
  EXPECT_EQ(back.values, r.values);  // inf written as null, read back as inf
  EXPECT_EQ(back.units, r.units);
  EXPECT_EQ(back.on_bound, r.on_bound);
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.evaluations, r.evaluations);
  EXPECT_EQ(back.seconds, r.seconds);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.config_hash, r.config_hash);
}

TEST(DesignRecord, WritesTheCoreKeysInTheDocumentedOrder) {
  std::vector<std::string> keys;
  const nlohmann::ordered_json j = sample_record().to_json();
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> expected{"id",
                                          "role",
                                          "network",
                                          "J",
                                          "peak_roll_deg",
                                          "feasible",
                                          "improvement_vs_benchmark_pct",
                                          "improvement_vs_optimised_benchmark_pct",
                                          "parameters",
                                          "values",
                                          "units",
                                          "on_bound",
                                          "status",
                                          "message",
                                          "evaluations",
                                          "seconds",
                                          "seed",
                                          "config_hash"};
  EXPECT_EQ(keys, expected);
}

TEST(DesignRecord, ReaderNamesTheMissingOrMistypedKey) {
  const nlohmann::json good = sample_record().to_json();
  for (const char* key : {"id", "J", "values", "units", "status", "evaluations", "seed"}) {
    nlohmann::json j = good;
    j.erase(key);
    try {
      (void)DesignRecord::from_json(j);
      ADD_FAILURE() << "no error without " << key;
    } catch (const runtime::OptionError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "'"), std::string::npos)
          << e.what();
    }
  }
  struct Bad {
    const char* key;
    nlohmann::json value;
  };
  for (const Bad& b : {Bad{"J", "3704"}, Bad{"feasible", 1}, Bad{"evaluations", 1.5},
                       Bad{"seed", -1}, Bad{"values", nlohmann::json::array()},
                       Bad{"units", {{"R", 3}}}, Bad{"parameters", {1, 2}}}) {
    nlohmann::json j = good;
    j[b.key] = b.value;
    try {
      (void)DesignRecord::from_json(j);
      ADD_FAILURE() << "accepted " << b.key << " = " << b.value.dump();
    } catch (const runtime::OptionError& e) {
      EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
    }
  }
}

TEST(DesignRecord, RejectsAValueThatIsNotOneOfItsParameters) {
  nlohmann::json j = sample_record().to_json();
  j["values"]["R9"] = 1.0;
  EXPECT_THROW((void)DesignRecord::from_json(j), runtime::OptionError);
}

TEST(DesignRecord, NetworkStudyResultCarriesTheCoreWithUnitsFromTheElementKind) {
  CandidateResult c;
  static_cast<DesignRecord&>(c) = sample_record();
  c.units.clear();  // the network study derives them from each element's kind
  c.certified = true;
  c.limits = {"N9"};
  const nlohmann::json j = nlohmann::json::parse(c.to_json().dump());
  const DesignRecord core = DesignRecord::from_json(j);
  EXPECT_EQ(core.units, sample_record().units);
  EXPECT_EQ(core.values, c.values);
  EXPECT_EQ(j.at("format"), kDesignResultFormat);
  const CandidateResult back = CandidateResult::from_json(j);
  EXPECT_EQ(back.network, c.network);
  EXPECT_TRUE(back.certified);
  EXPECT_EQ(back.limits, c.limits);
}

TEST(DesignRecord, NetworkStudyResultKeepsItsCpuTimeAndReadsOlderRecordsWithoutOne) {
  CandidateResult c;
  static_cast<DesignRecord&>(c) = sample_record();
  c.cpu_seconds = 1.25;
  nlohmann::json j = nlohmann::json::parse(c.to_json().dump());
  EXPECT_EQ(CandidateResult::from_json(j).cpu_seconds, 1.25);
  j.erase("cpu_seconds");  // a record written before the field existed
  EXPECT_LT(CandidateResult::from_json(j).cpu_seconds, 0.0);
  c.cpu_seconds = -1.0;  // not measured: not written
  EXPECT_FALSE(nlohmann::json::parse(c.to_json().dump()).contains("cpu_seconds"));
  for (const nlohmann::json& bad : {nlohmann::json(-2.0), nlohmann::json("1"), nlohmann::json()}) {
    j["cpu_seconds"] = bad;
    try {
      (void)CandidateResult::from_json(j);
      ADD_FAILURE() << "accepted cpu_seconds " << bad.dump();
    } catch (const runtime::OptionError& e) {
      EXPECT_NE(std::string(e.what()).find("cpu_seconds"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hisnet::study
