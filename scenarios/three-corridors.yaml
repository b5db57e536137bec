# Three one-cell corridors joined at both ends; two robots launched late meet the others head-on.
name: three-corridors
map:
  rows:
    - ".........."
    - ".@@@@@@@@."
    - ".........."
    - ".@@@@@@@@."
    - ".........."
robots:
  - {id: 1, start: [1, 2], goal: [8, 2]}
  - {id: 2, start: [8, 0], goal: [1, 0]}
  - {id: 3, start: [9, 2], goal: [0, 2], launch_tick: 6}
  - {id: 4, start: [0, 4], goal: [9, 0], launch_tick: 8}
step_ms: 200
