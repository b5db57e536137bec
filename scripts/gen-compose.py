#!/usr/bin/env python3
"""Writes docker-compose.yml: one service per robot of the demo scenario plus a watching runner."""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
scenario = "scenarios/warehouse-demo.yaml"
robots = [int(m) for m in re.findall(r"\{id: (\d+),", (root / scenario).read_text())]
lines = [
    "# The demo as containers: one service per robot of scenarios/warehouse-demo.yaml and a",
    "# runner that only watches (mrp-run --watch-only). DDS runs over loopback UDP, so every",
    "# service shares the host network; logs go to a shared volume. Regenerate with",
    "# scripts/gen-compose.py after changing the demo's robots.",
    'version: "3.8"',
    "",
    "x-agent: &agent",
    "  build: .",
    "  image: mrp:latest",
    "  network_mode: host",
    '  volumes: ["mrp-logs:/logs"]',
    '  restart: "no"',
    "",
    "services:",
    "  runner:",
    "    <<: *agent",
    f'    command: ["mrp-run", "{scenario}", "--watch-only", "--domain", "7",',
    '              "--log-dir", "/logs", "--report", "/logs/report.json", "--svg", "/logs/demo.svg"]',
]
for r in robots:
    lines += [
        f"  robot-{r}:",
        "    <<: *agent",
        f'    command: ["robot_agent", "--scenario", "{scenario}", "--robot", "{r}", "--domain", "7", "--log-dir", "/logs"]',
    ]
lines += ["", "volumes:", "  mrp-logs: {}", ""]
(root / "docker-compose.yml").write_text("\n".join(lines))
