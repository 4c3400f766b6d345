// hisnet-gen: writes generated/ from specs/generated.json, or checks that it is up to date.
//   hisnet-gen --root DIR [--spec specs/generated.json] [--check]
#include <CLI/CLI.hpp>

#include <iostream>

#include "codegen/file_writer.h"
#include "codegen/models/model_generator.h"
#include "network/errors.h"

int main(int argc, char** argv) {
  CLI::App app{"hisnet-gen: regenerate the checked-in evaluators in generated/"};
  std::string root = ".", spec_path = "specs/generated.json";
  bool check = false;
  app.add_option("--root", root, "repository root")->check(CLI::ExistingDirectory);
  app.add_option("--spec", spec_path, "generation spec, relative to the root");
  app.add_flag("--check", check, "do not write; fail if generated/ differs");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto spec = hisnet::codegen::read_generation_spec(root, spec_path);
    const auto files = hisnet::codegen::generate_all(spec);
    if (check) {
      bool stale = false;
      for (const auto& c : hisnet::codegen::check_files(root, files)) {
        if (c.state != hisnet::codegen::FileState::UpToDate) {
          std::cerr << hisnet::codegen::describe(c) << "\n";
          stale = true;
        }
      }
      if (stale) {
        std::cerr << "generated/ is stale: run `make regenerate` and commit the result\n";
        return 1;
      }
      std::cout << "generated/ is up to date (" << files.size() << " files)\n";
      return 0;
    }
    hisnet::codegen::write_files(root, files);
    for (const auto& f : files)
      std::cout << "wrote " << f.path << " (" << f.contents.size() << " bytes)\n";
  } catch (const std::exception& e) {
    std::cerr << "hisnet-gen: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
