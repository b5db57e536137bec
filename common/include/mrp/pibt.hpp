// PIBT: Priority Inheritance with Backtracking (Okumura, Machida, Défago and Tamura, AIJ 2022),
// as LaCAM's configuration generator (Okumura, AAAI 2023): given where every agent is now and
// where some agents must be next, it picks the next cell of every other agent, in priority
// order, each as close to its goal as it can. An agent that wants a cell another agent occupies
// lends that agent its priority, and the other must move away first (or the first one tries
// its next choice). With the swap emulation of LaCAM* (Okumura, IJCAI 2023, after
// push-and-swap), two agents that must pass each other where only one fits swap their roles.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "mrp/distance_table.hpp"
#include "mrp/grid.hpp"
#include "mrp/space_utilization.hpp"

namespace mrp {

/// One agent's place in every configuration: agent i is at config[i].
using Config = std::vector<Cell>;

class Pibt {
 public:
  /// `to_goal[i]` gives the distances to agent i's goal; with `guide`, an agent on its SUO path
  /// prefers that path's next cell. All must outlive the generator.
  Pibt(const Grid& grid, std::vector<const DistanceTable*> to_goal, std::uint64_t seed,
       bool swap = true, const SpaceUtilization* guide = nullptr);

  /// Fills the cells of `next` that are kNoCell (the others are constraints) with a successor
  /// of `from`: no two agents in one cell, no two agents swapping cells, each move to a
  /// neighbour or a wait. Agents are planned in `order` (highest priority first). False if the
  /// constraints clash or an agent finds no cell; `next` is then partly filled.
  bool next(const Config& from, Config& next, const std::vector<int>& order);

 private:
  static constexpr int kNoAgent = -1;
  bool plan(int i, const Config& from, Config& next);
  /// The agent to swap with, if agent i's best move needs a swap that is possible.
  int swapPartner(int i, const Config& from, const Config& next) const;
  bool swapRequired(int pusher, int puller, Cell pusher_at, Cell puller_at) const;
  bool swapPossible(Cell pusher_at, Cell puller_at) const;
  int distance(int agent, Cell c) const { return to_goal_[static_cast<std::size_t>(agent)]->at(c); }
  /// Neighbours that count for a swap: not `except`, and not a dead end holding an agent that
  /// is at its goal there (it need not move).
  int passages(Cell at, Cell except, Cell& last) const;

  const Grid& grid_;
  std::vector<const DistanceTable*> to_goal_;
  std::mt19937_64 rng_;
  bool swap_;
  const SpaceUtilization* guide_;
  std::vector<int> occupied_now_;                // per cell, the agent there now
  std::vector<int> occupied_next_;               // per cell, the agent there next
  std::vector<float> tie_break_;                 // per cell, random, redrawn for each choice
  std::vector<std::array<Cell, 5>> candidates_;  // per agent, its choices in order
};

}  // namespace mrp
