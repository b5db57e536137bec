// The dead reports other robots made about one robot (docs/design.md section 6).
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/seen_of.hpp"

namespace mrp {

/// Where another robot believes a robot it declared dead may be (its dead report).
struct ReportedDeath {
  SeenOf knowledge;  // what the reporter had received of the dead robot
  std::vector<Cell> cells;
};

/// The latest dead report of each reporter about one robot, and the union of their cells. The
/// union is read on every move check of every robot, so it is kept up to date as reports come
/// (a count per cell) instead of merged on each read, which cost reporters x cells per read.
class DeathReports {
 public:
  /// Replaces the reporter's previous report. False if it said the same already (no copy made:
  /// a fleet resends its whole list on each death, so most entries are repeats).
  bool record(RobotId reporter, const SeenOf& knowledge, const std::vector<Cell>& cells);
  /// True if the reporter had a report.
  bool erase(RobotId reporter);
  const ReportedDeath* find(RobotId reporter) const;
  bool empty() const { return by_reporter_.empty(); }
  /// Every cell some report names, once each, in increasing order.
  const std::vector<Cell>& cells() const { return cells_; }
  bool names(Cell c) const;
  /// Changes whenever cells() does.
  std::uint64_t revision() const { return revision_; }

 private:
  void count(const std::vector<Cell>& cells, int delta);

  std::map<RobotId, ReportedDeath> by_reporter_;
  std::map<Cell, int> reports_naming_;
  std::vector<Cell> cells_;
  std::uint64_t revision_ = 0;
};

}  // namespace mrp
