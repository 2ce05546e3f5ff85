#!/usr/bin/env bash
# Our Table 4: the error models validated on scenarios held out from
# training (three real data sets from ../shared/data, two transfer functions
# each). For each scenario it renders the full p-s landscape (converged
# reference) and p-q landscape (same-s reference) as ground truth, fits the
# instance (p-s and p-q) and hybrid (p-s, fp64 images) models with as few
# images as they need, and compares every model with every landscape point.
# The mean model is Table 3's over the training landscapes of
# scripts/reproduce.sh (TRAINING, default ./reproduction); every fit starts
# from it (the hybrid model takes its V). Both model forms are validated:
# the paper's (NAME-instance-ps.json, ...) and ours, the octave form
# (NAME-octave-instance-ps.json, ..., from mean-model-octave.json).
#
# With --descriptors MODEL (scripts/train_descriptor_model.sh), also the
# octave mean model of each scene from its descriptors, and the hybrid
# model with that V (NAME-octave-descriptor-ps.json, NAME-octave-dhybrid-ps.json).
#
#   scripts/validate_models.sh [OUT] [--training DIR] [--size N] [--descriptors MODEL]
# (about 15 minutes on 2 cores cold, measured while another job shared them;
# seconds from the render cache)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="validation"
training="reproduction"
size=48
descriptors=""
while [ $# -gt 0 ]; do
  case "$1" in
    --training) training="$2"; shift 2 ;;
    --descriptors) descriptors="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    -*) echo "validate_models: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
mkdir -p "$out"
cli="$here/bin/precision-dvr"
# Our mean model (Table 3) first: the base of every fit (the hybrid model's V).
"$cli" fit --fit mean --form paper --training "$training" --out "$out/mean-model.json" --overwrite \
  | tee "$out/table3.md"
"$cli" fit --fit mean --form octave --training "$training" --out "$out/mean-model-octave.json" --overwrite \
  | tee "$out/table3-octave.md"
# head-mr is 8-bit: p-s only (the paper leaves q < 8 out of p-q validation).
for data in head-mr headsq walnut; do
  for tf in transparent iso; do
    name="$data-$tf"
    echo "== $name"
    common=(--data "$data" --tf "$tf" --size "$size")
    "$cli" landscape "${common[@]}" --kind ps --reference converged --quiet --overwrite --out "$out/$name-ps"
    if [ "$data" != head-mr ]; then
      "$cli" landscape "${common[@]}" --kind pq --s 2 --quiet --overwrite --out "$out/$name-pq"
    fi
    for form in paper octave; do
      if [ "$form" = paper ]; then prefix="$name"; mean="$out/mean-model.json"
      else prefix="$name-octave"; mean="$out/mean-model-octave.json"; fi
      fit=("$cli" fit "${common[@]}" --form "$form" --base "$mean" --overwrite)
      "${fit[@]}" --fit instance --landscape ps --out "$out/$prefix-instance-ps.json"
      if [ "$data" != head-mr ]; then
        "${fit[@]}" --fit instance --landscape pq --s 2 --out "$out/$prefix-instance-pq.json"
      fi
      "${fit[@]}" --fit hybrid --hybrid-format fp64 --out "$out/$prefix-hybrid-ps.json"
    done
    if [ -n "$descriptors" ]; then
      "$cli" fit "${common[@]}" --fit mean --descriptors "$descriptors" --overwrite \
        --out "$out/$name-octave-descriptor-ps.json"
      "$cli" fit "${common[@]}" --form octave --base "$out/$name-octave-descriptor-ps.json" --fit hybrid \
        --hybrid-format fp64 --overwrite --out "$out/$name-octave-dhybrid-ps.json"
    fi
  done
done
"$cli" --run "$here/scripts/validation_table.py" "$out" | tee "$out/table4.md"
# The advice check on the same landscapes (failure rate and waste of the
# advisor's smallest p, per model kind).
"$cli" --run "$here/scripts/advice_table.py" "$out" | tee "$out/advice.md"
