// Diagnostics of every mrp process go through spdlog's default logger to stderr, apart from the
// user output of a program (reports, progress lines, JSON lines), which stays as it is.
#pragma once

#include <spdlog/spdlog.h>

#include <string>
#include <vector>

namespace mrp {

/// The names a log level is given by (`--log-level`), from the most verbose to none.
const std::vector<std::string>& logLevelNames();

/// The level of a name of logLevelNames(); throws InputError for anything else.
spdlog::level::level_enum parseLogLevel(const std::string& name);
/// The name logLevelNames() gives `level`.
std::string logLevelName(spdlog::level::level_enum level);

/// Makes spdlog's default logger write "[time] [program] [level] message" lines to stderr, at
/// `level` and above, each flushed (other processes may read the file stderr goes to).
void initLogging(const std::string& program, spdlog::level::level_enum level = spdlog::level::info);

}  // namespace mrp
