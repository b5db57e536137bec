# Three explorers map rooms above and below a corridor they do not know (Distributed Greedy
# Mapping, sensor range 3) while a team of 4 crosses the corridor from west to east, to a stub
# beyond the last rooms. The explorers keep clear of the team robots by what they see of them,
# and the team robots give way to an explorer that waits beside them; the team robots know the
# map and map nothing (docs/teams.md, "Sharing the map with planning robots").
name: team-beside-explorers
step_ms: 200
map:
  rows:
    - "......@......@......@......@@@@@@"
    - "......@......@......@......@@@@@@"
    - "......@......@......@......@@@@@@"
    - "@@@.@@@@@.@@@@@@.@@@@@.@@@@@@@@@@"
    - "................................."
    - "................................."
    - "................................."
    - "@@@@.@@@@@@.@@@@@@.@@@@@.@@@@@@@@"
    - "......@......@......@......@@@@@@"
    - "......@......@......@......@@@@@@"
    - "......@......@......@......@@@@@@"
explore:
  sensor_range: 3
robots:
  - {id: 1, start: [3, 5], goal: [30, 5]}
  - {id: 2, start: [2, 4]}
  - {id: 3, start: [2, 6]}
  - {id: 4, start: [1, 5]}
  - {id: 5, start: [12, 5]}
  - {id: 6, start: [13, 5]}
  - {id: 7, start: [14, 5]}
teams:
  - {leader: 1, members: [2, 3, 4], formation: wedge, sensor_range: 3}
