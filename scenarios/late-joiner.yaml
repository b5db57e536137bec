# Five robots start together; robot 6 is launched at tick 6 while the others are moving. It
# learns every reservation from the TRANSIENT_LOCAL topics, enters its start cell when that is
# safe, and fits in; the robots below it replan around it.
name: late-joiner
map:
  file: maps/warehouse-small.map
robots:
  - {id: 1, start: [0, 0], goal: [20, 3]}
  - {id: 2, start: [0, 14], goal: [12, 11]}
  - {id: 3, start: [27, 0], goal: [5, 5]}
  - {id: 4, start: [27, 14], goal: [8, 9]}
  - {id: 7, start: [1, 7], goal: [25, 7]}
  - {id: 6, start: [26, 7], goal: [2, 7], launch_tick: 6}
step_ms: 200
