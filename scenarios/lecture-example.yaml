# The lecture's example (Likhachev, CMU 16-782, Multi-Robot Planning): a 4 x 6 grid with columns
# A to F (x = 0..5) and rows 1 to 4 (y = 0..3). Obstacles at C1, D1, C3, D3, C4, D4, so both
# robots must pass through row 2. R2 starts at A1, R1 at A3; R1 goes to G1 at F1, R2 to G2 at F3.
name: lecture-example
map:
  rows:
    - "..@@.."   # row 1
    - "......"   # row 2
    - "..@@.."   # row 3
    - "..@@.."   # row 4
robots:
  - {id: 1, start: [0, 2], goal: [5, 0]}   # R1: A3 -> F1
  - {id: 2, start: [0, 0], goal: [5, 2]}   # R2: A1 -> F3
step_ms: 300
