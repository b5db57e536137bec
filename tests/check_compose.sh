#!/usr/bin/env bash
# docker-compose.yml is valid and has one service per demo robot plus the runner.
set -euo pipefail
cd "$1"
docker-compose -f docker-compose.yml config -q
services=$(docker-compose -f docker-compose.yml config --services | wc -l)
robots=$(grep -c '{id: ' scenarios/warehouse-demo.yaml)
echo "services: $services, demo robots: $robots"
[ "$services" -eq $((robots + 1)) ]
for id in $(grep -o '{id: [0-9]*' scenarios/warehouse-demo.yaml | grep -o '[0-9]*'); do
  docker-compose -f docker-compose.yml config --services | grep -qx "robot-$id"
done
