// The market inbox filter (mrp/dds/market_inbox_filter.hpp) between two DDS participants in one
// process, on domains 95 and 96: a robot's market reader gets everyone's offers, awards and
// ownership records but only the bids and declines addressed to it, and the writer does the
// filtering (the bids addressed to others never leave its participant as data).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>

#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include "Market.h"
#include "mrp/dds/market_inbox_filter.hpp"
#include "mrp/dds/participant.hpp"
#include "mrp/market_node.hpp"

namespace {

using mrp::MarketMsgKind;

TEST(MarketInboxFilter, LetsThroughWhatConcernsTheReader) {
  const auto kind = [](MarketMsgKind k) { return static_cast<std::uint32_t>(k); };
  EXPECT_TRUE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Offer), 0, 2));
  EXPECT_TRUE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Ownership), 0, 2));
  EXPECT_TRUE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Award), 3, 2));
  EXPECT_TRUE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Bid), 2, 2));
  EXPECT_FALSE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Bid), 3, 2));
  EXPECT_TRUE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Decline), 2, 2));
  EXPECT_FALSE(mrp::dds::marketMessageConcerns(kind(MarketMsgKind::Decline), 3, 2));
}

struct Received {
  std::mutex mutex;
  std::condition_variable changed;
  std::map<std::uint32_t, int> by_kind;
  std::set<std::uint32_t> bid_tasks;
  bool offer_seen = false;
};

/// The smallest task id of a bid that has not come (a diagnostic).
std::uint32_t firstMissing(const std::set<std::uint32_t>& tasks) {
  std::uint32_t t = 0;
  while (tasks.count(t))
    ++t;
  return t;
}

struct MatchWaiter : eprosima::fastdds::dds::DataWriterListener {
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    std::lock_guard lock(mutex);
    matched = s.current_count;
    changed.notify_all();
  }
  std::mutex mutex;
  std::condition_variable changed;
  int matched = 0;
};

mrp::dds::ParticipantConfig config(int domain, int id) {
  mrp::dds::ParticipantConfig c;
  c.domain = domain;
  c.name = "inbox-test-" + std::to_string(id);
  c.participant_id = id;
  c.max_robots = 4;
  c.max_tasks = 600;
  c.loss = 1e-12;  // the counting transport, with no loss to speak of
  return c;
}

/// Robot 1 writes `bids` bids to robot 3, one bid to robot 2, then an offer; robot 2 reads with
/// or without its inbox, until the offer and `expected` bids came (or 20 s). Returns what robot 2
/// got and how many RTPS messages robot 1 sent.
std::pair<std::map<std::uint32_t, int>, std::int64_t> exchange(int domain, bool inbox, int bids,
                                                               int expected) {
  mrp::dds::Participant writer_side(config(domain, 1));
  mrp::dds::Participant reader_side(config(domain, 2));
  Received got;
  mrp::dds::Subscription<mrp::msg::MarketMessage> sub(
      reader_side,
      [&](const mrp::msg::MarketMessage& m, const mrp::dds::Handle&) {
        std::lock_guard lock(got.mutex);
        ++got.by_kind[m.kind()];
        if (m.kind() == static_cast<std::uint32_t>(MarketMsgKind::Offer)) got.offer_seen = true;
        if (m.kind() == static_cast<std::uint32_t>(MarketMsgKind::Bid))
          got.bid_tasks.insert(m.task_id());
        got.changed.notify_all();
      },
      {}, inbox ? std::optional<std::uint32_t>(2) : std::nullopt);
  const auto typed = writer_side.createWriter<mrp::msg::MarketMessage>();
  eprosima::fastdds::dds::DataWriter* writer = typed.entity();
  // Wait until the writer has matched the reader (and learned its filter). A match before the
  // listener was set shows in the status; Fast DDS is not called under our lock.
  MatchWaiter matches;
  writer->set_listener(&matches);
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  {
    std::unique_lock lock(matches.mutex);
    matches.matched = std::max(matches.matched, status.current_count);
    EXPECT_TRUE(matches.changed.wait_for(lock, std::chrono::seconds(20),
                                         [&] { return matches.matched >= 1; }));
  }
  writer->set_listener(nullptr);
  const std::int64_t sent_before = writer_side.lossCounters().sent;
  mrp::msg::MarketMessage m;
  m.sender(1);
  m.kind(static_cast<std::uint32_t>(MarketMsgKind::Bid));
  for (int k = 0; k < bids; ++k) {
    m.task_id(static_cast<std::uint32_t>(k));
    m.to(3);
    typed.write(m);
  }
  m.task_id(static_cast<std::uint32_t>(bids));
  m.to(2);
  typed.write(m);
  m.kind(static_cast<std::uint32_t>(MarketMsgKind::Offer));
  m.to(0);
  typed.write(m);
  // Wait for the count, not for the offer: samples of different instances may come out of the
  // order they were written in. Under load (a CI run; 8 of 60 runs beside the sanitizer build),
  // the offer came before the bid written just before it (task 500, to robot 2), which came
  // later. The market does not rely on that order (mrp/market_node.hpp is tested with reordering).
  const auto bid = static_cast<std::uint32_t>(MarketMsgKind::Bid);
  std::unique_lock lock(got.mutex);
  const bool all = got.changed.wait_for(lock, std::chrono::seconds(20), [&] {
    return got.offer_seen && got.by_kind[bid] >= expected;
  });
  EXPECT_TRUE(all) << "offer " << got.offer_seen << ", " << got.by_kind[bid] << " of " << expected
                   << " bids; first task missing: " << firstMissing(got.bid_tasks);
  const std::int64_t sent = writer_side.lossCounters().sent - sent_before;
  return {got.by_kind, sent};
}

TEST(MarketInboxFilter, BidsToOthersAreFilteredAtTheWriter) {
  constexpr int kBids = 500;
  const auto bid = static_cast<std::uint32_t>(MarketMsgKind::Bid);
  const auto offer = static_cast<std::uint32_t>(MarketMsgKind::Offer);
  auto [plain, plain_sent] = exchange(95, false, kBids, kBids + 1);
  auto [filtered, filtered_sent] = exchange(96, true, kBids, 1);
  EXPECT_EQ(plain[bid], kBids + 1);
  EXPECT_EQ(plain[offer], 1);
  EXPECT_EQ(filtered[bid], 1);  // only the one addressed to robot 2
  EXPECT_EQ(filtered[offer], 1);
  // Writer-side: the bids to robot 3 cost robot 1 no datagrams (GAPs for them are batched).
  EXPECT_LT(filtered_sent * 10, plain_sent);
  std::cout << "RTPS messages robot 1 sent for " << kBids + 2 << " samples: " << plain_sent
            << " to a plain reader, " << filtered_sent << " to an inbox reader\n";
}

}  // namespace
