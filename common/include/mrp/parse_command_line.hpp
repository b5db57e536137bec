// Command-line parsing with mrp's bad-input rule (CLI11, header only: the planning core does
// not depend on CLI11): --help prints and exits 0, anything else is one line and exit code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "mrp/input_error.hpp"

namespace mrp {

/// nullopt when the program goes on; otherwise the code main() returns.
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {  // an option's own check (mrp::addNetworkOptions)
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace mrp
