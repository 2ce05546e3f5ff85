#!/usr/bin/env bash
# docs/audit.md's validation: `precision-dvr audit` of each real renderer on
# the held-out real volumes of ../shared/data (head-mr, headsq, walnut; the
# transparent and the iso-surface-like transfer function) and Marschner-Lobb
# (paraview-icet-N: head-mr and walnut), then the table of real and simulated SNR against the exact reference, the
# pixel agreement and the per-stage attribution (scripts/audit_table.py).
#
#   scripts/validate_audit.sh [OUT] [--size N] [--renderers "vtk-gpu vtk-fixed-point paraview-icet-2 ..."]
# (default: vtk-gpu, vtk-fixed-point, paraview-icet-2 and -4; about 40
# minutes on 2 cores at the default 200 x 200, most of it the references of
# the iso scenes at s = 256; kept audits are not run again)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="audit-validation"
size=200
renderers="vtk-gpu vtk-fixed-point paraview-icet-2 paraview-icet-4"
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --renderers) renderers="$2"; shift 2 ;;
    -*) echo "validate_audit: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
mkdir -p "$out"
cli="$here/bin/precision-dvr"
for renderer in $renderers; do
  scenes="head-mr headsq walnut marschner-lobb"
  case "$renderer" in paraview-icet-*) scenes="head-mr walnut" ;; esac
  for data in $scenes; do
    for tf in transparent iso; do
      dir="$out/$renderer/$data-$tf"
      if [ -f "$dir/audit.json" ]; then
        echo "== $renderer $data $tf: kept $dir/audit.json"
        continue
      fi
      echo "== $renderer $data $tf"
      "$cli" audit --renderer "$renderer" --data "$data" --tf "$tf" --size "$size" --out "$dir"
    done
  done
done
python3 "$here/scripts/audit_table.py" "$out" | tee "$out/table.md"
