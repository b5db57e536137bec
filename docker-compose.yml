# The demo as containers (docs/networking.md): one service per robot of
# scenarios/warehouse-demo.yaml and a runner that only watches (mrp-run --watch-only), each
# with its own address on the bridge network 'fleet'; they find each other by RTPS multicast
# discovery, as hosts on a LAN do. Logs go to a shared volume. Regenerate with
# scripts/gen-compose.py after changing the demo's robots.
version: "3.8"

x-agent: &agent
  build: .
  image: mrp:latest
  volumes: ["mrp-logs:/logs"]
  restart: "no"

services:
  runner:
    <<: *agent
    command: ["mrp-run", "scenarios/warehouse-demo.yaml", "--watch-only", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs", "--report", "/logs/report.json", "--svg", "/logs/demo.svg"]
    networks:
      fleet: {ipv4_address: 172.28.7.2}
  robot-1:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "1", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.10}
  robot-2:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "2", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.11}
  robot-3:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "3", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.12}
  robot-4:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "4", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.13}
  robot-5:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "5", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.14}
  robot-6:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "6", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.15}
  robot-7:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "7", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.16}
  robot-8:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "8", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.17}
  robot-9:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "9", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.18}
  robot-10:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "10", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.19}
  robot-11:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "11", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.20}
  robot-12:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "12", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.21}
  robot-13:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "13", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.22}
  robot-14:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "14", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.23}
  robot-15:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "15", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.24}
  robot-16:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "16", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.25}
  robot-17:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "17", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.26}
  robot-18:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "18", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.27}
  robot-19:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "19", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.28}
  robot-20:
    <<: *agent
    command: ["robot_agent", "--scenario", "scenarios/warehouse-demo.yaml", "--robot", "20", "--discovery", "multicast", "--domain", "7", "--log-dir", "/logs"]
    networks:
      fleet: {ipv4_address: 172.28.7.29}

networks:
  fleet:
    driver: bridge
    ipam:
      config: [{subnet: 172.28.7.0/24}]

volumes:
  mrp-logs: {}
