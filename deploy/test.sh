#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a test run: installs what is
# missing, builds (Release), runs the whole suite, then a bounded fuzzing
# smoke run of the scene parser.
#   deploy/test.sh            everything
#   deploy/test.sh fast       only tests not labelled slow
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-all}
BDLC_WITH_FUZZ=1 "$root/deploy/build.sh" release
cd "$root"
if [[ "$mode" == fast ]]; then
  ctest --preset fast -j "$(nproc)"
  exit 0
fi
ctest --preset release -j "$(nproc)"
"$root/deploy/fuzz.sh" 60
