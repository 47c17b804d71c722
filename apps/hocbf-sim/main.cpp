// hocbf-sim: batch simulator for safe control under state-measurement error.
// Exit codes (README, "Command line"): 0 done, 2 bad input, 1 failure while running;
// 130 / 143 interrupted by SIGINT / SIGTERM (128 + the signal, as a shell reports it).
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "hocbf/version.hpp"
#include "stop_on_signals.hpp"

namespace {

int run_command_line(int argc, char** argv) {
  // The systems line comes from the registry, so a new system shows up here.
  std::string systems = "Systems (model.type):";
  for (const auto& entry : hocbf::systems::system_entries()) {
    systems += "\n  " + entry.type + ": " + entry.summary;
  }
  systems += "\n  " + std::string(hocbf::systems::kExpressionSystemType) +
             ": your own x' = f(x) + g(x) u, written as expressions in model: {states, inputs, "
             "parameters, f, g, position, speed} (1 to 12 states, 1 to 4 inputs; "
             "docs/extending.md)";
  CLI::App app{
      "hocbf-sim: closed-loop simulation of a control-affine system whose controller sees only a "
      "biased or noisy state estimate, with CBF / HOCBF / MR-CBF / HO-MR-CBF safety filters.\n" +
      systems +
      "\nExit codes: 0 done (a collision is a result), 2 bad input, 1 failure while running, "
      "130 / 143 interrupted by SIGINT / SIGTERM (run, sweep, bound-map: temporaries removed, "
      "nothing partial written)."};
  app.set_version_flag("--version", std::string("hocbf-sim ") + hocbf::version());
  app.require_subcommand(1);
  hocbf::app::Action action;
  hocbf::app::register_run(app, action);
  hocbf::app::register_validate(app, action);
  hocbf::app::register_filter(app, action);
  hocbf::app::register_bound_map(app, action);
  hocbf::app::register_sweep(app, action);
  hocbf::app::register_merge(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "hocbf-sim: " << e.what() << " (see hocbf-sim --help)\n";
    return 2;
  }
  try {
    return action();
  } catch (const hocbf::Interrupted& e) {
    const int signal = hocbf::stop_signal();
    std::cerr << "hocbf-sim: interrupted (" << hocbf::app::signal_name(signal)
              << "): " << hocbf::printable(e.what()) << '\n';
    return signal > 0 ? 128 + signal : 1;
  } catch (const hocbf::InputError& e) {
    // One line a problem; the messages escape what they echo, and this makes
    // sure no control byte reaches the terminal whatever a message holds.
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);) std::cerr << hocbf::printable(line) << '\n';
    return 2;
  } catch (const hocbf::RuntimeFailure& e) {
    std::cerr << "hocbf-sim: failure: " << hocbf::printable(e.what()) << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hocbf-sim: failure: " << hocbf::printable(e.what()) << '\n';
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing may escape main: a failure building the command line itself is a
  // failure while running (exit 1), reported like every other.
  try {
    return run_command_line(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hocbf-sim: failure: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "hocbf-sim: failure: unknown exception\n";
  }
  return 1;
}
