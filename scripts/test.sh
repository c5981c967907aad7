#!/usr/bin/env bash
# The test command: set up, lint, then the whole suite (network tests build their own
# namespaces; run as root).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
python3 -m ruff check ied tests
set +e
python3 -m pytest "$@"
rc=$?
set -e
if [ $rc -eq 5 ]; then
  echo "test.sh: pytest collected no tests; that is a failure" >&2
  exit 1
fi
exit $rc
