#!/usr/bin/env bash
# Installs the Debian 12 packages mrp needs, skipping those already installed.
# Works as root, or through sudo for another user.
set -euo pipefail

packages=(
  cmake g++ ninja-build
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  libyaml-cpp-dev libspdlog-dev libgtest-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev
  docker-compose librsvg2-bin python3
  iproute2 nftables
)

missing=()
for p in "${packages[@]}"; do
  # No pipe into grep -q: under pipefail a writer cut off by grep's early exit fails the test.
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" != *"install ok installed"* ]]; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
