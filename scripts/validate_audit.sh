#!/usr/bin/env bash
# docs/audit.md's validation: `precision-dvr audit` of each real renderer on
# the held-out real volumes of ../shared/data (head-mr, headsq, walnut; the
# transparent and the iso-surface-like transfer function) and Marschner-Lobb
# (paraview-icet-N: head-mr and walnut), then the table of real and simulated SNR against the exact reference, the
# pixel agreement and the per-stage attribution (scripts/audit_table.py).
#
#   scripts/validate_audit.sh [OUT] [--size N] [--renderers "vtk-gpu vtk-fixed-point paraview-icet-2 ..."]
#       [--lighting "unlit headlight light-kit"] [--scenes "head-mr walnut ..."] [--tfs "transparent iso"]
# (default: vtk-gpu, vtk-fixed-point, paraview-icet-2 and -4, unlit, every
# scene and both transfer functions; about 40 minutes on 2 cores at the
# default 200 x 200, most of it the references of the iso scenes at s =
# 256; kept audits are not run again). --lighting headlight / light-kit
# audits the shaded scenes (--shade, VTK's material; the light kit with
# --light-kit) into OUT/RENDERER-headlight/... and OUT/RENDERER-light-kit/...
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="audit-validation"
size=200
renderers="vtk-gpu vtk-fixed-point paraview-icet-2 paraview-icet-4"
lighting="unlit"
only_scenes=""
tfs="transparent iso"
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --renderers) renderers="$2"; shift 2 ;;
    --lighting) lighting="$2"; shift 2 ;;
    --scenes) only_scenes="$2"; shift 2 ;;
    --tfs) tfs="$2"; shift 2 ;;
    -*) echo "validate_audit: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
mkdir -p "$out"
cli="$here/bin/precision-dvr"
for light in $lighting; do
  case "$light" in
    unlit) suffix=""; lit=() ;;
    headlight) suffix="-headlight"; lit=(--shade) ;;
    light-kit) suffix="-light-kit"; lit=(--shade --light-kit) ;;
    *) echo "validate_audit: --lighting takes unlit, headlight and light-kit, not $light" >&2; exit 2 ;;
  esac
  for renderer in $renderers; do
    scenes="head-mr headsq walnut marschner-lobb"
    case "$renderer" in paraview-icet-*) scenes="head-mr walnut" ;; esac
    [ -n "$only_scenes" ] && scenes="$only_scenes"
    for data in $scenes; do
      for tf in $tfs; do
        dir="$out/$renderer$suffix/$data-$tf"
        if [ -f "$dir/audit.json" ]; then
          echo "== $renderer $light $data $tf: kept $dir/audit.json"
          continue
        fi
        echo "== $renderer $light $data $tf"
        "$cli" audit --renderer "$renderer" --data "$data" --tf "$tf" --size "$size" ${lit[@]+"${lit[@]}"} --out "$dir"
      done
    done
  done
done
python3 "$here/scripts/audit_table.py" "$out" | tee "$out/table.md"
