# A team of 4 (wedge) crosses a 30 x 14 map eastwards while 6 planning robots cross its way:
# 4 north and south, 2 head-on along its row. The team robots move by what their sensors see;
# the planning robots plan with SIPP and keep clear of the team robots by their states
# (docs/teams.md, "Sharing the map with planning robots").
name: team-beside-planners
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
  - {id: 5, start: [10, 1], goal: [10, 12]}
  - {id: 6, start: [13, 12], goal: [13, 1]}
  - {id: 7, start: [16, 1], goal: [16, 12]}
  - {id: 8, start: [19, 12], goal: [19, 1]}
  - {id: 9, start: [26, 7], goal: [2, 7]}
  - {id: 10, start: [26, 6], goal: [2, 8]}
teams:
  - {leader: 1, members: [2, 3, 4], formation: wedge}
