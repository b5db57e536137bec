# Up to 1000 robots on the MovingAI city map Berlin_1_256 (256 x 256; Stern et al., SoCS 2019),
# from the benchmark's random scenario 1, longest distance first (prioritized planning in one
# process solves all 1000 in that order, not by id). Too many for robot processes on one host:
# the in-process fleet simulator runs it (mrp-sim scenarios/berlin-1000.yaml --agents N).
name: berlin-1000
map:
  file: maps/Berlin_1_256.map
scen:
  file: maps/Berlin_1_256-random-1.scen
  agents: 1000
planner:
  order: longest_first
step_ms: 500
