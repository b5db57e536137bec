// The `--log-level` option every mrp executable shares (CLI11, header only: the planning core
// does not depend on CLI11).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "mrp/logging.hpp"

namespace mrp {

/// Sets up logging for `program` at level info and adds `--log-level NAME` to `app`, which
/// changes the level as soon as it is parsed.
inline CLI::Option* addLogLevelOption(CLI::App& app, const std::string& program) {
  initLogging(program);
  return app
      .add_option_function<std::string>(
          "--log-level", [](const std::string& name) { spdlog::set_level(parseLogLevel(name)); },
          "Diagnostics on stderr from this level on")
      ->check(CLI::IsMember(logLevelNames()))
      ->default_str("info");
}

}  // namespace mrp
