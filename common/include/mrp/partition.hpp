// Partitions (fault injection): groups of robots that cannot hear each other for a while.
#pragma once

#include <string>
#include <vector>

#include "mrp/scenario.hpp"

namespace mrp {

/// True if robots `a` and `b` are in different groups of a partition in force at `tick`.
/// Robots in no group of a partition hear everyone.
bool partitioned(const std::vector<PartitionFault>& partitions, RobotId a, RobotId b, int tick);

/// Parses the command-line form "1,2,3/4,5:FROM:TO" (groups separated by '/'). Throws
/// InputError with a one-line message on anything else, or on ids not in `scenario`.
PartitionFault parsePartition(const std::string& text, const Scenario& scenario);

}  // namespace mrp
