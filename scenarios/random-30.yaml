# 30 robots with random starts and goals on a 16 x 16 map with 15 % obstacles.
# The integration tests run it with 10 and with 30 agent processes (mrp-run --agents N).
name: random-30
map:
  file: maps/random-16-16.map
robots:
  - {id: 1, start: [6, 9], goal: [9, 5]}
  - {id: 2, start: [10, 13], goal: [7, 11]}
  - {id: 3, start: [14, 0], goal: [4, 5]}
  - {id: 4, start: [7, 7], goal: [13, 9]}
  - {id: 5, start: [7, 11], goal: [2, 15]}
  - {id: 6, start: [7, 6], goal: [3, 15]}
  - {id: 7, start: [12, 15], goal: [6, 2]}
  - {id: 8, start: [11, 6], goal: [7, 12]}
  - {id: 9, start: [2, 6], goal: [13, 12]}
  - {id: 10, start: [4, 10], goal: [13, 4]}
  - {id: 11, start: [13, 3], goal: [8, 11]}
  - {id: 12, start: [0, 6], goal: [2, 1]}
  - {id: 13, start: [13, 6], goal: [4, 2]}
  - {id: 14, start: [2, 3], goal: [8, 4]}
  - {id: 15, start: [4, 1], goal: [15, 12]}
  - {id: 16, start: [3, 1], goal: [11, 10]}
  - {id: 17, start: [7, 3], goal: [5, 8]}
  - {id: 18, start: [9, 12], goal: [2, 11]}
  - {id: 19, start: [10, 3], goal: [3, 12]}
  - {id: 20, start: [14, 5], goal: [15, 3]}
  - {id: 21, start: [3, 3], goal: [14, 15]}
  - {id: 22, start: [8, 1], goal: [3, 10]}
  - {id: 23, start: [4, 2], goal: [5, 13]}
  - {id: 24, start: [10, 15], goal: [6, 10]}
  - {id: 25, start: [0, 8], goal: [7, 7]}
  - {id: 26, start: [15, 8], goal: [8, 1]}
  - {id: 27, start: [0, 15], goal: [10, 11]}
  - {id: 28, start: [0, 10], goal: [3, 3]}
  - {id: 29, start: [9, 7], goal: [5, 7]}
  - {id: 30, start: [15, 2], goal: [14, 9]}
step_ms: 200
seed: 3
