#include "mrp/trajectory_log.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "mrp/input_error.hpp"

namespace mrp {

TrajectoryLog readTrajectoryLog(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open trajectory log");
  TrajectoryLog log;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::istringstream fields(line);
    if (line[0] == '#') {
      std::string hash, word;
      fields >> hash >> word;
      if (word == "robot") {
        std::string start_word, goal_word;
        fields >> log.robot >> start_word >> log.start >> goal_word >> log.goal;
        header = static_cast<bool>(fields);
      }
      continue;
    }
    TrajectoryEntry e;
    if (!(fields >> e.tick >> e.cell >> e.plan_version >> e.step)) {
      // A process killed mid-write leaves a torn last line; anything else is corruption.
      if (in.peek() == std::char_traits<char>::eof()) break;
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": malformed line");
    }
    if (!log.entries.empty() && e.tick <= log.entries.back().tick) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": ticks not increasing");
    }
    log.entries.push_back(e);
  }
  if (!header) throw InputError(file.string() + ": missing '# robot' header");
  return log;
}

Path executedPath(const TrajectoryLog& log, int horizon) {
  Path path(static_cast<std::size_t>(horizon) + 1, kNoCell);
  std::size_t next = 0;
  Cell current = kNoCell;
  for (int t = 0; t <= horizon; ++t) {
    while (next < log.entries.size() && log.entries[next].tick <= t)
      current = log.entries[next++].cell;
    path[static_cast<std::size_t>(t)] = current;
  }
  return path;
}

}  // namespace mrp
