#include "mrp/team/leader_election.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrp::team {

LeaderElection::LeaderElection(std::vector<RobotId> line, RobotId self)
    : line_(std::move(line)), self_(self) {
  if (!inLine(self_)) throw std::invalid_argument("a voter must be in its team's line");
  quorum_.fleet_size = line_.size();
  quorum_.smallest = *std::min_element(line_.begin(), line_.end());
}

bool LeaderElection::inLine(RobotId id) const {
  return std::find(line_.begin(), line_.end(), id) != line_.end();
}

void LeaderElection::believeDead(RobotId id) {
  if (inLine(id) && id != self_) dead_.insert(id);
}

void LeaderElection::receive(const TeamVote& v) {
  if (v.team != line_.front() || v.voter == self_ || !inLine(v.voter) || !inLine(v.candidate))
    return;
  votes_[v.voter] = v.candidate;
}

TeamVote LeaderElection::vote() const {
  for (const RobotId id : line_)
    if (!dead_.count(id)) return {self_, line_.front(), id};
  return {self_, line_.front(), self_};  // unreachable: we are alive
}

std::optional<RobotId> LeaderElection::elected() const {
  std::map<RobotId, std::vector<RobotId>> voters;  // candidate -> its live voters
  voters[vote().candidate].push_back(self_);
  for (const auto& [voter, candidate] : votes_)
    if (!dead_.count(voter) && !dead_.count(candidate)) voters[candidate].push_back(voter);
  for (const auto& [candidate, who] : voters) {
    const bool with_smallest = std::find(who.begin(), who.end(), *quorum_.smallest) != who.end();
    if (quorum_.heldBy(who.size(), with_smallest)) return candidate;
  }
  return std::nullopt;
}

}  // namespace mrp::team
