/// \file
/// Fuzzing harness of the `--vehicle FILE` reader (cli::read_model_settings: the JSON file,
/// then the overrides of specs/parameters.json). Accepted parameters must validate and survive
/// a round trip through their own JSON.

#include "cli/model_settings.h"
#include "network/errors.h"
#include "tests/fuzz/fuzz_harness.h"
#include "tests/fuzz/fuzz_temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& file = hisnet::fuzz::FuzzTempFile::instance(".json");
  file.write(data, size);
  std::optional<hisnet::cli::ModelSettings> settings;
  try {
    settings = hisnet::cli::read_model_settings(file.path(), {});
  } catch (const hisnet::UserError&) {
    return 0;  // rejected with a message: fine
  }
  settings->vehicle.validate();
  const nlohmann::json written = settings->vehicle.to_json();
  const auto again = hisnet::runtime::VehicleParameters::from_json(written, "<round trip>");
  hisnet::fuzz::fuzz_require(again.to_json() == written,
                             "accepted parameters round-trip through their JSON");
  return 0;
}
