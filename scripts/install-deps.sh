#!/usr/bin/env bash
# Installs every Debian 12 package that raves-calib's build, tests and benchmarks need. Idempotent: it only
# calls apt-get when a package is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev libtbb-dev libnanoflann-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev liblzf-dev
  libsqlite3-dev liblz4-dev libzstd-dev libbz2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium  # headless rendering test of the HTML report
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
