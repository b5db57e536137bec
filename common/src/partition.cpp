#include "mrp/partition.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "mrp/input_error.hpp"

namespace mrp {

namespace {

int groupOf(const PartitionFault& p, RobotId id) {
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    if (std::find(p.groups[g].begin(), p.groups[g].end(), id) != p.groups[g].end())
      return static_cast<int>(g);
  }
  return -1;
}

}  // namespace

bool partitioned(const std::vector<PartitionFault>& partitions, RobotId a, RobotId b, int tick) {
  for (const PartitionFault& p : partitions) {
    if (tick < p.from_tick || tick > p.to_tick) continue;
    const int ga = groupOf(p, a);
    const int gb = groupOf(p, b);
    if (ga >= 0 && gb >= 0 && ga != gb) return true;
  }
  return false;
}

PartitionFault parsePartition(const std::string& text, const Scenario& scenario) {
  const auto fail = [&](const std::string& why) {
    throw InputError("--partition '" + text + "': " + why +
                     " (expected GROUP/GROUP[/...]:FROM_TICK:TO_TICK, GROUP = id,id,...)");
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) fail("no tick range");
  PartitionFault fault;
  char sep = 0;
  std::istringstream ticks(text.substr(colon + 1));
  if (!(ticks >> fault.from_tick >> sep >> fault.to_tick) || sep != ':' || !ticks.eof())
    fail("bad tick range");
  if (fault.from_tick < 0 || fault.from_tick > fault.to_tick)
    fail("need 0 <= FROM_TICK <= TO_TICK");
  std::set<RobotId> used;
  std::istringstream groups(text.substr(0, colon));
  for (std::string group; std::getline(groups, group, '/');) {
    std::vector<RobotId> members;
    std::istringstream ids(group);
    for (std::string id_text; std::getline(ids, id_text, ',');) {
      std::size_t end = 0;
      unsigned long id = 0;
      try {
        id = std::stoul(id_text, &end);
      } catch (const std::exception&) {
        end = 0;
      }
      if (end == 0 || end != id_text.size()) fail("'" + id_text + "' is not a robot id");
      if (scenario.indexOf(static_cast<RobotId>(id)) < 0)
        fail("no robot " + id_text + " in the scenario");
      if (!used.insert(static_cast<RobotId>(id)).second)
        fail("robot " + id_text + " in two groups");
      members.push_back(static_cast<RobotId>(id));
    }
    if (members.empty()) fail("empty group");
    fault.groups.push_back(std::move(members));
  }
  if (fault.groups.size() < 2) fail("a partition needs at least two groups");
  return fault;
}

}  // namespace mrp
