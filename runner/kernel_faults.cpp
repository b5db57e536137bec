#include "kernel_faults.hpp"

#include "mrp/logging.hpp"
#include "mrp/partition.hpp"

namespace mrp::runner {

KernelFaults::KernelFaults(const ResolvedRun& run, TestHosts& hosts) : run_(run), hosts_(hosts) {
  for (const RobotSettings& r : run.settings.robots) {
    applied_[r.id] = {};
    if (r.loss > 0.0) hosts_.setRules(r.id, r.loss, {});
  }
}

std::vector<std::string> KernelFaults::cutOff(RobotId robot, int tick) const {
  std::vector<std::string> out;
  for (const RobotSettings& other : run_.settings.robots) {
    // The scenario's partitions, and --comm-off's: every robot apart from every other one.
    if (other.id != robot &&
        (run_.settings.comm_off || partitioned(run_.settings.partitions, robot, other.id, tick)))
      out.push_back(hosts_.plan().addressOf(other.id));
  }
  return out;
}

void KernelFaults::at(int tick) {
  if (tick == last_tick_) return;
  last_tick_ = tick;
  for (const RobotSettings& r : run_.settings.robots) {
    std::vector<std::string> cut = cutOff(r.id, tick);
    if (cut != applied_[r.id]) {
      hosts_.setRules(r.id, r.loss, cut);
      spdlog::info("robot {}'s host: {} addresses cut off from tick {}", r.id, cut.size(), tick);
      applied_[r.id] = std::move(cut);
      ++rule_changes_;
    }
  }
  for (const LinkCut& c : run_.link_cuts) {
    const bool down = tick >= c.from_tick && tick < c.to_tick;
    if (down == (links_down_.count(c.robot) > 0)) continue;
    hosts_.setLink(c.robot, !down);
    spdlog::info("robot {}'s link {} at tick {}", c.robot, down ? "cut" : "restored", tick);
    if (down)
      links_down_.insert(c.robot);
    else
      links_down_.erase(c.robot);
    ++link_changes_;
  }
}

nlohmann::json KernelFaults::report() const {
  return {
      {"rule_changes", rule_changes_}, {"link_changes", link_changes_}, {"udp", hosts_.counters()}};
}

}  // namespace mrp::runner
