#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job on built-in data: the
# Marschner-Lobb volume rendered at p = 4..12 against a p = 100 reference,
# written as a contact sheet with each image's SNR (./precision-dvr-demo).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
exec "$here/bin/precision-dvr" "$@"
