#!/usr/bin/env bash
# Installs the Debian packages groundhog builds with, only those that are missing.
# As root it runs apt-get; otherwise it prints the one command that would.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbox2d-dev libeigen3-dev libpng-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libboost-graph-dev
)
# The fuzzers and the sanitizer runtime come with clang.
if [[ "${GROUNDHOG_WITH_CLANG:-0}" == 1 ]]; then
  packages+=(clang libclang-rt-14-dev)
fi
# The Python module (Debian's python3), its tests and examples (tools/test.sh asks for them).
if [[ "${GROUNDHOG_WITH_PYTHON:-0}" == 1 ]]; then
  packages+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)
fi
# Headless Chromium for the browser test of report.html (tools/test.sh asks for it).
if [[ "${GROUNDHOG_WITH_BROWSER:-0}" == 1 ]]; then
  packages+=(chromium)
fi
# The slurm test's one-node cluster (tools/test.sh asks for it).
if [[ "${GROUNDHOG_WITH_SLURM:-0}" == 1 ]]; then
  packages+=(slurm-wlm munge)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "groundhog needs these Debian packages: ${missing[*]}" >&2
  echo "Install them with:  sudo sh -c '$cmd'" >&2
  exit 1
fi

echo "Installing ${missing[*]}" >&2
# Slurm's and munge's packages would start their daemons: the slurm test starts its own cluster, with
# its own key and configuration, and nothing of the machine's should run. A policy-rc.d refusing every
# start, for the install only, unless the machine has one of its own.
policy=/usr/sbin/policy-rc.d
if [[ ! -e $policy ]]; then
  printf '#!/bin/sh\nexit 101\n' >"$policy"
  chmod 0755 "$policy"
  trap 'rm -f "$policy"' EXIT
fi
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
