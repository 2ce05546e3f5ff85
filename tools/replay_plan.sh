#!/usr/bin/env bash
# Replays the octave form's p-s instance procedure on every p-s landscape of
# a training folder (scripts/reproduce.sh's) with ReplayInstanceFit, and
# prints the mean |model - landscape| over the scenes with each scene's
# error and images: how a plan option changes the procedure, judged on
# training data only (docs/models.md).
#
#   tools/replay_plan.sh TRAINING [ReplayInstanceFit plan options...]
#   e.g. tools/replay_plan.sh reproduction --rise-step 2
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
replay="${PRECISIONDVR_BUILD:-$here/build}/bin/ReplayInstanceFit"
dir="$1"
shift
total=0
n=0
line=""
for d in "$dir"/*-ps-converged; do
  [ -f "$d/landscape.csv" ] || continue
  l=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['ray_length'])" "$d/features.json")
  r=$("$replay" ps "$d/landscape.csv" "$l" --form octave "$@" | head -1)
  e=$(echo "$r" | sed -E 's/.*landscape\| ([0-9.]+) dB.*/\1/')
  images=$(echo "$r" | sed -E 's/.*points, ([0-9]+) images.*/\1/')
  line="$line $(basename "$d" -ps-converged): $e dB ($images images)"
  total=$(python3 -c "print($total + $e)")
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "replay_plan: no *-ps-converged landscapes in $dir" >&2; exit 1; }
python3 -c "print('mean %.2f dB over %d scenes:' % ($total / $n, $n), end='')"
echo "$line"
