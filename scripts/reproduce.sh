#!/usr/bin/env bash
# The landscapes of the reproduction report (docs/reproduction.md): every
# figure and number there comes from this script.
#
#   scripts/reproduce.sh [OUT] [--size N] [--ranks N] [--images]
#
# OUT (default ./reproduction) receives one folder per landscape and
# table.md, the features beside the paper's. With --images, the report's
# figures are copied to docs/images/. Renders go to the default cache
# (~/.cache/precisiondvr/renders), so a re-run costs nothing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="reproduction"
size=128
ranks=()
images=0
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --ranks) ranks=(--ranks "$2"); shift 2 ;;
    --images) images=1; shift ;;
    -*) echo "reproduce: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
mkdir -p "$out"
run() { # name, then landscape arguments
  local name="$1"; shift
  echo "== $name"
  "$here/bin/precision-dvr" "${ranks[@]}" landscape --size "$size" --quiet --overwrite --out "$out/$name" "$@"
}
for tf in transparent iso colour; do
  run "ml-$tf-ps-same" --data marschner-lobb --tf "$tf" --kind ps
  run "ml-$tf-ps-converged" --data marschner-lobb --tf "$tf" --kind ps --reference converged
  run "ml-$tf-pq-same" --data marschner-lobb --tf "$tf" --kind pq --s 2
done
# The 128^3 volumes at half the image size: their converged references
# (s = 100, p = 100, MPFR) cost 3.2 times more per ray than the 40^3 one.
run "sl-transparent-ps-converged" --data shepp-logan --tf transparent --kind ps --reference converged --size $((size / 2))
run "sl-transparent-pq-same" --data shepp-logan --tf transparent --kind pq --s 2 --size $((size / 2))
run "hydrogen-transparent-ps-converged" --data hydrogen-atom --tf transparent --kind ps --reference converged \
  --size $((size / 2))
run "hydrogen-transparent-pq-same" --data hydrogen-atom --tf transparent --kind pq --s 2 --size $((size / 2))
python3 "$here/scripts/reproduction_table.py" "$out" > "$out/table.md"
cat "$out/table.md"
if [ "$images" = 1 ]; then
  for name in ml-transparent-ps-same ml-transparent-ps-converged ml-transparent-pq-same ml-iso-ps-converged \
              sl-transparent-ps-converged hydrogen-transparent-ps-converged; do
    cp "$out/$name/landscape.png" "$here/docs/images/landscape_$name.png"
  done
  cp "$out/ml-transparent-ps-same/snr_vs_p.png" "$here/docs/images/snr_vs_p_ml-transparent-ps-same.png"
fi
