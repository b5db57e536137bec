# Exploration (docs/design.md section 11): three robots put down together in the corridor of a
# map they do not know map it by Distributed Greedy Mapping, sharing what they see over DDS,
# and go back to their starts. Only their simulated sensors (range 3, line of sight) read the
# map below.
name: explore-rooms
map:
  rows:
    - "....@....@...."
    - "....@....@...."
    - ".............."
    - "....@....@...."
    - "@.@@@@.@@@@@.@"
    - ".............."
    - "@@@.@@@@@.@@@@"
    - "....@...@....."
    - ".....@........"
step_ms: 100
explore:
  sensor_range: 3
robots:
  - {id: 1, start: [5, 5]}
  - {id: 2, start: [6, 5]}
  - {id: 3, start: [7, 5]}
