#!/usr/bin/env bash
# Training landscapes for the descriptor mean model (issue 15 item 2,
# docs/models.md): p-s landscapes against the converged reference for many
# scenarios that the validation never sees: the analytic sources and the
# simulated volumes of ../shared/data, each with the three presets and the
# five training transfer functions of Data/TrainingTransferFunctions. Then
# the descriptor model itself (precision-dvr fit --fit descriptors), with
# its leave-one-scene-out errors.
#
#   scripts/train_descriptor_model.sh [OUT] [--size N]
# (about 15 minutes on 2 cores cold; seconds from the render cache)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="descriptor-training"
size=48
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    -*) echo "train_descriptor_model: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
mkdir -p "$out"
cli="$here/bin/precision-dvr"
tfs=(transparent iso colour)
for f in "$here"/Data/TrainingTransferFunctions/*.json; do
  tfs+=("$f")
done
for data in marschner-lobb neghip iron-protein hydrogen-orbital shepp-logan hydrogen-atom; do
  # The 128^3 volumes at half the image size, as in scripts/reproduce.sh.
  s="$size"
  case "$data" in shepp-logan|hydrogen-atom) s=$((size / 2)) ;; esac
  for tf in "${tfs[@]}"; do
    name="$data-$(basename "$tf" .json)"
    echo "== $name"
    "$cli" landscape --data "$data" --tf "$tf" --tf-normalized --size "$s" --kind ps --reference converged \
      --quiet --overwrite --out "$out/$name-ps-converged" | tail -1
  done
done
# The descriptor model, its rise shape from the octave mean model of
# scripts/reproduce.sh's training scenes (MeanParameters(octave)).
"$cli" fit --fit descriptors --training "$out" --out "$out/descriptor-model.json" --overwrite \
  | tee "$out/descriptor-model.md"
