#!/usr/bin/env bash
# Path-traced references of the hard-lighting scenes, with their own noise.
#   scenes/hard-lighting/make-references.sh [OUTDIR] [SPP] [RES]
# Renders every scene twice with independent seeds (1 and 2). NAME.exr is
# the seed-1 render; NAME.json holds the settings and the noise, measured
# between the two: `energy_ratio` (seed 1 / seed 2; each render's energy is
# within about |1 - ratio| / √2 of the truth) and `relmse_between` (about
# twice each render's relMSE against the truth). Existing references with
# the same settings and scene files are kept (the cache key is a SHA-256 of
# the scene's files and the settings; the JSON records the commit of the
# bdlc that made it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/build/references/hard-lighting}
spp=${2:-2048}
res=${3:-128}
bdlc=${BDLC:-$root/build/release/coordinator/bdlc}
[[ -x "$bdlc" ]] || "$root/deploy/build.sh" release
mkdir -p "$out"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
for xml in "$here"/*.xml; do
  name=$(basename "$xml" .xml)
  key=$( (cat "$xml" "$here"/*.obj; echo "$spp $res") | sha256sum | cut -c1-16)
  if [[ -f "$out/$name.json" ]] && grep -q "\"key\": \"$key\"" "$out/$name.json"; then
    echo "$name: cached"
    continue
  fi
  start=$(date +%s.%N)
  for seed in 1 2; do
    "$bdlc" render "$xml" --method pt --spp "$spp" --res "${res}x${res}" --seed "$seed" \
      -o "$out/$name-seed$seed.exr" --log-level warn
  done
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  between=$("$bdlc" compare "$out/$name-seed1.exr" "$out/$name-seed2.exr" --json)
  mv "$out/$name-seed1.exr" "$out/$name.exr"
  rm "$out/$name-seed2.exr"
  cat > "$out/$name.json" <<JSON
{"scene": "$name", "key": "$key", "method": "pt", "spp": $spp, "width": $res, "height": $res,
 "seed": 1, "seconds_for_both": $seconds, "commit": "$commit", "between_seeds": $between}
JSON
  echo "$name: $(echo "$between" | tr -d '\n' | grep -o '"energy_ratio": [0-9.e-]*'), $seconds s"
done
