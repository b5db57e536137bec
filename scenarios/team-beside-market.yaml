# A team of 4 (wedge) crosses a 30 x 14 map eastwards while 4 market robots share out 8
# tasks, most of them on its way, do them and park where they started. The team robots move
# by what their sensors see and do no tasks; the market robots keep clear of them by their own
# views (docs/teams.md, "Sharing the map with planning robots").
name: team-beside-market
step_ms: 200
map:
  rows:
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
    - ".............................."
robots:
  - {id: 1, start: [5, 7], goal: [25, 7]}
  - {id: 2, start: [4, 6]}
  - {id: 3, start: [4, 8]}
  - {id: 4, start: [3, 5]}
  - {id: 5, start: [10, 1]}
  - {id: 6, start: [13, 12]}
  - {id: 7, start: [16, 1]}
  - {id: 8, start: [19, 12]}
teams:
  - {leader: 1, members: [2, 3, 4], formation: wedge}
tasks:
  - {id: 0, goal: [15, 7]}
  - {id: 1, goal: [18, 6]}
  - {id: 2, goal: [12, 8]}
  - {id: 3, pickup: [20, 2], delivery: [13, 6]}
  - {id: 4, goal: [9, 3]}
  - {id: 5, pickup: [15, 12], delivery: [17, 8]}
  - {id: 6, goal: [21, 7]}
  - {id: 7, goal: [8, 10]}
