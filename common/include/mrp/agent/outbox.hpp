// What the agent core asks its adapter to do, in order: publish messages, and record what the
// robot did (the trajectory log the runner checks, and the task log of the market).
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "mrp/agent/messages.hpp"
#include "mrp/task.hpp"

namespace mrp::agent {

/// One executed tick: the ground truth the runner's validator reads (robot-ID.log).
struct ExecutedTick {
  int tick = 0;
  Cell cell = kNoCell;  // kNoCell: not on the map yet
  std::uint32_t plan_version = 0;
  int step = 0;
};

/// A task reached its pickup or was done (robot-ID.tasks.log).
struct TaskEvent {
  enum class Kind { Pickup, Done } kind = Kind::Done;
  TaskId task = 0;
  int tick = 0;
};

/// A line for a human: a "# ..." comment line in the trajectory or task log, or an event of the
/// robot's life for the process log (its diagnostics; `detail`: only at the debug level).
struct LogNote {
  enum class Log { Trajectory, Tasks, Event } log = Log::Trajectory;
  std::string text;
  bool detail = false;
};

/// Our links to some peer are stuck (mrp/agent/delivery_watch.hpp): recreate every reader but
/// the state's, so that the transport matches them afresh.
struct RenewSubscriptions {};

using Output = std::variant<Message, ExecutedTick, TaskEvent, LogNote, RenewSubscriptions>;

class Outbox {
 public:
  void publish(Message m) { items_.emplace_back(std::move(m)); }
  void executed(const ExecutedTick& t) { items_.emplace_back(t); }
  void task(const TaskEvent& e) { items_.emplace_back(e); }
  void note(LogNote::Log log, std::string text) {
    items_.emplace_back(LogNote{log, std::move(text)});
  }
  void event(std::string text, bool detail = false) {
    items_.emplace_back(LogNote{LogNote::Log::Event, std::move(text), detail});
  }
  void renewSubscriptions() { items_.emplace_back(RenewSubscriptions{}); }
  bool empty() const { return items_.empty(); }
  /// Everything since the last take, in order.
  std::vector<Output> take() { return std::exchange(items_, {}); }

 private:
  std::vector<Output> items_;
};

}  // namespace mrp::agent
