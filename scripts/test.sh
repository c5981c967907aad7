#!/usr/bin/env bash
# The test command: set up, lint, then the whole suite twice. First on the C accelerator
# (network tests build their own namespaces; run as root), then with IED_PURE_PYTHON=1 on the
# Python reference alone, where tests/conftest.py leaves out the namespace (netns) tests and
# the benches. Arguments go to both pytest runs. Fails if either pass fails; a pass that
# collects no tests fails too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
python3 -m ruff check ied tests

status=0
run_pass() {  # run_pass NAME COMMAND...: the pass's exit code, kept if it is the first failure
  local name=$1 rc=0
  shift
  echo "test.sh: the $name pass" >&2
  "$@" || rc=$?
  if [ $rc -eq 5 ]; then
    echo "test.sh: the $name pass collected no tests; that is a failure" >&2
    rc=1
  fi
  if [ $rc -ne 0 ] && [ $status -eq 0 ]; then
    status=$rc
  fi
}
run_pass C env -u IED_PURE_PYTHON python3 -m pytest "$@"
run_pass pure-Python env IED_PURE_PYTHON=1 python3 -m pytest "$@"
exit $status
