"""docker-compose.yml from the SCD: the grid-state publisher and one service per relay IED,
so the compose file can never disagree with the SCL about who is in the fleet.

Three profiles: `fleet` (the grid and all relays; the default, from the `.env` beside the
file), `neighbourhood` (a grid service of its own and the relays of one relay's
neighbourhood: itself and every relay it subscribes to, R12's by default) and `tap` (a pcap
of the LAN's GOOSE and SV for Wireshark, `ied capture`). Each grid service waits for its
own relays' status sockets before it starts the scenario: compose's `service_healthy` would
need healthchecks, which podman runs only under systemd.

Beside it, an override file puts the `substation` network on a host NIC (macvlan), so test
sets and real IEDs on that LAN see the fleet; the internal bridge stays the default.
"""

from __future__ import annotations

from ied.relay.wiring import relay_wiring
from ied.scl.model import SclDocument, relay_names
from ied.scl.resolve import resolve_ied

HOOD_OF = "R12"  # whose neighbourhood the `neighbourhood` profile is, unless told otherwise
SCENARIO = "configs/scenarios/l12-pole-pole.yaml"  # the grid's default, as `ied fleet`'s
RATE = 1000  # SV samples/s per merging unit, as `ied fleet`
TAP_FILE = "substation.pcap"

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
#   COMPOSE_PROFILES=fleet,tap docker compose up            # and a pcap in ./captures (tap)
#   IED_LAN_PARENT=eth1 docker compose -f {file} -f {lan_file} up
#                                           # the substation network on the NIC eth1 (macvlan)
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
        exec ied {grid}
    depends_on: [{services}]
"""

_RELAY = """\
  {service}:
    <<: *ied
    profiles: [{profiles}]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: {relay}
"""

_TAP = """\
  tap:
    <<: *ied
    profiles: [tap]
    # Every GOOSE and SV frame of the substation LAN, VLAN tags kept, into
    # ${{IED_CAPTURE_DIR:-./captures}}/{tap_file}, written as it arrives and replaced by the
    # next run. It listens before the grid starts its scenario (the grid waits for its
    # relays), so the fault is in it; the relays' first GOOSE may not be. Open it with
    #   wireshark captures/{tap_file}          (display filter: goose || sv)
    #   tshark -r captures/{tap_file} -Y goose
    #   ied decode captures/{tap_file} --scl {scd}     (every value by its SCL name)
    # The file belongs to root (the container's user): chown it, or read it with sudo.
    command: {tap}
    volumes:
      - ${{IED_CAPTURE_DIR:-./captures}}:/captures
"""

_FOOTER = """
networks:
  substation:
    internal: true

volumes:
  run:  # tmpfs: no socket outlives a run
    driver_opts: {type: tmpfs, device: tmpfs}
"""

_LAN = """\
# Generated, with {file}, from {scd} by `ied scl compose {scd} -o {file}`;
# edit the SCD (or its generator) and regenerate, not this file (a test compares the two).
#
# The substation network on a host NIC instead of the internal bridge: a macvlan network
# whose parent is the NIC named by IED_LAN_PARENT, so every container has a MAC of its own
# on that LAN, and a test set, Wireshark on another port of the switch, or a real IED there
# sees the fleet's GOOSE and SV and can publish to it:
#
#   IED_LAN_PARENT=eth1 docker compose -f {file} -f {lan_file} up
#
# (or COMPOSE_FILE={file}:{lan_file} and IED_LAN_PARENT=eth1 in .env).
# The parent must be a NIC (or VLAN subinterface) dedicated to the substation LAN, never the
# host's uplink: raw frames go wherever it is plugged in. The host itself does not see its
# macvlan children (a macvlan property): watch from another machine, or with the `tap`
# service. Across hosts: docs/multi-host.md.
networks:
  substation:
    driver: macvlan
    internal: false  # Docker gives an internal macvlan a dummy parent instead of the NIC
    driver_opts:
      parent: ${{IED_LAN_PARENT:?IED_LAN_PARENT must name the NIC of the substation LAN}}
    ipam:  # GOOSE and SV need no IP; the engines want a subnet, so one that routes nowhere
      config:
        - subnet: ${{IED_LAN_SUBNET:-198.18.0.0/24}}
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


def relay_command(scd: str, name: str, iface: str) -> list[str]:
    """`ied`'s arguments for one relay. --allow-root-namespace: inside a container its own
    network namespace looks like the root one to the link layer's guard."""
    return ["relay", "--scl", scd, "--ied", name, "--iface", iface, "--allow-root-namespace"]


def grid_command(scd: str, iface: str, scenario: str = SCENARIO,
                 rate: str = str(RATE)) -> list[str]:
    """`ied`'s arguments for the grid-state publisher."""
    return ["grid", "--scl", scd, "--iface", iface, "--allow-root-namespace",
            "--scenario", scenario, "--rate", rate]


def tap_command(folder: str, iface: str) -> list[str]:
    """`ied`'s arguments for the LAN's capture."""
    return ["capture", "--iface", iface, "--allow-root-namespace", "-w", f"{folder}/{TAP_FILE}"]


def compose_text(doc: SclDocument, scd: str, *, hood_of: str, lan_file: str, file: str) -> str:
    """The compose file `file` for the document's relays, its `neighbourhood` profile that of
    `hood_of`, with `lan_file` its LAN override; `scd` is the path the containers use."""
    names = relay_names(doc)
    hood = neighbourhood(doc, hood_of)
    grid = " ".join(grid_command(scd, "eth0", f"${{IED_SCENARIO:-{SCENARIO}}}",
                                 f"${{IED_RATE:-{RATE}}}"))
    parts = [_HEADER.format(scd=scd, count=len(names), hood_name=hood_of, file=file,
                            lan_file=lan_file)]
    for service, profile, members in (("grid", "fleet", names),
                                      ("grid-neighbourhood", "neighbourhood", hood)):
        parts.append(_GRID.format(service=service, profile=profile, grid=grid,
                                  relays=" ".join(members),
                                  services=", ".join(m.lower() for m in members)))
    for name in names:
        profiles = "fleet, neighbourhood" if name in hood else "fleet"
        parts.append(_RELAY.format(service=name.lower(), profiles=profiles,
                                   relay=" ".join(relay_command(scd, name, "eth0"))))
    parts.append(_TAP.format(scd=scd, tap_file=TAP_FILE,
                             tap=" ".join(tap_command("/captures", "eth0"))))
    return "".join(parts) + _FOOTER


def lan_text(scd: str, *, file: str, lan_file: str) -> str:
    """The override `lan_file` that puts compose file `file`'s `substation` network on a
    host NIC."""
    return _LAN.format(scd=scd, file=file, lan_file=lan_file)
