# A market robot whose parking goal a dead robot cuts off (tests/test_market_integration.cpp).
# Robot 1 starts in the dead-end corridor at (7, 1) and is killed at tick 0 (run with
# --kill 1:0): the survivors fence off (7, 1) and the next cells of its plan, (8, 1) and (9, 1),
# so robot 2's goal (8, 1) can no longer be reached. (If robot 1 still holds the task at tick 0,
# its plan heads west and (6, 1) and (5, 1) die with it instead: then robot 3's goal is cut off
# too, and the test expects that.) Robot 2 must go as close as it can, to
# (6, 1), and stay there parked, so that it steps aside when robot 3 comes for its own goal,
# (6, 1). A robot that kept its old plan waited at (6, 1) for the dead cell for ever, and robot
# 3 never arrived (market soak seeds 8 and 15 of 06f63c3).
name: market-cut-off-goal
map:
  rows:
    - "......@@@@"
    - ".........."
    - "......@@@."
robots:
  - {id: 1, start: [7, 1], goal: [9, 2]}
  - {id: 2, start: [1, 1], goal: [8, 1]}
  - {id: 3, start: [0, 1], goal: [6, 1]}
tasks:
  - {id: 0, goal: [2, 0]}
step_ms: 200
