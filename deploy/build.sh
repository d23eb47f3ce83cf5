#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds bdlc.
#   deploy/build.sh [PRESET [TARGET...]]   PRESET: release (default), debug, asan, fuzz;
#                                          TARGETs: only these (default: everything)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
preset=${1:-release}
targets=("${@:2}")
if [[ "$preset" == fuzz ]]; then BDLC_WITH_FUZZ=1; else BDLC_WITH_FUZZ=${BDLC_WITH_FUZZ:-0}; fi
BDLC_WITH_FUZZ=$BDLC_WITH_FUZZ "$root/deploy/install-deps.sh"
cd "$root"
if [[ ! -f "build/$preset/build.ninja" ]]; then
  cmake --preset "$preset" >/dev/null
fi
# Two jobs per core at most: the machines have 24 GB for 2 cores, plenty
# for g++ at -j2, while more jobs only thrash.
cmake --build --preset "$preset" -j "${BDLC_JOBS:-$(nproc)}" ${targets[@]+--target "${targets[@]}"}
