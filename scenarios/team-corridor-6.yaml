# A team of 6 in a box formation goes from one room to the other through a corridor one
# cell wide: the formation squeezes into a column and re-forms after (docs/teams.md).
name: team-corridor-6
step_ms: 200
map:
  rows:
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
    - ".............................."
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
    - "..........##########.........."
robots:
  - {id: 1, start: [5, 5], goal: [25, 5]}
  - {id: 2, start: [5, 4]}
  - {id: 3, start: [5, 6]}
  - {id: 4, start: [4, 4]}
  - {id: 5, start: [4, 5]}
  - {id: 6, start: [4, 6]}
teams:
  - {leader: 1, members: [2, 3, 4, 5, 6], formation: box, route: [[9, 5]]}
