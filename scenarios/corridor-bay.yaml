# Two robots swap ends of a one-cell corridor that has a single passing bay below (5, 1).
# Robot 1 (higher priority) drives straight through; robot 2 must duck into the bay and wait.
name: corridor-bay
map:
  rows:
    - "@@@@@@@@@"
    - "........."
    - "@@@@@.@@@"
robots:
  - {id: 1, start: [0, 1], goal: [8, 1]}
  - {id: 2, start: [8, 1], goal: [0, 1]}
step_ms: 200
