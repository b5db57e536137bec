#include "mrp/pibt.hpp"

#include <algorithm>

namespace mrp {

Pibt::Pibt(const Grid& grid, std::vector<const DistanceTable*> to_goal, std::uint64_t seed,
           bool swap, const SpaceUtilization* guide)
    : grid_(grid),
      to_goal_(std::move(to_goal)),
      rng_(seed),
      swap_(swap),
      guide_(guide),
      occupied_now_(static_cast<std::size_t>(grid.size()), kNoAgent),
      occupied_next_(static_cast<std::size_t>(grid.size()), kNoAgent),
      tie_break_(static_cast<std::size_t>(grid.size()), 0.0f),
      candidates_(to_goal_.size()) {}

bool Pibt::next(const Config& from, Config& next, const std::vector<int>& order) {
  const int n = static_cast<int>(from.size());
  bool ok = true;
  for (int i = 0; i < n; ++i)
    occupied_now_[static_cast<std::size_t>(from[static_cast<std::size_t>(i)])] = i;
  for (int i = 0; i < n && ok; ++i) {
    const Cell to = next[static_cast<std::size_t>(i)];
    if (to == kNoCell) continue;
    // The constraints themselves must not collide or swap.
    const int j = occupied_now_[static_cast<std::size_t>(to)];
    ok = occupied_next_[static_cast<std::size_t>(to)] == kNoAgent &&
         !(j != kNoAgent && j != i &&
           next[static_cast<std::size_t>(j)] == from[static_cast<std::size_t>(i)]);
    if (ok) occupied_next_[static_cast<std::size_t>(to)] = i;
  }
  for (const int i : order) {
    if (!ok) break;
    if (next[static_cast<std::size_t>(i)] == kNoCell) ok = plan(i, from, next);
  }
  for (int i = 0; i < n; ++i) {
    occupied_now_[static_cast<std::size_t>(from[static_cast<std::size_t>(i)])] = kNoAgent;
    const Cell to = next[static_cast<std::size_t>(i)];
    if (to != kNoCell) occupied_next_[static_cast<std::size_t>(to)] = kNoAgent;
  }
  return ok;
}

bool Pibt::plan(int i, const Config& from, Config& next) {
  const auto ii = static_cast<std::size_t>(i);
  const Cell at = from[ii];
  const auto neighbours = grid_.neighbours(at);
  const std::size_t k_max = neighbours.size() + 1;
  auto& choices = candidates_[ii];
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    choices[k] = neighbours[k];
    tie_break_[static_cast<std::size_t>(neighbours[k])] =
        std::uniform_real_distribution<float>(0.0f, 0.5f)(rng_);
  }
  choices[neighbours.size()] = at;
  tie_break_[static_cast<std::size_t>(at)] =
      std::uniform_real_distribution<float>(0.0f, 0.5f)(rng_);
  const Cell preferred = guide_ != nullptr ? guide_->next(i, at) : kNoCell;
  std::sort(choices.begin(), choices.begin() + static_cast<std::ptrdiff_t>(k_max),
            [&](Cell a, Cell b) {
              if (a == preferred || b == preferred) return a == preferred && b != preferred;
              return static_cast<float>(distance(i, a)) + tie_break_[static_cast<std::size_t>(a)] <
                     static_cast<float>(distance(i, b)) + tie_break_[static_cast<std::size_t>(b)];
            });
  // A needed swap: i steps back first (its choices reversed) and pulls the partner after it.
  const int partner = swap_ ? swapPartner(i, from, next) : kNoAgent;
  if (partner != kNoAgent)
    std::reverse(choices.begin(), choices.begin() + static_cast<std::ptrdiff_t>(k_max));
  for (std::size_t k = 0; k < k_max; ++k) {
    const Cell u = choices[k];
    if (occupied_next_[static_cast<std::size_t>(u)] != kNoAgent) continue;
    const int j = occupied_now_[static_cast<std::size_t>(u)];
    if (j != kNoAgent && next[static_cast<std::size_t>(j)] == at) continue;  // a swap
    occupied_next_[static_cast<std::size_t>(u)] = i;
    next[ii] = u;
    // Priority inheritance: j must leave u first; if it cannot, try the next choice.
    if (j != kNoAgent && u != at && next[static_cast<std::size_t>(j)] == kNoCell &&
        !plan(j, from, next)) {
      continue;
    }
    if (k == 0 && partner != kNoAgent && next[static_cast<std::size_t>(partner)] == kNoCell &&
        occupied_next_[static_cast<std::size_t>(at)] == kNoAgent) {
      occupied_next_[static_cast<std::size_t>(at)] = partner;
      next[static_cast<std::size_t>(partner)] = at;
    }
    return true;
  }
  occupied_next_[static_cast<std::size_t>(at)] = i;  // stays, and the caller fails
  next[ii] = at;
  return false;
}

int Pibt::passages(Cell at, Cell except, Cell& last) const {
  int n = 0;
  for (const Cell u : grid_.neighbours(at)) {
    const int k = occupied_now_[static_cast<std::size_t>(u)];
    const bool parked_in_dead_end =
        grid_.neighbours(u).size() == 1 && k != kNoAgent && distance(k, u) == 0;
    if (u == except || parked_in_dead_end) continue;
    ++n;
    last = u;
  }
  return n;
}

bool Pibt::swapRequired(int pusher, int puller, Cell pusher_at, Cell puller_at) const {
  // Walk the pusher forward along a chain where the puller cannot step aside.
  Cell p = pusher_at;
  Cell q = puller_at;
  while (distance(pusher, q) < distance(pusher, p)) {
    Cell next = kNoCell;
    const int n = passages(q, p, next);
    if (n >= 2) return false;  // the puller can step aside at q
    if (n == 0) break;
    p = q;
    q = next;
  }
  return distance(puller, p) < distance(puller, q) &&
         (distance(pusher, p) == 0 || distance(pusher, q) < distance(pusher, p));
}

bool Pibt::swapPossible(Cell pusher_at, Cell puller_at) const {
  // Pull back along the chain until there is room to let the other pass.
  Cell p = pusher_at;
  Cell q = puller_at;
  while (q != pusher_at) {
    Cell next = kNoCell;
    const int n = passages(q, p, next);
    if (n >= 2) return true;
    if (n == 0) return false;
    p = q;
    q = next;
  }
  return false;
}

int Pibt::swapPartner(int i, const Config& from, const Config& next) const {
  const auto ii = static_cast<std::size_t>(i);
  const Cell best = candidates_[ii][0];
  const int j = occupied_now_[static_cast<std::size_t>(best)];
  if (j != kNoAgent && j != i && next[static_cast<std::size_t>(j)] == kNoCell &&
      swapRequired(i, j, from[ii], from[static_cast<std::size_t>(j)]) &&
      swapPossible(from[static_cast<std::size_t>(j)], from[ii])) {
    return j;
  }
  // Clearing: a neighbour that would have to swap with i one step ahead.
  if (best != from[ii]) {
    for (const Cell u : grid_.neighbours(from[ii])) {
      const int k = occupied_now_[static_cast<std::size_t>(u)];
      if (k != kNoAgent && best != from[static_cast<std::size_t>(k)] &&
          swapRequired(k, i, from[ii], best) && swapPossible(best, from[ii])) {
        return k;
      }
    }
  }
  return kNoAgent;
}

}  // namespace mrp
