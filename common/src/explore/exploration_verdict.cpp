#include "mrp/explore/exploration_verdict.hpp"

#include <algorithm>
#include <sstream>

#include "mrp/explore/team_exploration.hpp"
#include "mrp/input_error.hpp"

namespace mrp::explore {

ExplorationVerdict judgeExploration(const Grid& truth, const ExplorationEvidence& evidence) {
  ExplorationVerdict v;
  v.reachable = reachableCells(truth.withBlocked(evidence.believed_dead), evidence.survivor_cells);
  v.ok = !evidence.beliefs.empty();
  for (const auto& [id, belief] : evidence.beliefs) {
    SurvivorBelief s{id, belief.knownCount(), checkBelief(truth, v.reachable, belief)};
    v.ok = v.ok && s.check.correct() && s.check.complete();
    v.survivors.push_back(s);
  }
  std::vector<int> seen_by(static_cast<std::size_t>(truth.size()), 0);
  for (const auto& marks : evidence.sensed)
    for (std::size_t c = 0; c < marks.size() && c < seen_by.size(); ++c)
      seen_by[c] += marks[c] ? 1 : 0;
  v.cells_seen_by_several =
      static_cast<int>(std::count_if(seen_by.begin(), seen_by.end(), [](int n) { return n > 1; }));
  v.repeated_visits = evidence.repeated_visits;
  v.observations = evidence.observations;
  v.observation_bytes = evidence.observation_bytes;
  v.distance = evidence.distance;
  if (!evidence.known_since.empty()) {
    const std::vector<int>& since = evidence.known_since;
    v.explored_tick = 0;
    for (const Cell c : v.reachable) {
      const int t = since[static_cast<std::size_t>(c)];
      v.explored_tick = t < 0 || v.explored_tick < 0 ? -1 : std::max(v.explored_tick, t);
    }
    v.coverage.assign(static_cast<std::size_t>(std::max(evidence.final_tick, 0) + 1), 0);
    for (const int t : since)
      if (t >= 0 && t < static_cast<int>(v.coverage.size()))
        ++v.coverage[static_cast<std::size_t>(t)];
    for (std::size_t t = 1; t < v.coverage.size(); ++t)
      v.coverage[t] += v.coverage[t - 1];
  }
  return v;
}

nlohmann::json ExplorationVerdict::toJson() const {
  nlohmann::json robots = nlohmann::json::array();
  for (const SurvivorBelief& s : survivors) {
    robots.push_back({{"id", s.id},
                      {"cells_known", s.cells_known},
                      {"wrongly_free", s.check.wrongly_free},
                      {"wrongly_blocked", s.check.wrongly_blocked},
                      {"reachable_known", s.check.reachable_known}});
  }
  nlohmann::json moves = nlohmann::json::object();
  for (const auto& [id, n] : distance)
    moves[std::to_string(id)] = n;
  return {{"reachable_cells", reachable.size()},
          {"distance", moves},
          {"explored_tick", explored_tick},
          {"cells_seen_by_several", cells_seen_by_several},
          {"repeated_visits", repeated_visits},
          {"observations", observations},
          {"observation_bytes", observation_bytes},
          {"complete_and_correct", ok},
          {"coverage", coverage},
          {"survivors", robots}};
}

std::string explorationConsoleLines(const nlohmann::json& e, bool ok) {
  int wrong = 0;
  int incomplete = 0;
  for (const auto& s : e["survivors"]) {
    wrong += s["wrongly_free"].get<int>() + s["wrongly_blocked"].get<int>();
    incomplete += s["reachable_known"].get<int>() < e["reachable_cells"].get<int>() ? 1 : 0;
  }
  int total = 0;
  int longest = 0;
  for (const auto& [id, moves] : e["distance"].items()) {
    total += moves.get<int>();
    longest = std::max(longest, moves.get<int>());
  }
  std::ostringstream out;
  out << "explore  " << e["reachable_cells"] << " reachable cells, all known at tick "
      << e["explored_tick"] << "; survivors' beliefs: " << wrong << " wrong cells, " << incomplete
      << " incomplete" << (ok ? "" : " (FAILED)") << "\n"
      << "         cells seen by several robots " << e["cells_seen_by_several"]
      << ", repeated visits " << e["repeated_visits"] << ", observations " << e["observations"]
      << " (" << e["observation_bytes"] << " bytes)\n"
      << "         distance " << total << " moves, longest robot " << longest << "\n";
  return out.str();
}

void addDistances(ExplorationEvidence& evidence, const std::vector<RobotId>& ids,
                  const std::vector<Path>& executed) {
  for (std::size_t i = 0; i < ids.size() && i < executed.size(); ++i) {
    int moves = 0;
    for (std::size_t t = 1; t < executed[i].size(); ++t) {
      const Cell a = executed[i][t - 1];
      const Cell b = executed[i][t];
      moves += a != kNoCell && b != kNoCell && a != b ? 1 : 0;
    }
    evidence.distance[ids[i]] = moves;
  }
}

void addSummary(ExplorationEvidence& evidence, const nlohmann::json& summary, int width,
                int height) {
  if (!summary.is_object() || !summary.contains("explore")) return;
  const nlohmann::json& e = summary["explore"];
  // The earliest tick any robot knew each cell.
  std::vector<int>& first = evidence.known_since;
  first.resize(static_cast<std::size_t>(width * height), -1);
  const nlohmann::json since = e.value("known_since", nlohmann::json::array());
  for (std::size_t c = 0; c < since.size() && c < first.size(); ++c) {
    const int t = since[c].is_number_integer() ? since[c].get<int>() : -1;
    if (t >= 0 && (first[c] < 0 || t < first[c])) first[c] = t;
  }
  evidence.repeated_visits += e.value("repeated_visits", 0);
  evidence.observations += e.value("observations_sent", 0);
  evidence.observation_bytes += e.value("observation_bytes", std::int64_t{0});
  const auto rows = e.value("sensed", std::vector<std::string>{});
  if (static_cast<int>(rows.size()) != height) return;
  std::vector<std::uint8_t> marks;
  for (const std::string& row : rows) {
    if (static_cast<int>(row.size()) != width) return;
    for (const char ch : row)
      marks.push_back(ch == '1' ? 1 : 0);
  }
  evidence.sensed.push_back(std::move(marks));
}

std::vector<int> revealedAt(const std::vector<nlohmann::json>& summaries, int width, int height) {
  ExplorationEvidence e;
  for (const nlohmann::json& s : summaries)
    addSummary(e, s, width, height);
  e.known_since.resize(static_cast<std::size_t>(width * height), -1);
  return e.known_since;
}

std::vector<std::string> markRows(const std::vector<std::uint8_t>& marks, int width) {
  std::vector<std::string> rows;
  for (std::size_t at = 0; at < marks.size(); at += static_cast<std::size_t>(width)) {
    std::string row;
    for (std::size_t c = at; c < std::min(marks.size(), at + static_cast<std::size_t>(width)); ++c)
      row += marks[c] ? '1' : '0';
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> beliefRows(const BeliefMap& belief) {
  std::vector<std::string> rows;
  for (int y = 0; y < belief.height(); ++y) {
    std::string row;
    for (int x = 0; x < belief.width(); ++x) {
      const Belief b = belief.at(y * belief.width() + x);
      row += b == Belief::Free ? '.' : b == Belief::Blocked ? '@' : '?';
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

BeliefMap beliefFromRows(const std::vector<std::string>& rows, int width, int height) {
  if (static_cast<int>(rows.size()) != height)
    throw InputError("belief of " + std::to_string(rows.size()) + " rows, the map has " +
                     std::to_string(height));
  BeliefMap belief(width, height);
  for (int y = 0; y < height; ++y) {
    const std::string& row = rows[static_cast<std::size_t>(y)];
    if (static_cast<int>(row.size()) != width)
      throw InputError("belief row " + std::to_string(y) + " is not " + std::to_string(width) +
                       " cells wide");
    for (int x = 0; x < width; ++x) {
      const char ch = row[static_cast<std::size_t>(x)];
      if (ch != '?' && ch != '.' && ch != '@')
        throw InputError(std::string("belief cell '") + ch + "' is not one of ? . @");
      if (ch != '?') belief.observe(y * width + x, ch == '.' ? Belief::Free : Belief::Blocked);
    }
  }
  return belief;
}

}  // namespace mrp::explore
