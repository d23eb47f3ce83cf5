#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a render: installs what is
# missing, builds (Release) when needed, then runs `bdlc` with the arguments.
#   deploy/bdlc.sh render -o out.exr --png
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# Only the executables a render runs, not the tests.
"$root/deploy/build.sh" release bdlc bdlc-worker >&2
exec "$root/build/release/coordinator/bdlc" "$@"
