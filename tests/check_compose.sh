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
