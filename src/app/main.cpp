#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include <groundhog/core/input_error.h>
#include <groundhog/core/version.h>

#include "demo.h"

namespace {

// Exit codes: 0 done, 2 bad input (usage, scenario, memory file), 1 anything else.
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"groundhog: a mobile robot that learns by classical conditioning where and when it gets hurt"};
  app.set_version_flag("--version", std::string("groundhog ") + groundhog::kVersion);
  app.require_subcommand(1);

  std::string demo_out = "out/demo";
  CLI::App* demo = app.add_subcommand("demo", "Replay the thesis's Fig 5.9 through the conditioning unit");
  demo->add_option("--out", demo_out, "Output directory")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*demo) return groundhog::app::run_demo(demo_out);
  } catch (const groundhog::InputError& e) {
    std::fprintf(stderr, "groundhog: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groundhog: error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}
