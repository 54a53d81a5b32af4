#!/usr/bin/env bash
# Installs the Debian 12 packages ExoGuard builds against, only those that are missing.
# Run as root (or with sudo). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libsimbody-dev libeigen3-dev libsundials-dev coinor-libipopt-dev libsvm-dev
  libboost-test-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  libopenmpi-dev openmpi-bin gnuplot-nox python3 zlib1g-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  clang libclang-rt-dev
  chromium  # the 3-D motion viewer's test opens it headless (tests/cli/check_viewer_chromium.py)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "all ExoGuard build dependencies are installed"
fi
