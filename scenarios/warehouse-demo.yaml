# A small warehouse: shelf rows with one-cell aisles, docking columns on both sides.
# 20 robots leave the docks for pick positions beside the shelves.
name: warehouse-demo
map:
  file: maps/warehouse-small.map
robots:
  - {id: 1, start: [1, 12], goal: [18, 13]}
  - {id: 2, start: [0, 12], goal: [20, 7]}
  - {id: 3, start: [1, 0], goal: [12, 5]}
  - {id: 4, start: [1, 7], goal: [14, 7]}
  - {id: 5, start: [1, 13], goal: [11, 3]}
  - {id: 6, start: [27, 0], goal: [23, 13]}
  - {id: 7, start: [1, 8], goal: [6, 5]}
  - {id: 8, start: [0, 10], goal: [11, 9]}
  - {id: 9, start: [26, 8], goal: [7, 3]}
  - {id: 10, start: [0, 1], goal: [22, 9]}
  - {id: 11, start: [26, 10], goal: [4, 5]}
  - {id: 12, start: [27, 6], goal: [15, 1]}
  - {id: 13, start: [26, 5], goal: [9, 1]}
  - {id: 14, start: [27, 4], goal: [14, 5]}
  - {id: 15, start: [0, 13], goal: [8, 3]}
  - {id: 16, start: [0, 6], goal: [9, 5]}
  - {id: 17, start: [1, 2], goal: [13, 1]}
  - {id: 18, start: [0, 11], goal: [15, 9]}
  - {id: 19, start: [1, 4], goal: [21, 11]}
  - {id: 20, start: [1, 5], goal: [12, 1]}
step_ms: 250
seed: 7
planner: {order: id, rpp: false}
