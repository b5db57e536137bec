# Task market with robots that have no goal of their own (docs/scenario-format.md, "robots"):
# each robot does the tasks it ends up with and then parks at its start. 4 robots, 8 tasks on
# the 16 x 16 random map; tasks 6 and 7 are released at tick 5.
name: tasks-no-goals
map:
  file: maps/random-16-16.map
step_ms: 200
robots:
  - {id: 1, start: [0, 2]}
  - {id: 2, start: [15, 2]}
  - {id: 3, start: [1, 15]}
  - {id: 4, start: [15, 15]}
tasks:
  - {id: 0, goal: [11, 10]}
  - {id: 1, goal: [8, 5]}
  - {id: 2, goal: [3, 1]}
  - {id: 3, pickup: [2, 8], delivery: [11, 12]}
  - {id: 4, goal: [3, 6]}
  - {id: 5, goal: [6, 11]}
  - {id: 6, goal: [13, 3], release_tick: 5}
  - {id: 7, pickup: [9, 15], delivery: [8, 3], release_tick: 5}
