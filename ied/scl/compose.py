"""docker-compose.yml from the SCD: the grid-state publisher and one service per relay IED,
so the compose file can never disagree with the SCL about who is in the fleet.

Two profiles: `fleet` (the grid and all relays; the default, from the `.env` beside the
file) and `neighbourhood` (a grid service of its own and the relays of one relay's
neighbourhood: itself and every relay it subscribes to, R12's by default). Each grid
service waits for its own relays' status sockets before it starts the scenario: compose's
`service_healthy` would need healthchecks, which podman runs only under systemd.
"""

from __future__ import annotations

from ied.relay.wiring import relay_wiring
from ied.scl.model import SclDocument
from ied.scl.resolve import resolve_ied

RELAY_TYPE = "relay"

_HEADER = """\
# Generated from {scd} by `ied scl compose {scd} -o docker-compose.yml`; edit the SCD (or
# its generator) and regenerate, not this file (a test compares the two).
#
# The 14-bus microgrid as containers, all configured from one SCD: the grid-state publisher
# and the {count} relays. Each container speaks raw GOOSE and SV on its own eth0, plugged
# into one internal bridge, as the IEDs of a substation LAN would.
#
#   docker compose up                                       # the whole fleet (.env's profile)
#   COMPOSE_PROFILES=neighbourhood docker compose up        # {hood_name}'s neighbourhood only
#   IED_SCENARIO=configs/scenarios/l12-pole-ground.yaml docker compose up
#
# Without a Docker engine, scripts/containers.sh runs this same file with podman
# (docs/containers.md). --allow-root-namespace: inside a container the container's own
# network namespace looks like the root one to the link layer's guard, and this file is the
# operator's explicit consent; the network is `internal`, never the host's.
name: ied-microgrid

x-ied: &ied
  image: ied:latest
  build:
    context: .
    args:
      BASE: ${{IED_BASE:-python:3.12-slim}}
  init: true  # Python as PID 1 would ignore SIGTERM
  stop_grace_period: 5s
  cap_add: [NET_RAW, NET_ADMIN]
  sysctls:
    net.ipv6.conf.all.disable_ipv6: 1  # keeps the substation LAN to GOOSE and SV
  networks: [substation]
  volumes:
    # The checkout's SCD and grid description win over the copies baked into the image,
    # so editing them needs no rebuild.
    - ./scl:/opt/ied/scl:ro
    - ./configs:/opt/ied/configs:ro
    # The relays' status sockets (`ied status R12`), seen by every container of the LAN.
    - run:/run/ied

services:
"""

_GRID = """\
  {service}:
    <<: *ied
    profiles: [{profile}]
    # The scenario starts once each of its relays answers on its status socket; then 1000
    # SV samples/s per merging unit, as `ied fleet` runs.
    entrypoint: [sh, -ec]
    command:
      - |
        for relay in {relays}; do
          tries=0
          until ied status "$$relay" >/dev/null 2>&1; do
            tries=$$((tries + 1))
            [ "$$tries" -le 1200 ] || {{ echo "grid: $$relay did not come up" >&2; exit 2; }}
            sleep 0.1
          done
        done
        exec ied grid --scl {scd} --iface eth0 --allow-root-namespace \\
          --scenario ${{IED_SCENARIO:-configs/scenarios/l12-pole-pole.yaml}} \\
          --rate ${{IED_RATE:-1000}}
    depends_on: [{services}]
"""

_RELAY = """\
  {service}:
    <<: *ied
    profiles: [{profiles}]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl {scd} --ied {name} --iface eth0 --allow-root-namespace
"""

_FOOTER = """
networks:
  substation:
    internal: true

volumes:
  run:  # tmpfs: no socket outlives a run
    driver_opts: {type: tmpfs, device: tmpfs}
"""

ENV_FILE = """\
# Read by docker compose beside docker-compose.yml: the profile `docker compose up` runs.
# COMPOSE_PROFILES=neighbourhood in the environment runs R12's neighbourhood instead.
COMPOSE_PROFILES=fleet
"""


def neighbourhood(doc: SclDocument, relay: str) -> list[str]:
    """The relay and every relay it subscribes to (its Fig. 7 neighbours), in SCD order."""
    names = {relay, *relay_wiring(resolve_ied(doc, relay)).roles.names}
    return [ied.name for ied in doc.ieds if ied.name in names]


def compose_text(doc: SclDocument, scd: str, hood_of: str = "R12") -> str:
    """The compose file for the document's relays; `scd` is the path the containers use."""
    relays = [ied.name for ied in doc.ieds if ied.type == RELAY_TYPE]
    hood = neighbourhood(doc, hood_of)
    parts = [_HEADER.format(scd=scd, count=len(relays), hood_name=hood_of)]
    for service, profile, members in (("grid", "fleet", relays),
                                      ("grid-neighbourhood", "neighbourhood", hood)):
        parts.append(_GRID.format(service=service, profile=profile, scd=scd,
                                  relays=" ".join(members),
                                  services=", ".join(m.lower() for m in members)))
    for name in relays:
        profiles = "fleet, neighbourhood" if name in hood else "fleet"
        parts.append(_RELAY.format(service=name.lower(), profiles=profiles, scd=scd,
                                   name=name))
    return "".join(parts) + _FOOTER
