#!/usr/bin/env bash
# docker-compose.yml is valid and has one service per demo robot plus the runner.
set -euo pipefail
cd "$1"
docker-compose -f docker-compose.yml config -q
services=$(docker-compose -f docker-compose.yml config --services)
count=$(printf '%s\n' "$services" | wc -l)
robots=$(grep -c '{id: ' scenarios/warehouse-demo.yaml)
echo "services: $count, demo robots: $robots"
[ "$count" -eq $((robots + 1)) ]
# Here-strings, not pipes: grep -q exits at its first match, and under pipefail the writer's
# broken pipe failed the check (1 run in 150 beside a loaded machine: "no service robot-12").
grep -qx runner <<<"$services"
for id in $(grep -o '{id: [0-9]*' scenarios/warehouse-demo.yaml | grep -o '[0-9]*'); do
  if ! grep -qx "robot-$id" <<<"$services"; then
    echo "no service robot-$id"
    exit 1
  fi
done
# Each container has its own address on the bridge network and finds the others by multicast.
config=$(docker-compose -f docker-compose.yml config)
if grep -q 'network_mode' <<<"$config"; then
  echo "a service shares the host's network"
  exit 1
fi
addresses=$(grep -o 'ipv4_address: 172\.28\.7\.[0-9]*' <<<"$config" | sort -u | wc -l)
multicast=$(grep -cx -- '    - multicast' <<<"$config")
echo "distinct addresses: $addresses, multicast commands: $multicast"
[ "$addresses" -eq "$count" ] && [ "$multicast" -eq "$count" ]
# The image: a build stage and a slim runtime stage without compilers or headers, not root.
[ "$(grep -c '^FROM ' Dockerfile)" -eq 2 ]
runtime=$(sed -n '/^FROM debian:bookworm-slim AS runtime/,$p' Dockerfile)
[ -n "$runtime" ] || { echo "no slim runtime stage"; exit 1; }
if grep -qE -- '-dev|g\+\+|cmake' <<<"$runtime"; then
  echo "the runtime stage installs build tools"
  exit 1
fi
user=$(grep '^USER ' Dockerfile | tail -1 | awk '{print $2}')
[ -n "$user" ] && [ "$user" != root ] && [ "$user" != 0 ] || { echo "the image runs as root"; exit 1; }
echo "compose and image: ok"
