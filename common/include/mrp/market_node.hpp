// One robot's side of the task market of docs/design.md section 5, as a pure state machine:
// messages in, messages to send out, no DDS and no clock of its own (the caller passes the time).
// The agent (robot_agent/market_agent.cpp) carries the messages over DDS; the unit tests carry
// them over a simulated network that loses, duplicates and reorders them.
//
// Protocol (docs/market.md): every task has an ownership record (epoch, kind, owner). All robots
// start from the same allocation, derived from the scenario (tasks[k] to fleet[k mod N], epoch
// 1). An owner auctions its released tasks one at a time (Offer at its removal saving minus
// epsilon); every other robot answers with a Bid (marginal insertion cost plus epsilon, or none);
// when every live peer has bid, or after a timeout, the lowest bid strictly below the price gets
// an Award. The winner answers with an Ownership record of epoch + 1 (it accepts, and now owns
// the task) or a Decline. Only the owner of epoch e can award at e and only the awardee can
// create e + 1 from that award, so a stale or duplicated message never makes a second owner.
// A dead robot's tasks are reclaimed at epoch + 1 by the lowest-id live robot, which auctions
// them again. Records are ordered by epoch, then kind (Done > Accept > Reclaim > Initial), then
// the smaller owner id, so every robot settles on the same owner whatever order records came in.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mrp/instance.hpp"
#include "mrp/task.hpp"
#include "mrp/task_sequence.hpp"

namespace mrp {

enum class MarketMsgKind : std::uint32_t {
  Offer = 0,
  Bid = 1,
  Award = 2,
  Decline = 3,
  Ownership = 4
};
enum class RecordKind : std::uint32_t { Initial = 0, Reclaim = 1, Accept = 2, Done = 3 };
inline constexpr std::uint32_t kMarketMsgKinds = 5;
inline constexpr std::uint32_t kRecordKinds = 4;

struct OwnershipRecord {
  std::uint32_t epoch = 0;
  RecordKind kind = RecordKind::Initial;
  RobotId owner = 0;
  bool operator==(const OwnershipRecord&) const = default;
};
/// True if `a` replaces `b`: a higher epoch; at the same epoch a stronger kind; then the smaller
/// owner id (two survivors that both reclaimed a dead robot's task).
bool supersedes(const OwnershipRecord& a, const OwnershipRecord& b);

/// A bid amount meaning "I do not bid" (the task is unreachable for me).
inline constexpr double kNoBid = 1e300;

struct MarketMessage {
  MarketMsgKind kind = MarketMsgKind::Offer;
  TaskId task = 0;
  RobotId sender = 0;
  /// Offer, Award: the seller's record; Bid, Decline: the record of the offer or award answered;
  /// Ownership: the sender's new record.
  OwnershipRecord record;
  RobotId to = 0;             // Award: the winner; Bid, Decline: the seller
  std::uint32_t auction = 0;  // the seller's auction number (Offer, Bid, Award, Decline)
  double amount = 0.0;        // Offer, Award: the price; Bid: the bid (kNoBid: none)
};

struct MarketOptions {
  double epsilon = 0.5;
  /// An auction closes when every live peer has bid, or this long after the offer.
  std::int64_t bid_timeout_ms = 1000;
  /// Open offers and awards are sent again this often (their answers may have been lost).
  std::int64_t resend_ms = 200;
  /// A robot whose bid would not beat the offer's price sends none: it could not win, and
  /// every bid reaches every robot on a broadcast transport (N - 1 bids to N - 1 readers per
  /// offer). The auction then closes at its timeout unless every live peer did bid.
  bool silent_losing_bids = false;
  /// Every record this robot wrote is sent again this often; 0: never (over DDS the records are
  /// TRANSIENT_LOCAL and reliable, so this is for transports that lose messages for good).
  std::int64_t announce_ms = 0;
  /// A task whose record names a dead robot is reclaimed at once by the lowest live id; any
  /// other robot that still sees it orphaned this long later reclaims it itself (the lowest may
  /// never have heard the dead robot's last record: it reached only some survivors).
  std::int64_t orphan_grace_ms = 1000;
  /// Greatest epoch jump over our view that is still plausible (a forged one would hijack).
  std::uint32_t max_epoch_jump = 1000;
};

struct MarketStats {
  std::int64_t passes = 0;    // rounds: full passes over the robot's own tasks
  std::int64_t auctions = 0;  // offers opened
  std::int64_t sold = 0;      // auctions that ended with the winner's accept
  std::int64_t bought = 0;    // awards accepted
  std::int64_t declined = 0;  // awards declined
  std::int64_t reclaimed = 0;
  std::map<std::string, std::int64_t> sent;  // by message kind
  std::int64_t sent_total = 0;
  std::int64_t bids_withheld = 0;  // silent_losing_bids: bids that could not have won
  std::int64_t received = 0;
  std::map<std::string, std::int64_t> rejected;  // by reason
  std::int64_t rejected_total = 0;
};

const char* toString(MarketMsgKind kind);

class MarketNode {
 public:
  /// `fleet`: every robot's id; `tasks`: every task of the scenario, in the same order for all
  /// robots (tasks[k] starts with fleet[k mod N], fleet sorted by id). The model must outlive
  /// the node. Throws std::invalid_argument if `self` is not in the fleet or ids repeat.
  MarketNode(RobotId self, std::vector<RobotId> fleet, std::vector<Task> tasks,
             const TaskCostModel& model, Cell start, MarketOptions options = {});

  /// A received message. Invalid ones are counted in stats().rejected and answered by nothing.
  std::vector<MarketMessage> handle(const MarketMessage& m, std::int64_t now_ms);
  /// Time passes: releases tasks due at `tick` (-1 before the run), runs the own auctions.
  std::vector<MarketMessage> poll(std::int64_t now_ms, int tick);
  /// The robot's process is gone: its tasks are reclaimed (by us if we are the lowest live id).
  std::vector<MarketMessage> peerDead(RobotId id);
  void peerAlive(RobotId id);
  /// We finished the task (reached its cells): returns the Done record, empty if not ours.
  std::vector<MarketMessage> markDone(TaskId id);
  /// The task is under way (pickup reached): never offered again.
  void lock(TaskId id);
  /// The cost model's distances changed (a dead robot blocks cells for ever): our route's cost
  /// and order are recomputed, and our tasks are offered again at their new prices.
  void costsChanged();

  /// nullopt if the message is plausible, else why not (one short phrase).
  std::optional<std::string> check(const MarketMessage& m) const;

  RobotId self() const { return self_; }
  /// Released tasks we own and have not done, in the order we will do them.
  const std::vector<Task>& route() const { return bundle_.route(); }
  TaskCost cost() const { return bundle_.cost(); }
  /// Changes whenever route() does.
  std::uint64_t routeVersion() const { return route_version_; }
  /// Changes whenever record() of any task does.
  std::uint64_t recordVersion() const { return record_version_; }
  /// True if we own the task and may do it now (not while it is being awarded away).
  bool mayComplete(TaskId id) const;
  bool owns(TaskId id) const;
  /// No auction open and a full pass over our tasks went by without any ownership change.
  bool quiet() const { return quiet_ && !auction_; }
  const OwnershipRecord* record(TaskId id) const;
  const std::vector<Task>& tasks() const { return tasks_; }
  const MarketStats& stats() const { return stats_; }

 private:
  struct TaskState {
    OwnershipRecord record;
    bool released = false;
    bool locked = false;
    std::int64_t orphaned_ms = -1;  // since when the record names a dead robot; -1: it does not
  };
  struct Auction {
    TaskId task = 0;
    std::uint32_t number = 0;
    OwnershipRecord record;
    double price = 0.0;
    std::int64_t opened_ms = 0;
    std::int64_t sent_ms = 0;
    std::map<RobotId, double> bids;
    bool awarding = false;
    RobotId winner = 0;
  };

  std::size_t indexOf(TaskId id) const;  // tasks_.size() if unknown
  bool mine(const TaskState& s) const {
    return s.record.owner == self_ && s.record.kind != RecordKind::Done;
  }
  /// Takes `r` as the task's record if it supersedes ours; true if it did.
  bool adopt(std::size_t k, const OwnershipRecord& r, std::vector<MarketMessage>& out);
  void reclaimOrphans(std::vector<MarketMessage>& out);
  void reclaimLongOrphans(std::int64_t now_ms, std::vector<MarketMessage>& out);
  void reclaim(std::size_t k, std::vector<MarketMessage>& out);
  void closeAuction(std::int64_t now_ms, std::vector<MarketMessage>& out);
  void finishAuction();
  void startNextAuction(std::int64_t now_ms, std::vector<MarketMessage>& out);
  void send(MarketMessage m, std::vector<MarketMessage>& out);
  MarketMessage ownership(std::size_t k) const;
  /// The open auction's offer, or its award once awarding.
  MarketMessage auctionMessage() const;
  /// An answer (bid or decline) to the offer or award `m`.
  static MarketMessage answerTo(const MarketMessage& m, MarketMsgKind kind);
  void changed();
  void reject(const std::string& why);

  RobotId self_;
  std::vector<RobotId> fleet_;
  std::set<RobotId> live_;
  std::vector<Task> tasks_;
  std::map<TaskId, std::size_t> index_;
  std::vector<TaskState> state_;
  MarketOptions options_;
  TaskBundle bundle_;
  std::uint64_t route_version_ = 0;
  std::uint64_t record_version_ = 0;

  std::optional<Auction> auction_;
  std::uint32_t next_auction_ = 1;
  std::set<TaskId> offered_in_pass_;
  bool pass_dirty_ = true;
  bool quiet_ = false;
  // Awards we answered, by (task, epoch): a repeated award gets the same answer.
  std::set<std::pair<TaskId, std::uint32_t>> accepted_;
  std::set<std::pair<TaskId, std::uint32_t>> declined_;
  std::int64_t last_announce_ms_ = 0;
  MarketStats stats_;
};

}  // namespace mrp
