#!/usr/bin/env bash
# Installs every build and test dependency of gaitswarm from Debian 12 packages.
# Idempotent: skips apt-get entirely when everything is already there.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git python3
  libeigen3-dev libboost-dev libboost-system-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libode-dev libcli11-dev libpagmo-dev libssl-dev
  clang gnuplot-nox chromium
  iproute2 jq  # tests/cluster/netns_run.sh (network namespaces as hosts, result checks)
  iptables  # the network-cut fault test (tests/integration/fault_test.cpp)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
