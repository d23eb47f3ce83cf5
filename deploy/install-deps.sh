#!/usr/bin/env bash
# Installs, from Debian 12's archive, every package bdlc needs to build and test.
# Idempotent: packages already present are left alone and apt is not even asked.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git
  # rendering
  libembree-dev libtbb-dev libopenexr-dev libimath-dev zlib1g-dev
  libtinyobjloader-dev libpugixml-dev libstb-dev libpcg-cpp-dev
  # content digests (SHA-256) of the frame's shared data
  libssl-dev
  # compression of the frame data on the wire
  libzstd-dev
  # logs, config, command line, JSON
  libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  # wire
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # cluster submission, tested on a private single-node Slurm (deploy/slurm/)
  munge slurmctld slurmd slurm-client
  # the bench report's screenshot test opens report.html in headless Chromium
  chromium fonts-dejavu-core
)
# The fuzz target is built with clang's libFuzzer; optional for a plain build.
if [[ "${BDLC_WITH_FUZZ:-1}" == 1 ]]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if (( ${#missing[@]} == 0 )); then
  exit 0
fi

echo "bdlc: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) != 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
