# Task market demo (docs/market.md): 8 robots and 16 tasks on the 16 x 16 random map.
# Robots start with tasks[k] -> robots[k mod 8] and trade them (offer, bid, award, accept); each
# does its tasks' cells in order, then parks at its goal. Tasks 13 to 15 are released at tick 10.
name: tasks-demo
map:
  file: maps/random-16-16.map
step_ms: 200
robots:
  - {id: 1, start: [13, 12], goal: [12, 13]}
  - {id: 2, start: [6, 0], goal: [1, 11]}
  - {id: 3, start: [15, 1], goal: [5, 2]}
  - {id: 4, start: [2, 0], goal: [5, 5]}
  - {id: 5, start: [1, 4], goal: [9, 7]}
  - {id: 6, start: [3, 8], goal: [2, 1]}
  - {id: 7, start: [6, 6], goal: [14, 11]}
  - {id: 8, start: [5, 3], goal: [12, 8]}
tasks:
  - {id: 0, goal: [11, 10]}
  - {id: 1, goal: [8, 5]}
  - {id: 2, goal: [3, 1]}
  - {id: 3, pickup: [2, 8], delivery: [11, 12]}
  - {id: 4, goal: [3, 6]}
  - {id: 5, goal: [6, 11]}
  - {id: 6, goal: [13, 3]}
  - {id: 7, pickup: [9, 15], delivery: [8, 3]}
  - {id: 8, goal: [1, 3]}
  - {id: 9, goal: [4, 1]}
  - {id: 10, goal: [1, 9]}
  - {id: 11, pickup: [0, 11], delivery: [10, 12]}
  - {id: 12, goal: [7, 5]}
  - {id: 13, goal: [8, 2], release_tick: 10}
  - {id: 14, goal: [12, 0], release_tick: 10}
  - {id: 15, pickup: [15, 0], delivery: [14, 3], release_tick: 10}
