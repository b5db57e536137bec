#!/usr/bin/env python3
"""Writes docker-compose.yml: one service per robot of the demo scenario plus a watching runner,
each container with its own address on one bridge network, finding the others by multicast."""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
scenario = "scenarios/warehouse-demo.yaml"
robots = [int(m) for m in re.findall(r"\{id: (\d+),", (root / scenario).read_text())]
subnet = "172.28.7"
network = ["--discovery", "multicast", "--domain", "7"]


def command(words):
    return "[" + ", ".join(f'"{w}"' for w in words) + "]"


lines = [
    "# The demo as containers (docs/networking.md): one service per robot of",
    "# scenarios/warehouse-demo.yaml and a runner that only watches (mrp-run --watch-only), each",
    "# with its own address on the bridge network 'fleet'; they find each other by RTPS multicast",
    "# discovery, as hosts on a LAN do. Logs go to a shared volume. Regenerate with",
    "# scripts/gen-compose.py after changing the demo's robots.",
    'version: "3.8"',
    "",
    "x-agent: &agent",
    "  build: .",
    "  image: mrp:latest",
    '  volumes: ["mrp-logs:/logs"]',
    '  restart: "no"',
    "",
    "services:",
    "  runner:",
    "    <<: *agent",
    "    command: " + command(["mrp-run", scenario, "--watch-only", *network, "--log-dir", "/logs",
                               "--report", "/logs/report.json", "--svg", "/logs/demo.svg"]),
    "    networks:",
    f"      fleet: {{ipv4_address: {subnet}.2}}",
]
for i, r in enumerate(robots):
    lines += [
        f"  robot-{r}:",
        "    <<: *agent",
        "    command: " + command(["robot_agent", "--scenario", scenario, "--robot", str(r),
                                   *network, "--log-dir", "/logs"]),
        "    networks:",
        f"      fleet: {{ipv4_address: {subnet}.{10 + i}}}",
    ]
lines += [
    "",
    "networks:",
    "  fleet:",
    "    driver: bridge",
    "    ipam:",
    f"      config: [{{subnet: {subnet}.0/24}}]",
    "",
    "volumes:",
    "  mrp-logs: {}",
    "",
]
(root / "docker-compose.yml").write_text("\n".join(lines))
