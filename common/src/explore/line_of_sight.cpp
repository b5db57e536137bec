#include "mrp/explore/line_of_sight.hpp"

namespace mrp::explore {

Observation sense(const Grid& truth, Cell from, const SensorModel& sensor) {
  Observation o;
  o.from = from;
  forEachVisible(
      truth.width(), truth.height(), truth.pointOf(from), sensor,
      [&](Point p) { return !truth.passable(p); },
      [&](Cell c) { (truth.passable(c) ? o.free : o.blocked).push_back(c); });
  return o;
}

std::function<Observation(Cell)> simulatedSensor(const Grid& truth, SensorModel sensor) {
  return [&truth, sensor](Cell from) { return sense(truth, from, sensor); };
}

}  // namespace mrp::explore
