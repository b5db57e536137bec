#include "mrp/market_node.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrp {

namespace {

int rank(RecordKind k) {
  return static_cast<int>(k);
}

}  // namespace

bool supersedes(const OwnershipRecord& a, const OwnershipRecord& b) {
  if (a.epoch != b.epoch) return a.epoch > b.epoch;
  if (a.kind != b.kind) return rank(a.kind) > rank(b.kind);
  return a.owner < b.owner;
}

const char* toString(MarketMsgKind kind) {
  switch (kind) {
    case MarketMsgKind::Offer:
      return "offer";
    case MarketMsgKind::Bid:
      return "bid";
    case MarketMsgKind::Award:
      return "award";
    case MarketMsgKind::Decline:
      return "decline";
    case MarketMsgKind::Ownership:
      return "ownership";
  }
  return "unknown";
}

MarketNode::MarketNode(RobotId self, std::vector<RobotId> fleet, std::vector<Task> tasks,
                       const TaskCostModel& model, Cell start, MarketOptions options)
    : self_(self),
      fleet_(std::move(fleet)),
      tasks_(std::move(tasks)),
      options_(options),
      bundle_(model, start) {
  std::sort(fleet_.begin(), fleet_.end());
  if (std::adjacent_find(fleet_.begin(), fleet_.end()) != fleet_.end())
    throw std::invalid_argument("MarketNode: duplicate robot id");
  if (!std::binary_search(fleet_.begin(), fleet_.end(), self_))
    throw std::invalid_argument("MarketNode: own id not in the fleet");
  live_.insert(fleet_.begin(), fleet_.end());
  state_.resize(tasks_.size());
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    if (!index_.emplace(tasks_[k].id, k).second)
      throw std::invalid_argument("MarketNode: duplicate task id");
    // The initial allocation everyone derives from the scenario, without a message.
    state_[k].record = {1, RecordKind::Initial, fleet_[k % fleet_.size()]};
  }
}

std::size_t MarketNode::indexOf(TaskId id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? tasks_.size() : it->second;
}

const OwnershipRecord* MarketNode::record(TaskId id) const {
  const std::size_t k = indexOf(id);
  return k < tasks_.size() ? &state_[k].record : nullptr;
}

bool MarketNode::owns(TaskId id) const {
  const std::size_t k = indexOf(id);
  return k < tasks_.size() && mine(state_[k]);
}

bool MarketNode::mayComplete(TaskId id) const {
  if (!owns(id) || !bundle_.contains(id)) return false;
  return !(auction_ && auction_->awarding && auction_->task == id);
}

void MarketNode::reject(const std::string& why) {
  ++stats_.rejected[why];
  ++stats_.rejected_total;
}

void MarketNode::send(MarketMessage m, std::vector<MarketMessage>& out) {
  m.sender = self_;
  ++stats_.sent[toString(m.kind)];
  ++stats_.sent_total;
  out.push_back(m);
}

MarketMessage MarketNode::auctionMessage() const {
  MarketMessage m;
  m.kind = auction_->awarding ? MarketMsgKind::Award : MarketMsgKind::Offer;
  m.task = auction_->task;
  m.record = auction_->record;
  m.auction = auction_->number;
  m.to = auction_->awarding ? auction_->winner : 0;
  m.amount = std::max(0.0, auction_->price);
  return m;
}

MarketMessage MarketNode::answerTo(const MarketMessage& m, MarketMsgKind kind) {
  MarketMessage answer;
  answer.kind = kind;
  answer.task = m.task;
  answer.record = m.record;
  answer.to = m.sender;
  answer.auction = m.auction;
  return answer;
}

MarketMessage MarketNode::ownership(std::size_t k) const {
  MarketMessage m;
  m.kind = MarketMsgKind::Ownership;
  m.task = tasks_[k].id;
  m.record = state_[k].record;
  return m;
}

void MarketNode::changed() {
  pass_dirty_ = true;
  quiet_ = false;
}

std::optional<std::string> MarketNode::check(const MarketMessage& m) const {
  const auto known = [&](RobotId id) {
    return std::binary_search(fleet_.begin(), fleet_.end(), id);
  };
  if (static_cast<std::uint32_t>(m.kind) >= kMarketMsgKinds) return "unknown message kind";
  if (static_cast<std::uint32_t>(m.record.kind) >= kRecordKinds) return "unknown record kind";
  if (!known(m.sender)) return "unknown robot id";
  const std::size_t k = indexOf(m.task);
  if (k >= tasks_.size()) return "unknown task id";
  if (!known(m.record.owner)) return "unknown owner";
  if (m.record.epoch == 0) return "epoch 0";
  if (m.record.epoch > state_[k].record.epoch + options_.max_epoch_jump) return "implausible epoch";
  if (std::isnan(m.amount) || m.amount < 0.0) return "implausible amount";
  switch (m.kind) {
    case MarketMsgKind::Offer:
    case MarketMsgKind::Award:
      // Only the owner of an epoch offers or awards the task at that epoch.
      if (m.record.owner != m.sender) return "offer or award not from the owner";
      if (m.record.kind == RecordKind::Done) return "offer or award of a done task";
      if (m.kind == MarketMsgKind::Award && (!known(m.to) || m.to == m.sender))
        return "award to an unknown robot";
      break;
    case MarketMsgKind::Bid:
    case MarketMsgKind::Decline:
      if (!known(m.to) || m.to == m.sender) return "answer to an unknown robot";
      break;
    case MarketMsgKind::Ownership:
      // Every record is written by the robot it names (buyer, reclaimer, or the one done).
      if (m.record.owner != m.sender) return "record not from its owner";
      if (m.record.epoch < 2 && m.record.kind != RecordKind::Initial) return "implausible epoch";
      break;
  }
  return std::nullopt;
}

bool MarketNode::adopt(std::size_t k, const OwnershipRecord& r, std::vector<MarketMessage>& out) {
  TaskState& s = state_[k];
  if (!supersedes(r, s.record)) return false;
  const TaskId id = tasks_[k].id;
  const bool was_mine = mine(s);
  s.record = r;
  ++record_version_;
  const bool is_mine = mine(s);
  if (was_mine && !is_mine) {
    if (const std::size_t i = bundle_.find(id); i < bundle_.size()) {
      bundle_.removeAt(i);
      ++route_version_;
    }
    if (auction_ && auction_->task == id) {
      if (auction_->awarding && r.owner == auction_->winner && r.kind == RecordKind::Accept)
        ++stats_.sold;
      finishAuction();
    }
  }
  if (!was_mine && is_mine && s.released && !bundle_.contains(id)) {
    bundle_.insert(tasks_[k], bundle_.insertion(tasks_[k]).position);
    ++route_version_;
  }
  changed();
  // A record naming a robot we know is dead: its task must be reclaimed.
  if (!is_mine && r.kind != RecordKind::Done && !live_.count(r.owner)) reclaimOrphans(out);
  return true;
}

void MarketNode::reclaimOrphans(std::vector<MarketMessage>& out) {
  // The lowest-id live robot (in our view) reclaims; if two survivors disagree on who that is,
  // both reclaim at the same epoch and the smaller id's record wins everywhere.
  if (live_.empty() || *live_.begin() != self_) return;
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    const OwnershipRecord& r = state_[k].record;
    if (r.kind == RecordKind::Done || live_.count(r.owner)) continue;
    reclaim(k, out);
  }
}

void MarketNode::reclaimLongOrphans(std::int64_t now_ms, std::vector<MarketMessage>& out) {
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    TaskState& s = state_[k];
    if (s.record.kind == RecordKind::Done || live_.count(s.record.owner)) {
      s.orphaned_ms = -1;
    } else if (s.orphaned_ms < 0) {
      s.orphaned_ms = now_ms;
    } else if (now_ms - s.orphaned_ms >= options_.orphan_grace_ms) {
      // If several of us do this, they write the same epoch and the smaller id wins everywhere.
      reclaim(k, out);
    }
  }
}

void MarketNode::reclaim(std::size_t k, std::vector<MarketMessage>& out) {
  adopt(k, {state_[k].record.epoch + 1, RecordKind::Reclaim, self_}, out);
  state_[k].orphaned_ms = -1;
  ++stats_.reclaimed;
  send(ownership(k), out);
}

void MarketNode::finishAuction() {
  if (auction_) offered_in_pass_.insert(auction_->task);
  auction_.reset();
}

std::vector<MarketMessage> MarketNode::peerDead(RobotId id) {
  std::vector<MarketMessage> out;
  if (id == self_ || !live_.erase(id)) return out;
  if (auction_ && auction_->awarding && auction_->winner == id) {
    // The winner may have accepted before it died: take the task back with a Reclaim record,
    // which its Accept (same epoch) outranks if one turns up; its tasks are reclaimed then.
    const std::size_t k = indexOf(auction_->task);
    finishAuction();
    adopt(k, {state_[k].record.epoch + 1, RecordKind::Reclaim, self_}, out);
    send(ownership(k), out);
  } else if (auction_ && !auction_->awarding) {
    auction_->bids.erase(id);
  }
  reclaimOrphans(out);
  return out;
}

void MarketNode::peerAlive(RobotId id) {
  if (std::binary_search(fleet_.begin(), fleet_.end(), id)) live_.insert(id);
}

void MarketNode::lock(TaskId id) {
  if (const std::size_t k = indexOf(id); k < tasks_.size()) state_[k].locked = true;
}

void MarketNode::costsChanged() {
  const std::vector<Task> before = bundle_.route();
  bundle_.refresh();
  if (bundle_.route().size() != before.size() ||
      !std::equal(before.begin(), before.end(), bundle_.route().begin(),
                  [](const Task& a, const Task& b) { return a.id == b.id; }))
    ++route_version_;
  changed();
}

std::vector<MarketMessage> MarketNode::markDone(TaskId id) {
  std::vector<MarketMessage> out;
  const std::size_t k = indexOf(id);
  if (k >= tasks_.size() || !mayComplete(id)) return out;
  if (auction_ && auction_->task == id) finishAuction();
  adopt(k, {state_[k].record.epoch + 1, RecordKind::Done, self_}, out);
  send(ownership(k), out);
  return out;
}

std::vector<MarketMessage> MarketNode::handle(const MarketMessage& m, std::int64_t now_ms) {
  std::vector<MarketMessage> out;
  if (m.sender == self_) return out;  // our own, echoed
  ++stats_.received;
  if (auto why = check(m)) {
    reject(*why);
    return out;
  }
  const std::size_t k = indexOf(m.task);
  TaskState& s = state_[k];
  switch (m.kind) {
    case MarketMsgKind::Offer: {
      adopt(k, m.record, out);  // an offer proves its sender's record
      if (supersedes(s.record, m.record)) {
        reject("stale epoch");
        break;
      }
      MarketMessage bid = answerTo(m, MarketMsgKind::Bid);
      const TaskInsertion ins = bundle_.insertion(tasks_[k]);
      bid.amount = ins.added_cost >= kInfeasibleTaskCost
                       ? kNoBid
                       : static_cast<double>(ins.added_cost) + options_.epsilon;
      if (options_.silent_losing_bids && !(bid.amount < m.amount)) {
        ++stats_.bids_withheld;
        break;
      }
      send(bid, out);
      break;
    }
    case MarketMsgKind::Bid:
      if (m.to == self_ && auction_ && !auction_->awarding && auction_->task == m.task &&
          auction_->number == m.auction && auction_->record == m.record) {
        auction_->bids[m.sender] = m.amount;
        if (now_ms >= 0) closeAuction(now_ms, out);  // closes once every live peer has bid
      }
      break;
    case MarketMsgKind::Award: {
      adopt(k, m.record, out);
      if (m.to != self_) break;
      const std::pair<TaskId, std::uint32_t> key{m.task, m.record.epoch};
      if (accepted_.count(key)) {
        // A duplicate of an award we accepted (our answer was lost): say it again, even if we
        // have sold the task on since; the seller only needs to learn that it lost it.
        MarketMessage again;
        again.kind = MarketMsgKind::Ownership;
        again.task = m.task;
        again.record = {m.record.epoch + 1, RecordKind::Accept, self_};
        send(again, out);
        break;
      }
      const MarketMessage answer = answerTo(m, MarketMsgKind::Decline);
      if (declined_.count(key)) {
        send(answer, out);
        break;
      }
      const bool current = s.record == m.record;
      // Our route is frozen while we await our own winner's answer, so the seller's saving
      // and our marginal cost both still hold when we accept: every trade lowers the total.
      const bool frozen = auction_ && auction_->awarding;
      const TaskInsertion ins = bundle_.insertion(tasks_[k]);
      const bool worth = ins.added_cost < kInfeasibleTaskCost &&
                         static_cast<double>(ins.added_cost) + options_.epsilon < m.amount;
      if (current && !frozen && s.released && worth) {
        accepted_.insert(key);
        adopt(k, {m.record.epoch + 1, RecordKind::Accept, self_}, out);
        ++stats_.bought;
        send(ownership(k), out);
      } else {
        if (!current) reject("stale epoch");
        ++stats_.declined;
        declined_.insert(key);
        send(answer, out);
      }
      break;
    }
    case MarketMsgKind::Decline:
      if (m.to == self_ && auction_ && auction_->awarding && auction_->task == m.task &&
          auction_->winner == m.sender && auction_->record == m.record) {
        finishAuction();  // no trade
      }
      break;
    case MarketMsgKind::Ownership:
      if (!adopt(k, m.record, out) && supersedes(s.record, m.record)) reject("stale epoch");
      break;
  }
  return out;
}

void MarketNode::closeAuction(std::int64_t now_ms, std::vector<MarketMessage>& out) {
  Auction& a = *auction_;
  bool all = true;
  for (const RobotId id : live_)
    if (id != self_ && !a.bids.count(id)) all = false;
  if (!all && now_ms - a.opened_ms < options_.bid_timeout_ms) return;
  const std::size_t k = indexOf(a.task);
  const std::size_t i = bundle_.find(a.task);
  if (!(state_[k].record == a.record) || i >= bundle_.size() || state_[k].locked) {
    finishAuction();
    return;
  }
  // The price now: our route may have grown since the offer.
  const double price = static_cast<double>(bundle_.removalSaving(i)) - options_.epsilon;
  RobotId best = 0;
  double best_bid = kNoBid;
  for (const auto& [id, bid] : a.bids) {
    if (live_.count(id) && bid < best_bid) best = id, best_bid = bid;  // ties: smaller id
  }
  if (!(best_bid < price)) {
    finishAuction();
    return;
  }
  a.awarding = true;
  a.winner = best;
  a.price = price;
  a.sent_ms = now_ms;
  send(auctionMessage(), out);
}

void MarketNode::startNextAuction(std::int64_t now_ms, std::vector<MarketMessage>& out) {
  if (live_.size() < 2) {
    quiet_ = true;  // nobody to trade with
    return;
  }
  const auto next = [&]() -> const Task* {
    const Task* best = nullptr;
    for (const Task& t : bundle_.route()) {
      if (state_[indexOf(t.id)].locked || offered_in_pass_.count(t.id)) continue;
      if (!best || t.id < best->id) best = &t;
    }
    return best;
  };
  const Task* task = next();
  if (!task) {
    // End of a pass (a round): done if nothing changed anywhere we could see during it.
    ++stats_.passes;
    offered_in_pass_.clear();
    if (!pass_dirty_) {
      quiet_ = true;
      return;
    }
    pass_dirty_ = false;
    task = next();
    if (!task) {
      quiet_ = true;
      return;
    }
  }
  const std::size_t k = indexOf(task->id);
  Auction a;
  a.task = task->id;
  a.number = next_auction_++;
  a.record = state_[k].record;
  a.price = static_cast<double>(bundle_.removalSaving(bundle_.find(task->id))) - options_.epsilon;
  a.opened_ms = now_ms;
  a.sent_ms = now_ms;
  ++stats_.auctions;
  auction_ = std::move(a);
  send(auctionMessage(), out);
}

std::vector<MarketMessage> MarketNode::poll(std::int64_t now_ms, int tick) {
  std::vector<MarketMessage> out;
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    TaskState& s = state_[k];
    if (s.released || tasks_[k].release_tick > std::max(tick, 0)) continue;
    s.released = true;
    if (mine(s)) {
      bundle_.insert(tasks_[k], bundle_.insertion(tasks_[k]).position);
      ++route_version_;
      changed();
    }
  }
  if (auction_) {
    Auction& a = *auction_;
    if (!a.awarding) closeAuction(now_ms, out);
    if (auction_ && now_ms - auction_->sent_ms >= options_.resend_ms) {
      auction_->sent_ms = now_ms;
      send(auctionMessage(), out);
    }
  }
  reclaimLongOrphans(now_ms, out);
  if (!auction_ && !quiet_) startNextAuction(now_ms, out);
  if (options_.announce_ms > 0 && now_ms - last_announce_ms_ >= options_.announce_ms) {
    last_announce_ms_ = now_ms;
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      if (state_[k].record.owner == self_) send(ownership(k), out);
    }
  }
  return out;
}

}  // namespace mrp
