#!/usr/bin/env bash
# Installs everything the project needs on a fresh Debian/Ubuntu machine (run as root):
# Debian packages for the lab and the interop peers, then the package with its test extras.
# Idempotent and quick when everything is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
command -v ip >/dev/null || need_apt+=(iproute2)
command -v bridge >/dev/null || need_apt+=(iproute2)
command -v tshark >/dev/null || need_apt+=(tshark)
command -v tcpdump >/dev/null || need_apt+=(tcpdump)
command -v xmllint >/dev/null || need_apt+=(libxml2-utils)
command -v dot >/dev/null || need_apt+=(graphviz)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${need_apt[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${need_apt[@]}" >/dev/null
fi

PY=${PYTHON:-python3}
if ! "$PY" -c "import ied, pytest, hypothesis, pyiec61850, open61850, matplotlib" 2>/dev/null \
   || ! "$PY" -m pip show ied >/dev/null 2>&1 \
   || [ "$("$PY" -c 'import ied,os;print(os.path.realpath(os.path.dirname(ied.__file__)))')" != "$(realpath ied)" ]; then
  echo "setup: installing the ied package with its test extras"
  "$PY" -m pip install -q --disable-pip-version-check -e '.[test,plot]'
fi
