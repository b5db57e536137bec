#include "mrp/fleet_view.hpp"

#include <algorithm>
#include <limits>

namespace mrp {

const SeenOf* SeenList::find(RobotId id) const {
  const auto it = std::lower_bound(entries.begin(), entries.end(), id,
                                   [](const auto& e, RobotId r) { return e.first < r; });
  return it != entries.end() && it->first == id ? &it->second : nullptr;
}

void PeerView::setSeen(std::vector<std::pair<RobotId, SeenOf>> entries) {
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  auto list = std::make_shared<SeenList>();
  list->entries = std::move(entries);
  seen = std::move(list);
}

std::vector<Cell> PeerView::deadCells() const {
  std::vector<Cell> cells = deadCellsFromOurNews();
  for (const Cell c : reported_dead.cells())
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  return cells;
}

namespace {

// Calls `visit` on each cell where a dead robot may be by our own news, until it returns true.
template <class Visit>
bool anyCellFromOurNews(const PeerView& p, Visit&& visit) {
  if (p.cell != kNoCell && visit(p.cell)) return true;
  for (const auto& [version, plan] : p.candidatePlans()) {
    const std::vector<Cell>& cells = plan.cells;
    const int from = version == p.executing_version ? std::max(p.step_index, 0) : 0;
    const int to = std::min(from + kUnconfirmedSteps + 1, static_cast<int>(cells.size()) - 1);
    for (int k = from; k <= to; ++k)
      if (visit(cells[static_cast<std::size_t>(k)])) return true;
  }
  return false;
}

}  // namespace

bool PeerView::mayBeDeadAt(Cell c) const {
  return c != kNoCell &&
         (reported_dead.names(c) || anyCellFromOurNews(*this, [c](Cell at) { return at == c; }));
}

std::vector<Cell> PeerView::deadCellsFromOurNews() const {
  std::vector<Cell> cells;
  anyCellFromOurNews(*this, [&](Cell c) {
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
    return false;
  });
  return cells;
}

std::uint64_t basisEntryFingerprint(RobotId robot, std::uint32_t version) {
  // splitmix64 of the pair.
  std::uint64_t z = (static_cast<std::uint64_t>(robot) << 32 | version) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

bool plansAboveAreFinal(const std::vector<const PeerView*>& peers, const PriorityKey& below) {
  std::vector<const PeerView*> above;
  for (const PeerView* p : peers) {
    if (p->priority < below) above.push_back(p);
  }
  std::sort(above.begin(), above.end(),
            [](const PeerView* a, const PeerView* b) { return a->priority < b->priority; });
  return plansAboveAreFinalInOrder(above);
}

bool plansAboveAreFinalInOrder(const std::vector<const PeerView*>& above) {
  std::uint64_t fingerprint = 0;
  std::size_t count = 0;
  for (const PeerView* p : above) {
    if (!p->alive || p->plans.empty()) continue;
    if (p->reported_latest_version > p->latestVersion()) return false;  // a newer one is coming
    // A joint plan was solved with the plans it replaced above it: they change with it.
    const bool basis_current =
        p->latest_basis_size == count && p->latest_basis_fingerprint == fingerprint;
    if (!basis_current && !p->latest_joint) return false;
    fingerprint += basisEntryFingerprint(p->id, p->latestVersion());
    ++count;
  }
  return true;
}

const char* toString(WaitReason reason) {
  switch (reason) {
    case WaitReason::None:
      return "none";
    case WaitReason::Occupied:
      return "occupied";
    case WaitReason::Precedence:
      return "planned there before us";
    case WaitReason::DeadCell:
      return "where a dead robot may be";
    case WaitReason::Unconfirmed:
      return "progress not confirmed";
    case WaitReason::NoQuorum:
      return "no quorum";
    case WaitReason::Late:
      return "late: the tick was over";
    case WaitReason::Acknowledging:
      return "new plan not yet acknowledged";
    case WaitReason::NoPlan:
      return "no plan";
    case WaitReason::Frozen:
      return "held still for a joint repair";
    case WaitReason::PlanUnknown:
      return "its plan not yet received";
    case WaitReason::NoView:
      return "no view of the team robots yet";
  }
  return "unknown";
}

std::optional<MoveBlock> moveBlockedBy(const OwnPlan& own, int step,
                                       const std::vector<const PeerView*>& peers) {
  const Cell target = own.path.cells[static_cast<std::size_t>(step)];
  const int my_start = own.path.first_tick + step;
  for (const PeerView* peer : peers) {
    if (peer->cell == target) return MoveBlock{peer->id, WaitReason::Occupied};
    if (!peer->alive) {
      if (peer->mayBeDeadAt(target)) return MoveBlock{peer->id, WaitReason::DeadCell};
      continue;  // its remaining plan will never be executed
    }
    // It switched without our acknowledgement (it had not heard us yet: we joined late).
    if (peer->executesUnknownPlan()) return MoveBlock{peer->id, WaitReason::PlanUnknown};
    // Only visits that start by our move and are not finished can come first: in a plan it
    // follows, from the step it reports on; in a newer one, from its start. Robots run near
    // their plans' times, so this window is a few steps of each plan, not the whole of it.
    for (const auto& [version, plan] : peer->candidatePlans()) {
      const bool executing = version == peer->executing_version;
      const int n = static_cast<int>(plan.cells.size());
      if (n == 0) continue;
      // (A visit under way started earlier than the step it reports, but the robot is in the
      // target then: occupied, above. A step past the end stays in the last cell for ever.)
      int from = executing ? std::clamp(peer->step_index, 0, n - 1) : 0;
      if (executing && peer->step_index > n - 1) {
        while (from > 0 && plan.cells[static_cast<std::size_t>(from - 1)] == plan.cells.back())
          --from;
      }
      const int to = std::min(n - 1, my_start - plan.first_tick);
      for (int k = from; k <= to; ++k) {
        if (plan.cells[static_cast<std::size_t>(k)] != target) continue;
        const int their_start = plan.first_tick + k;
        const bool theirs_first =
            their_start < my_start || (their_start == my_start && peer->priority < own.priority);
        if (theirs_first) return MoveBlock{peer->id, WaitReason::Precedence};
        break;  // later steps start later still
      }
    }
  }
  return std::nullopt;
}

std::optional<MoveBlock> progressUnconfirmed(const OwnPlan& own, int step,
                                             const std::vector<const PeerView*>& peers,
                                             const Quorum& quorum) {
  std::size_t heard = 1;  // us
  bool with_smallest = quorum.isSmallest(own.id);
  for (const PeerView* peer : peers) {
    if (!peer->alive || !peer->has_state) continue;
    ++heard;
    with_smallest = with_smallest || quorum.isSmallest(peer->id);
    const SeenOf* seen = peer->seenOf(own.id);
    // A peer that holds our plan but has not yet seen us execute it takes us to be in its
    // first steps (PeerView::deadCells): as if it had confirmed step 0.
    const bool held = seen != nullptr && seen->executing_version < own.version &&
                      seen->plan_version >= own.version;
    const bool executing = seen != nullptr && seen->executing_version == own.version;
    if (!(held || executing) || (executing ? seen->step_index : 0) < step - 1 - kUnconfirmedSteps)
      return MoveBlock{peer->id, WaitReason::Unconfirmed};
  }
  if (!quorum.heldBy(heard, with_smallest)) return MoveBlock{0, WaitReason::NoQuorum};
  return std::nullopt;
}

}  // namespace mrp
