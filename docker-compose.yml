# The demo as containers: one service per robot of scenarios/warehouse-demo.yaml and a
# runner that only watches (mrp-run --watch-only). DDS runs over loopback UDP, so every
# service shares the host network; logs go to a shared volume. Regenerate with
# scripts/gen-compose.py after changing the demo's robots.
version: "3.8"

x-agent: &agent
  build: .
  image: mrp:latest
  network_mode: host
  volumes: ["mrp-logs:/logs"]
  restart: "no"

services:
  runner:
    <<: *agent
    command: ["mrp-run", "scenarios/warehouse-demo.yaml", "--watch-only", "--domain", "7",
              "--log-dir", "/logs", "--report", "/logs/report.json", "--svg", "/logs/demo.svg"]
  robot-1:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "1", "--domain", "7", "--log-dir", "/logs"]
  robot-2:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "2", "--domain", "7", "--log-dir", "/logs"]
  robot-3:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "3", "--domain", "7", "--log-dir", "/logs"]
  robot-4:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "4", "--domain", "7", "--log-dir", "/logs"]
  robot-5:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "5", "--domain", "7", "--log-dir", "/logs"]
  robot-6:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "6", "--domain", "7", "--log-dir", "/logs"]
  robot-7:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "7", "--domain", "7", "--log-dir", "/logs"]
  robot-8:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "8", "--domain", "7", "--log-dir", "/logs"]
  robot-9:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "9", "--domain", "7", "--log-dir", "/logs"]
  robot-10:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "10", "--domain", "7", "--log-dir", "/logs"]
  robot-11:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "11", "--domain", "7", "--log-dir", "/logs"]
  robot-12:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "12", "--domain", "7", "--log-dir", "/logs"]
  robot-13:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "13", "--domain", "7", "--log-dir", "/logs"]
  robot-14:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "14", "--domain", "7", "--log-dir", "/logs"]
  robot-15:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "15", "--domain", "7", "--log-dir", "/logs"]
  robot-16:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "16", "--domain", "7", "--log-dir", "/logs"]
  robot-17:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "17", "--domain", "7", "--log-dir", "/logs"]
  robot-18:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "18", "--domain", "7", "--log-dir", "/logs"]
  robot-19:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "19", "--domain", "7", "--log-dir", "/logs"]
  robot-20:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "20", "--domain", "7", "--log-dir", "/logs"]

volumes:
  mrp-logs: {}
