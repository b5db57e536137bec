#!/usr/bin/env python3
"""Turns bench/run_agents_suite.sh JSON lines into the markdown table of docs/benchmarks.md."""
import json
import sys


def fmt(v, digits=2):
    return "-" if v is None or v == -1 or v == -1.0 else f"{v:.{digits}f}"


print("| discovery | N | result | discovery s | acknowledged plans s | planning after discovery s | "
      "agent RSS MB (mean) | agent PSS MB (mean) | messages sent | replans | planned SOC | in-process PP SOC | executed SOC | collisions | "
      "UDP in / out / receive-buffer drops |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for line in open(sys.argv[1]):
    if not line.strip():
        continue
    r = json.loads(line)
    mem = r.get("agent_memory") or {}
    after = r["planned_s"] - r["discovery_s"] if r["planned_s"] > 0 and r["discovery_s"] > 0 else None
    result = "ok" if r["success"] else "failed: " + r["failure"][:60]
    u = r.get("udp")
    udp = f"{u['in']} / {u['out']} / {u['rcvbuf_errors']}" if u else "-"
    print(f"| {r['discovery']} | {r['N']} | {result} | {fmt(r['discovery_s'])} | {fmt(r['planned_s'])} | "
          f"{fmt(after)} | {fmt(mem.get('rss_kb_mean', 0) / 1024, 1) if mem else '-'} | "
          f"{fmt(mem.get('pss_kb_mean', 0) / 1024, 1) if mem else '-'} | {r['messages_sent']} | {r['replans']} | "
          f"{r['planned_sum_of_costs']} | {r['in_process_sum_of_costs']} | {r['sum_of_costs']} | {r['collisions']} | "
          f"{udp} |")
