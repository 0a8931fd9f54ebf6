// The `sideswipe` command: CLI11 parsing of every subcommand (the only file that includes CLI11;
// each subcommand's work lives in its own <name>_command.cpp) and the mapping of errors to exit
// codes: 0 success, 2 bad input (InputError, bad command line), 3 model failure (ModelError),
// 1 anything else.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/reproduce_command.h"
#include "cli/scene_run.h"
#include "cli/simulate_command.h"
#include "core/errors.h"

namespace {

constexpr int kExitInputError = 2;
constexpr int kExitModelError = 3;

}  // namespace

int main(int argc, char** argv) {
  using namespace sideswipe;
  CLI::App app{"sideswipe: analysis of low-speed sideswipe collisions (SAE 2004 planar model)"};
  app.set_version_flag("--version", cli::Version());
  app.require_subcommand(1);

  cli::SimulateOptions simulate;
  CLI::App* simulate_cmd = app.add_subcommand("simulate", "Run one scene through one model");
  simulate_cmd->add_option("scene", simulate.scene, "Scene TOML file")->required();
  simulate_cmd->add_option("--model", simulate.model, "Model: spring (smac, bullet: later)")
      ->capture_default_str();
  simulate_cmd->add_option("--set", simulate.sets,
                           "Override a scene value, section.key=value (repeatable), e.g. "
                           "contact.stiffness_lbf_per_in=120");
  simulate_cmd->add_option("--out", simulate.out_dir, "Output folder (default: out/<scene id>)");

  cli::ReproduceOptions reproduce;
  CLI::App* reproduce_cmd =
      app.add_subcommand("reproduce", "Run the paper's staged tests and write the report");
  reproduce_cmd->add_option("--out", reproduce.out_dir, "Output folder")->capture_default_str();
  reproduce_cmd->add_option("--data", reproduce.data_dir, "Data folder (holds tests/, vehicles/)")
      ->capture_default_str();
  reproduce_cmd->add_option("--set", reproduce.sets,
                            "Override a value in every test, section.key=value (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }

  try {
    if (*simulate_cmd) return cli::RunSimulate(simulate);
    if (*reproduce_cmd) return cli::RunReproduce(reproduce);
  } catch (const core::InputError& e) {
    std::cerr << "sideswipe: error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const core::ModelError& e) {
    std::cerr << "sideswipe: model error: " << e.what() << "\n";
    return kExitModelError;
  } catch (const std::exception& e) {
    std::cerr << "sideswipe: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
