# Exploration figures (docs/benchmarks.md, "Exploration"): 16 robots put down together in the
# top-left room of MovingAI room-32-32-4 map it by Distributed Greedy Mapping (sensor range 4,
# line of sight) and go back to their starts. `mrp-run --agents N` takes the first N; the
# uncoordinated baseline is explore-room-32-uncoordinated.yaml.
name: explore-room-32
map:
  file: maps/room-32-32-4.map
step_ms: 100
explore:
  sensor_range: 4
  coordination: dgm
robots:
  - {id: 1, start: [1, 1]}
  - {id: 2, start: [2, 1]}
  - {id: 3, start: [1, 2]}
  - {id: 4, start: [3, 1]}
  - {id: 5, start: [2, 2]}
  - {id: 6, start: [1, 3]}
  - {id: 7, start: [3, 2]}
  - {id: 8, start: [3, 0]}
  - {id: 9, start: [2, 3]}
  - {id: 10, start: [0, 3]}
  - {id: 11, start: [3, 3]}
  - {id: 12, start: [3, 4]}
  - {id: 13, start: [3, 5]}
  - {id: 14, start: [4, 5]}
  - {id: 15, start: [2, 5]}
  - {id: 16, start: [3, 6]}
