#!/usr/bin/env bash
# docker-compose.yml without a Docker engine: podman behind the real Docker Compose binary,
# the container network inside a namespace of the project's own (run as root). Arguments go
# to compose (default: up); --capture FILE records the network. Everything is taken down at
# the end, also on Ctrl-C.   sudo bash scripts/containers.sh --capture out/fleet.pcap up
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec python3 -m ied containers "$@"
