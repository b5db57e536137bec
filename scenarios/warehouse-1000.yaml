# Up to 1000 robots on the MovingAI warehouse map (161 x 63; Stern et al., SoCS 2019), from
# the benchmark's random scenario 1. Too many for robot processes on one host: the in-process
# fleet simulator runs it (mrp-sim scenarios/warehouse-1000.yaml --agents N), docs/benchmarks.md.
name: warehouse-1000
map:
  file: maps/warehouse-10-20-10-2-1.map
scen:
  file: maps/warehouse-10-20-10-2-1-random-1.scen
  agents: 1000
step_ms: 500
