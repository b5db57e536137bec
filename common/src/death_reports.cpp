#include "mrp/death_reports.hpp"

#include <algorithm>

namespace mrp {

bool DeathReports::record(RobotId reporter, const SeenOf& knowledge,
                          const std::vector<Cell>& cells) {
  auto [it, added] = by_reporter_.try_emplace(reporter);
  ReportedDeath& held = it->second;
  if (!added && held.knowledge == knowledge && held.cells == cells) return false;
  if (added || held.cells != cells) {
    if (!added) count(held.cells, -1);
    count(cells, +1);
    held.cells = cells;
  }
  held.knowledge = knowledge;
  return true;
}

bool DeathReports::erase(RobotId reporter) {
  const auto it = by_reporter_.find(reporter);
  if (it == by_reporter_.end()) return false;
  count(it->second.cells, -1);
  by_reporter_.erase(it);
  return true;
}

const ReportedDeath* DeathReports::find(RobotId reporter) const {
  const auto it = by_reporter_.find(reporter);
  return it == by_reporter_.end() ? nullptr : &it->second;
}

bool DeathReports::names(Cell c) const {
  return std::binary_search(cells_.begin(), cells_.end(), c);
}

void DeathReports::count(const std::vector<Cell>& cells, int delta) {
  std::vector<Cell> distinct = cells;  // a cell listed twice is named by one report
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  bool union_changed = false;
  for (const Cell c : distinct) {
    int& n = reports_naming_[c];
    union_changed |= (n == 0) != (n + delta == 0);
    n += delta;
    if (n == 0) reports_naming_.erase(c);
  }
  if (!union_changed) return;
  ++revision_;
  cells_.clear();
  for (const auto& [c, n] : reports_naming_)
    cells_.push_back(c);
}

}  // namespace mrp
