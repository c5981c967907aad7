#!/usr/bin/env bash
# The main job on its built-in default: set up, then run it (as root: it builds network
# namespaces). Output lands in ./out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec python3 -m ied fleet "$@"
