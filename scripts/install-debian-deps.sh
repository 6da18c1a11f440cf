#!/usr/bin/env bash
# Installs what forkbench needs to build, test and report on Debian 12 (run as root).
# Skips apt entirely when everything is already installed.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libsimbody-dev libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libassimp-dev
  libfftw3-dev nlohmann-json3-dev libcli11-dev libboost-dev
  libplplot-dev plplot-driver-cairo libcairo2-dev libssl-dev
  libgtest-dev libbenchmark-dev poppler-utils libceres-dev libvalijson-dev
  libblas3 liblapack3
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
