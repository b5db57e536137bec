#include "mrp/logging.hpp"

#include <spdlog/sinks/stdout_sinks.h>

#include <algorithm>

#include "mrp/input_error.hpp"

namespace mrp {

namespace {

// In the order of spdlog::level::level_enum.
constexpr spdlog::level::level_enum kLevels[] = {
    spdlog::level::trace, spdlog::level::debug,    spdlog::level::info, spdlog::level::warn,
    spdlog::level::err,   spdlog::level::critical, spdlog::level::off};

}  // namespace

const std::vector<std::string>& logLevelNames() {
  static const std::vector<std::string> names{"trace", "debug",    "info", "warn",
                                              "error", "critical", "off"};
  return names;
}

spdlog::level::level_enum parseLogLevel(const std::string& name) {
  const auto& names = logLevelNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError("log level '" + name +
                     "': expected trace, debug, info, warn, error, "
                     "critical or off");
  return kLevels[it - names.begin()];
}

std::string logLevelName(spdlog::level::level_enum level) {
  const auto it = std::find(std::begin(kLevels), std::end(kLevels), level);
  return it == std::end(kLevels) ? "info" : logLevelNames()[it - std::begin(kLevels)];
}

void initLogging(const std::string& program, spdlog::level::level_enum level) {
  // Not colored: stderr is often a log file, and the runner reads the coordinator's.
  auto logger =
      std::make_shared<spdlog::logger>(program, std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(level);
  logger->flush_on(spdlog::level::trace);
  spdlog::set_default_logger(std::move(logger));
}

}  // namespace mrp
