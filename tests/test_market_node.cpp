// The market protocol (mrp::MarketNode) over a simulated broadcast network that loses,
// duplicates and reorders messages, with robots that die: at the end every task has exactly one
// owner that every live robot agrees on, and no task is done twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <random>

#include "mrp/auction.hpp"
#include "mrp/hungarian.hpp"
#include "mrp/market_node.hpp"
#include "random_instances.hpp"

namespace mrp {
namespace {

struct Faults {
  double loss = 0.0;
  double duplicate = 0.0;
  std::int64_t max_delay_ms = 0;  // each copy is delayed uniformly in [1, 1 + max_delay]: reorders
};

struct Net {
  struct Flight {
    std::int64_t at;
    std::size_t to;
    MarketMessage m;
  };
  Grid grid;
  std::unique_ptr<DistanceCache> cache;
  std::unique_ptr<TaskCostModel> model;
  std::vector<RobotId> fleet;
  std::vector<Cell> starts;
  std::vector<Task> tasks;
  std::vector<std::unique_ptr<MarketNode>> nodes;
  std::vector<bool> alive;
  std::vector<Flight> flights;
  std::map<TaskId, int> done_count;
  Faults faults;
  std::mt19937_64 rng;
  std::int64_t now = 0;
  std::int64_t messages = 0;
  std::size_t never_completes = static_cast<std::size_t>(-1);

  Net(std::size_t robots, std::size_t task_count, std::uint64_t seed, Faults f,
      MarketOptions options = {}, int release_spread = 0)
      : faults(f), rng(seed) {
    grid = test::randomGrid(16, 16, 0.15, rng);
    cache = std::make_unique<DistanceCache>(grid);
    model = std::make_unique<TaskCostModel>(*cache);
    std::vector<Cell> free;
    for (Cell c = 0; c < grid.size(); ++c)
      if (grid.passable(c)) free.push_back(c);
    std::shuffle(free.begin(), free.end(), rng);
    std::size_t next = 0;
    for (std::size_t r = 0; r < robots; ++r) {
      fleet.push_back(static_cast<RobotId>(10 + r));
      starts.push_back(free[next++]);
    }
    for (std::size_t t = 0; t < task_count; ++t) {
      Task task;
      task.id = static_cast<TaskId>(100 + t);
      if (t % 3 == 2) task.pickup = free[next++];
      task.delivery = free[next++];
      task.release_tick = release_spread > 0 ? static_cast<int>(t) % release_spread : 0;
      tasks.push_back(task);
    }
    for (std::size_t r = 0; r < robots; ++r) {
      nodes.push_back(
          std::make_unique<MarketNode>(fleet[r], fleet, tasks, *model, starts[r], options));
      alive.push_back(true);
    }
  }

  void broadcast(std::size_t from, const std::vector<MarketMessage>& out) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const MarketMessage& m : out) {
      ++messages;
      for (std::size_t to = 0; to < nodes.size(); ++to) {
        if (to == from) continue;
        const int copies = 1 + (u(rng) < faults.duplicate ? 1 : 0);
        for (int c = 0; c < copies; ++c) {
          if (u(rng) < faults.loss) continue;
          const std::int64_t delay =
              1 + (faults.max_delay_ms > 0
                       ? std::uniform_int_distribution<std::int64_t>(0, faults.max_delay_ms)(rng)
                       : 0);
          flights.push_back({now + delay, to, m});
        }
      }
    }
  }

  /// Robot i reaches task t's cells: done, if it owns the task (markDone says so).
  void complete(std::size_t i, TaskId t) {
    const std::vector<MarketMessage> out = nodes[i]->markDone(t);
    if (!out.empty()) ++done_count[t];
    broadcast(i, out);
  }

  void kill(std::size_t r) {
    alive[r] = false;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (alive[i]) broadcast(i, nodes[i]->peerDead(fleet[r]));
  }

  /// One 5 ms step: deliver what is due (in random order), then let every live node act.
  /// complete_p: chance per step that a robot finishes the first task of its route.
  void step(int tick, double complete_p = 0.0) {
    now += 5;
    std::vector<Flight> due;
    std::vector<Flight> later;
    for (Flight& f : flights)
      (f.at <= now ? due : later).push_back(std::move(f));
    flights = std::move(later);
    std::shuffle(due.begin(), due.end(), rng);
    for (const Flight& f : due)
      if (alive[f.to]) broadcast(f.to, nodes[f.to]->handle(f.m, now));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!alive[i]) continue;
      broadcast(i, nodes[i]->poll(now, tick));
      if (complete_p > 0.0 && i != never_completes && !nodes[i]->route().empty() &&
          u(rng) < complete_p) {
        const TaskId t = nodes[i]->route().front().id;
        if (nodes[i]->mayComplete(t)) complete(i, t);
      }
    }
  }

  bool allQuiet() const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (alive[i] && !nodes[i]->quiet()) return false;
    return true;
  }

  /// Runs until every live node is quiet and nothing is in flight, then `settle_ms` more so
  /// that repeated records reach everyone; false if that takes longer than `limit_ms`.
  bool runToQuiet(std::int64_t limit_ms, std::int64_t settle_ms = 0, int tick = -1,
                  double complete_p = 0.0) {
    const std::int64_t end = now + limit_ms;
    while (now < end) {
      step(tick, complete_p);
      if (allQuiet() && flights.empty()) {
        const std::int64_t settle_end = now + settle_ms;
        while (now < settle_end)
          step(tick, complete_p);
        if (allQuiet()) return true;
      }
    }
    return false;
  }

  TaskCost totalCost() const {
    TaskCost sum = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (alive[i]) sum += nodes[i]->cost();
    return sum;
  }

  /// Every task not done has exactly one live owner holding it in its route, and every live
  /// robot's record of it names that owner.
  void expectOneOwnerEach() const {
    for (const Task& t : tasks) {
      int owners = 0;
      std::size_t owner = 0;
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (alive[i] && nodes[i]->owns(t.id)) ++owners, owner = i;
      }
      const bool done = done_count.count(t.id) > 0;
      EXPECT_EQ(owners, done ? 0 : 1) << "task " << t.id;
      if (owners != 1) continue;
      int in_route = 0;
      for (const Task& x : nodes[owner]->route())
        in_route += x.id == t.id;
      EXPECT_EQ(in_route, 1) << "task " << t.id;
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!alive[i]) continue;
        EXPECT_EQ(nodes[i]->record(t.id)->owner, fleet[owner])
            << "robot " << fleet[i] << " disagrees on task " << t.id;
      }
    }
  }

  /// Every live robot does its remaining tasks; then every task must be done exactly once.
  void finishAndExpectEachDoneOnce() {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!alive[i]) continue;
      const std::vector<Task> route = nodes[i]->route();
      for (const Task& t : route)
        complete(i, t.id);
    }
    for (int k = 0; k < 200; ++k)
      step(-1);
    for (const Task& t : tasks)
      EXPECT_EQ(done_count[t.id], 1) << "task " << t.id;
  }

  std::vector<std::size_t> initialOwnerIndex() const {
    std::vector<std::size_t> owner;
    for (std::size_t k = 0; k < tasks.size(); ++k)
      owner.push_back(k % fleet.size());
    return owner;
  }

  TaskCost initialCost() const {
    std::vector<std::vector<Task>> routes(fleet.size());
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      TaskBundle b(*model, starts[k % fleet.size()], routes[k % fleet.size()]);
      b.insert(tasks[k], b.insertion(tasks[k]).position);
      routes[k % fleet.size()] = b.route();
    }
    TaskCost sum = 0;
    for (std::size_t r = 0; r < fleet.size(); ++r)
      sum += model->routeCost(starts[r], routes[r]);
    return sum;
  }
};

TEST(MarketNode, WithoutFaultsEveryTaskEndsWithOneOwnerAndTheCostDrops) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Net net(5, 15, seed, {});
    ASSERT_TRUE(net.runToQuiet(120000)) << "seed " << seed;
    net.expectOneOwnerEach();
    const TaskCost initial = net.initialCost();
    EXPECT_LE(net.totalCost(), initial) << "seed " << seed;
    // The in-process simulator (one auction at a time) for comparison: the concurrent market
    // lands near it.
    const AuctionResult sim =
        simulateAuction(*net.cache, net.starts, net.tasks, net.initialOwnerIndex(), 0.5, {});
    EXPECT_LE(net.totalCost(), sim.total_cost * 3 / 2 + 2) << "seed " << seed;
    std::int64_t sold = 0;
    for (const auto& n : net.nodes) {
      sold += n->stats().sold;
    }
    EXPECT_GT(sold, 0) << "seed " << seed;
    net.finishAndExpectEachDoneOnce();
  }
}

TEST(MarketNode, SilentLosingBidsReachTheSameKindOfAllocationWithFarFewerBids) {
  // As over DDS: bids that cannot beat the price stay home, offers are not re-sent.
  MarketOptions silent;
  silent.silent_losing_bids = true;
  silent.resend_ms = 5 * silent.bid_timeout_ms;
  std::int64_t bids_loud = 0;
  std::int64_t bids_silent = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Net loud(8, 16, seed, {});
    Net quiet(8, 16, seed, {}, silent);
    ASSERT_TRUE(loud.runToQuiet(120000)) << "seed " << seed;
    ASSERT_TRUE(quiet.runToQuiet(600000)) << "seed " << seed;
    quiet.expectOneOwnerEach();
    EXPECT_LE(quiet.totalCost(), quiet.initialCost()) << "seed " << seed;
    const AuctionResult sim = simulateAuction(*quiet.cache, quiet.starts, quiet.tasks,
                                              quiet.initialOwnerIndex(), 0.5, {});
    EXPECT_LE(quiet.totalCost(), sim.total_cost * 3 / 2 + 2) << "seed " << seed;
    for (const auto& n : loud.nodes)
      bids_loud += n->stats().sent.count("bid") ? n->stats().sent.at("bid") : 0;
    for (const auto& n : quiet.nodes)
      bids_silent += n->stats().sent.count("bid") ? n->stats().sent.at("bid") : 0;
    quiet.finishAndExpectEachDoneOnce();
  }
  std::cout << "bids sent over 10 instances: " << bids_loud << " loud, " << bids_silent
            << " silent\n";
  EXPECT_LT(bids_silent * 4, bids_loud);
}

TEST(MarketNode, LossDuplicationAndReorderingStillGiveOneOwnerEach) {
  MarketOptions options;
  options.announce_ms = 400;  // the simulated network loses messages for good, unlike DDS
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Net net(5, 15, seed, {0.3, 0.3, 40}, options);
    ASSERT_TRUE(net.runToQuiet(600000, 2000)) << "seed " << seed;
    net.expectOneOwnerEach();
    EXPECT_LE(net.totalCost(), net.initialCost()) << "seed " << seed;
    net.finishAndExpectEachDoneOnce();
  }
}

// A robot that dies right after finishing a task, before its Done record got out, cannot be
// told from one that did not finish it: its survivors do the task again. Over DDS on one host
// the record leaves within a millisecond; here, with a lossless network the victim also
// completes tasks, with a lossy one it does not (docs/market.md, limitations).
TEST(MarketNode, DeadOwnersTasksAreReclaimedAndDoneOnceBySurvivors) {
  MarketOptions options;
  options.announce_ms = 400;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const std::size_t victim : {std::size_t{0}, std::size_t{2}}) {
      for (const bool lossy : {false, true}) {
        Net net(5, 15, seed, lossy ? Faults{0.2, 0.1, 20} : Faults{0.0, 0.1, 20}, options);
        if (lossy) net.never_completes = victim;
        // Die in the middle of the market, while tasks are being completed.
        for (int k = 0; k < 60; ++k)
          net.step(0, 0.01);
        net.kill(victim);
        ASSERT_TRUE(net.runToQuiet(600000, 2000, 0, 0.002)) << "seed " << seed;
        net.expectOneOwnerEach();
        for (const Task& t : net.tasks) {
          if (net.done_count.count(t.id)) continue;
          EXPECT_NE(net.nodes[1]->record(t.id)->owner, net.fleet[victim]) << "task " << t.id;
        }
        net.finishAndExpectEachDoneOnce();
      }
    }
  }
}

TEST(MarketNode, TasksReleasedLaterAreAuctionedWhenReleased) {
  Net net(4, 12, 7, {}, {}, 3);  // release ticks 0, 1, 2
  ASSERT_TRUE(net.runToQuiet(60000, 0, 0));
  std::size_t held = 0;
  for (const auto& n : net.nodes)
    held += n->route().size();
  EXPECT_EQ(held, 4u);  // only the tasks released at tick 0
  ASSERT_TRUE(net.runToQuiet(60000, 0, 2));
  held = 0;
  for (const auto& n : net.nodes)
    held += n->route().size();
  EXPECT_EQ(held, 12u);
  net.expectOneOwnerEach();
}

TEST(MarketNode, AsManyTasksAsRobotsComparedWithTheHungarianOptimum) {
  double worst = 0.0;
  double mean = 0.0;
  double sim_mean = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Net net(6, 6, seed, {});
    ASSERT_TRUE(net.runToQuiet(60000));
    net.expectOneOwnerEach();
    std::vector<std::vector<std::int64_t>> cost(6, std::vector<std::int64_t>(6));
    for (std::size_t r = 0; r < 6; ++r)
      for (std::size_t t = 0; t < 6; ++t)
        cost[r][t] = net.model->routeCost(net.starts[r], std::span(&net.tasks[t], 1));
    const std::int64_t optimum = solveAssignment(cost).total_cost;
    // Without a capacity a robot may take two tasks, so the market can even beat the
    // one-task-per-robot optimum; it must not be far above it.
    const double ratio = static_cast<double>(net.totalCost()) / static_cast<double>(optimum);
    const AuctionResult sim =
        simulateAuction(*net.cache, net.starts, net.tasks, net.initialOwnerIndex(), 0.5, {});
    sim_mean += static_cast<double>(sim.total_cost) / static_cast<double>(optimum) / 10.0;
    worst = std::max(worst, ratio);
    mean += ratio / 10.0;
    EXPECT_LE(net.totalCost(), net.initialCost());
  }
  // Single-task trades stop in local optima (test_market: swaps and chains are what close the
  // gap); this bounds how far, on these instances.
  EXPECT_LE(worst, 2.0);
  std::cout << "market / Hungarian over 10 instances: mean " << mean << ", worst " << worst << "\n";
}

TEST(MarketNode, AnOrphanOnlySomeSurvivorsKnowOfIsReclaimedAfterTheGrace) {
  // Robot 12 accepts task 101 from its owner 11 and dies; its Accept reached 11 but not 10, the
  // lowest live id, which therefore sees no orphan. 11 must not wait for 10 for ever.
  MarketOptions options;
  options.orphan_grace_ms = 500;
  Net net(3, 3, 1, {}, options);
  MarketNode& lowest = *net.nodes[0];
  MarketNode& seller = *net.nodes[1];
  MarketMessage accept;
  accept.kind = MarketMsgKind::Ownership;
  accept.task = 101;
  accept.sender = 12;
  accept.record = {2, RecordKind::Accept, 12};
  const std::uint64_t records_before = seller.recordVersion();
  seller.handle(accept, 0);
  EXPECT_NE(seller.recordVersion(), records_before);
  net.alive[2] = false;
  net.broadcast(0, lowest.peerDead(12));      // reclaims 102, which 12 had from the start
  EXPECT_TRUE(seller.peerDead(12).empty());   // not the lowest: no reclaim yet
  EXPECT_EQ(lowest.record(101)->owner, 11u);  // and 10 believes 11 has it
  EXPECT_FALSE(seller.owns(101));
  ASSERT_TRUE(net.runToQuiet(10000, 1000));
  EXPECT_TRUE(seller.owns(101));
  EXPECT_EQ(lowest.record(101)->owner, 11u);
  EXPECT_EQ(*seller.record(101), (OwnershipRecord{3, RecordKind::Reclaim, 11}));
  EXPECT_EQ(seller.stats().reclaimed, 1);
  net.expectOneOwnerEach();
  net.finishAndExpectEachDoneOnce();
}

TEST(MarketNode, RejectsImplausibleAndStaleMessagesAndAnswersDuplicatesAlike) {
  Net net(3, 3, 1, {});
  MarketNode& b = *net.nodes[1];  // robot 11; task 100 starts with robot 10
  const auto count = [&](const std::string& why) {
    const auto it = b.stats().rejected.find(why);
    return it == b.stats().rejected.end() ? 0 : it->second;
  };
  MarketMessage m;
  m.kind = MarketMsgKind::Offer;
  m.task = 999;
  m.sender = 10;
  m.record = {1, RecordKind::Initial, 10};
  b.handle(m, 0);
  EXPECT_EQ(count("unknown task id"), 1);
  m.task = 100;
  m.sender = 77;
  b.handle(m, 0);
  EXPECT_EQ(count("unknown robot id"), 1);
  m.sender = 12;  // offering robot 10's task
  b.handle(m, 0);
  EXPECT_EQ(count("offer or award not from the owner"), 1);
  m.sender = 10;
  m.record.epoch = 5000;
  b.handle(m, 0);
  EXPECT_EQ(count("implausible epoch"), 1);
  m.record.epoch = 0;
  b.handle(m, 0);
  EXPECT_EQ(count("epoch 0"), 1);

  // A real award to b: accepted with epoch 2; a duplicate gets the same answer; a stale award
  // of the same epoch from the old owner cannot take the task back.
  b.poll(0, 0);
  m.kind = MarketMsgKind::Award;
  m.record = {1, RecordKind::Initial, 10};
  m.to = 11;
  m.amount = 1e6;
  const auto first = b.handle(m, 0);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].kind, MarketMsgKind::Ownership);
  EXPECT_EQ(first[0].record, (OwnershipRecord{2, RecordKind::Accept, 11}));
  const auto again = b.handle(m, 0);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].record, first[0].record);
  EXPECT_TRUE(b.owns(100));
  m.kind = MarketMsgKind::Ownership;
  m.record = {1, RecordKind::Initial, 10};
  b.handle(m, 0);
  EXPECT_EQ(count("stale epoch"), 1);
  EXPECT_TRUE(b.owns(100));
  // Robot 12 offers a task it got at epoch 3: the offer proves it, b no longer owns it.
  m.kind = MarketMsgKind::Offer;
  m.sender = 12;
  m.record = {3, RecordKind::Accept, 12};
  const auto bid = b.handle(m, 0);
  EXPECT_FALSE(b.owns(100));
  ASSERT_EQ(bid.size(), 1u);
  EXPECT_EQ(bid[0].kind, MarketMsgKind::Bid);
}

TEST(MarketNode, RecordOrderIsATotalOrderEveryoneAgreesOn) {
  const OwnershipRecord a{3, RecordKind::Accept, 5};
  const OwnershipRecord r{3, RecordKind::Reclaim, 1};
  const OwnershipRecord d{3, RecordKind::Done, 9};
  const OwnershipRecord r2{3, RecordKind::Reclaim, 2};
  EXPECT_TRUE(supersedes(a, r));
  EXPECT_TRUE(supersedes(d, a));
  EXPECT_TRUE(supersedes(r, r2));
  EXPECT_FALSE(supersedes(r2, r));
  EXPECT_TRUE(supersedes(OwnershipRecord{4, RecordKind::Initial, 9}, d));
  EXPECT_FALSE(supersedes(a, a));
}

}  // namespace
}  // namespace mrp
