#include "mrp/death_reports.hpp"

#include <algorithm>

namespace mrp {

void DeathReports::record(RobotId reporter, ReportedDeath report) {
  auto [it, added] = by_reporter_.try_emplace(reporter);
  if (added || it->second.cells != report.cells) {
    if (!added) count(it->second.cells, -1);
    count(report.cells, +1);
  }
  it->second = std::move(report);
}

void DeathReports::erase(RobotId reporter) {
  const auto it = by_reporter_.find(reporter);
  if (it == by_reporter_.end()) return;
  count(it->second.cells, -1);
  by_reporter_.erase(it);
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
