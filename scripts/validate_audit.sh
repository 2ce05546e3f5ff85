#!/usr/bin/env bash
# docs/audit.md's validation: `precision-dvr audit` of each real renderer on
# the held-out real volumes of ../shared/data (head-mr, headsq, walnut; the
# transparent and the iso-surface-like transfer function) and Marschner-Lobb
# (paraview-icet-N: head-mr and walnut), then the table of real and simulated SNR against the exact reference, the
# pixel agreement and the per-stage attribution (scripts/audit_table.py).
#
#   scripts/validate_audit.sh [OUT] [--size N] [--renderers "vtk-gpu vtk-fixed-point paraview-icet-2 ..."]
#                             [--shade] [--scenes "head-mr walnut ..."]
# (default: vtk-gpu, vtk-fixed-point, paraview-icet-2 and -4; about 40
# minutes on 2 cores at the default 200 x 200, most of it the references of
# the iso scenes at s = 256; kept audits are not run again)
#
# --shade: the lit versions of the scenes instead (Shade with VTK's default
# material, once by the headlight and once by the light kit; the folders end
# in -headlight and -light-kit), for vtk-fixed-point unless --renderers says
# otherwise (the profiles that do not compute Shade refuse it).
# --scenes: only these of the renderer's scenes (a reduced run).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="audit-validation"
size=200
renderers=""
shade=0
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --renderers) renderers="$2"; shift 2 ;;
    --shade) shade=1; shift ;;
    --scenes) only="$2"; shift 2 ;;
    -*) echo "validate_audit: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
if [ -z "$renderers" ]; then
  if [ "$shade" = 1 ]; then renderers="vtk-fixed-point"; else renderers="vtk-gpu vtk-fixed-point paraview-icet-2 paraview-icet-4"; fi
fi
lightings="unlit"
if [ "$shade" = 1 ]; then lightings="headlight light-kit"; fi
mkdir -p "$out"
cli="$here/bin/precision-dvr"
for renderer in $renderers; do
  scenes="head-mr headsq walnut marschner-lobb"
  case "$renderer" in paraview-icet-*) scenes="head-mr walnut" ;; esac
  for data in $scenes; do
    if [ -n "$only" ] && ! [[ " $only " == *" $data "* ]]; then
      continue
    fi
    for tf in transparent iso; do
      for lighting in $lightings; do
        dir="$out/$renderer/$data-$tf"
        lit=()
        case "$lighting" in
          headlight) dir="$dir-headlight"; lit=(--shade) ;;
          light-kit) dir="$dir-light-kit"; lit=(--shade --light-kit) ;;
        esac
        if [ -f "$dir/audit.json" ]; then
          echo "== $renderer $data $tf $lighting: kept $dir/audit.json"
          continue
        fi
        echo "== $renderer $data $tf $lighting"
        "$cli" audit --renderer "$renderer" --data "$data" --tf "$tf" --size "$size" "${lit[@]}" --out "$dir"
      done
    done
  done
done
python3 "$here/scripts/audit_table.py" "$out" | tee "$out/table.md"
