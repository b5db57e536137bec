#!/usr/bin/env python3
"""Runs docker-compose.yml's services without a Docker engine: each service's command in a
network namespace of its own with the service's address on one bridge (as Docker's bridge
network gives each container), the build tree's binaries for the image's, a temporary folder
for the logs volume. Passes if the watching runner reports every robot arrived with 0
collisions. Needs root (exit 77, skipped, without it)."""

import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

SOURCE = pathlib.Path(__file__).resolve().parent.parent
PREFIX = "mrpcompose-"


def services(compose_text):
    """(name, command words, address) of each service, from the generated compose file."""
    out = []
    for block in re.split(r"\n  (?=[a-z0-9-]+:\n)", compose_text.split("\nservices:\n")[1]):
        name = block.split(":")[0].strip()
        command = re.search(r"command: (\[.*\])", block)
        address = re.search(r"ipv4_address: ([0-9.]+)", block)
        if command and address:
            out.append((name, json.loads(command.group(1)), address.group(1)))
    return out


def ip(*args, ns=None, check=True):
    cmd = ["ip"] + (["-n", ns] if ns else []) + list(args)
    return subprocess.run(cmd, check=check, capture_output=True, text=True)


def remove_namespaces():
    for name in os.listdir("/run/netns") if os.path.isdir("/run/netns") else []:
        if name.startswith(PREFIX):
            ip("netns", "del", name, check=False)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--timeout", type=float, default=240)
    args = ap.parse_args()
    if os.geteuid() != 0:
        print("skipped: network namespaces need root")
        return 77
    build = pathlib.Path(args.build_dir).resolve()
    binaries = {"mrp-run": build / "runner" / "mrp-run",
                "robot_agent": build / "robot_agent" / "robot_agent"}
    found = services((SOURCE / "docker-compose.yml").read_text())
    assert found, "no services found in docker-compose.yml"
    logs = pathlib.Path(tempfile.mkdtemp(prefix="mrp-compose-"))
    remove_namespaces()
    lan = PREFIX + "lan"
    procs = []
    try:
        ip("netns", "add", lan)
        ip("link", "add", "br0", "type", "bridge", "mcast_snooping", "0", ns=lan)
        ip("link", "set", "br0", "up", ns=lan)
        for i, (name, command, address) in enumerate(found):
            ns = PREFIX + name
            ip("netns", "add", ns)
            ip("link", "add", "c%d" % i, "type", "veth", "peer", "name", "eth0", "netns", ns, ns=lan)
            ip("link", "set", "c%d" % i, "master", "br0", "up", ns=lan)
            ip("addr", "add", address + "/24", "dev", "eth0", ns=ns)
            ip("link", "set", "eth0", "up", ns=ns)
            ip("link", "set", "lo", "up", ns=ns)
            # Docker gives each container a default route; multicast needs one.
            ip("route", "add", "default", "dev", "eth0", ns=ns)
            words = [str(binaries.get(w, w)) if j == 0 else w.replace("/logs", str(logs))
                     for j, w in enumerate(command)]
            out = open(logs / (name + ".console"), "w")
            procs.append((name, subprocess.Popen(["ip", "netns", "exec", ns] + words, cwd=SOURCE,
                                                 stdout=out, stderr=subprocess.STDOUT)))
        runner = dict(procs)["runner"]
        code = runner.wait(timeout=args.timeout)
        report = json.loads((logs / "report.json").read_text())
        print("runner exit {}, arrived {}/{}, collisions {}, network {}".format(
            code, report["arrived"], report["robots_count"], report["collisions"],
            report["network"]["discovery"]))
        ok = (code == 0 and report["collisions"] == 0
              and report["arrived"] == report["robots_count"] == len(found) - 1)
        return 0 if ok else 1
    finally:
        for _, p in procs:
            if p.poll() is None:
                p.kill()
            p.wait()
        remove_namespaces()


if __name__ == "__main__":
    sys.exit(main())
