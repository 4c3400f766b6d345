// The physical-realisation stage as a study: its optimisations are jobs whose results a result
// store keeps, so a second run with the same settings reuses them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "network/sp_network.h"
#include "study/physical_study.h"

namespace hisnet::study {
namespace {

PhysicalStageOptions quick() {
  PhysicalStageOptions o;
  o.budget = 12;
  o.fit_iterations = 2;
  o.assess = false;
  return o;
}

const std::map<std::string, double> kLinear{
    {"R", 3.4e8}, {"I", 2.2e8}, {"C", 5.7e-10}, {"C_A", 7.9e-10}};

TEST(PhysicalStudy, ASecondRunReusesBothStoredOptimisations) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hisnet-physical-study-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = (dir / "physical_runs.jsonl").string();
  const auto vehicle = runtime::VehicleParameters::defaults();
  const physical::PhysicalParameters params;
  const SpNetwork network = parse_sp_network("C | (R + I)");
  PhysicalStageReport first;
  {
    ResultStore store(path, kPhysicalResultFormat);
    first = run_physical_stage(vehicle, params, network, kLinear, quick(), &store);
  }
  ResultStore store(path, kPhysicalResultFormat);
  const PhysicalStageReport second =
      run_physical_stage(vehicle, params, network, kLinear, quick(), &store);
  EXPECT_TRUE(second.optimised_benchmark.optimisation.value("reused", false));
  EXPECT_TRUE(second.realised.optimisation.value("reused", false));
  EXPECT_EQ(second.realised.cost.J, first.realised.cost.J);
  EXPECT_EQ(second.optimised_benchmark.cost.J, first.optimised_benchmark.cost.J);
  // Another budget is another configuration: computed again.
  PhysicalStageOptions other = quick();
  other.budget = 13;
  const PhysicalStageReport third =
      run_physical_stage(vehicle, params, network, kLinear, other, &store);
  EXPECT_FALSE(third.realised.optimisation.value("reused", false));
  std::filesystem::remove_all(dir);
}

TEST(PhysicalStudy, AStoreOfAnotherFormatIsRefused) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hisnet-physical-format-" + std::to_string(::getpid()) + ".jsonl");
  ResultStore store(path.string(), "hisnet-design-result-4");
  EXPECT_THROW(run_physical_stage(runtime::VehicleParameters::defaults(), {},
                                  parse_sp_network("C | (R + I)"), kLinear, quick(), &store),
               runtime::OptionError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hisnet::study
