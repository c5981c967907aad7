# The L12 neighbourhood of the microgrid as containers, all configured from one SCD:
# the grid-state publisher and the eight relays that see a fault on L12 (R12, R21 at its
# ends; R23, R24, R25, R32, R42, R52 around bus 2). Each container speaks raw GOOSE on its
# own eth0, plugged into one internal bridge, as the IEDs of a substation LAN would.
#
#   docker compose up                          # then Ctrl-C, or `docker compose down`
#   IED_SCENARIO=configs/scenarios/l12-pole-ground.yaml docker compose up
#
# Without a Docker engine, ied/fleet/containers.py runs this same file with podman
# (docs/containers.md). --allow-root-namespace: inside a container the container's own
# network namespace looks like the root one to the link layer's guard, and this file is the
# operator's explicit consent; the network is `internal`, never the host's.
name: ied-neighbourhood

x-ied: &ied
  image: ied:latest
  build:
    context: .
    args:
      BASE: ${IED_BASE:-python:3.12-slim}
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
  grid:
    <<: *ied
    # The scenario starts once every relay answers on its status socket (compose's own
    # `service_healthy` would need healthchecks, which podman runs only under systemd); then
    # 1000 SV samples/s per merging unit, as `ied fleet` runs: what Python holds on 2 cores.
    entrypoint: [sh, -ec]
    command:
      - |
        for relay in R12 R21 R23 R24 R25 R32 R42 R52; do
          tries=0
          until ied status "$$relay" >/dev/null 2>&1; do
            tries=$$((tries + 1))
            [ "$$tries" -le 600 ] || { echo "grid: $$relay did not come up" >&2; exit 2; }
            sleep 0.1
          done
        done
        exec ied grid --scl scl/microgrid.scd --iface eth0 --allow-root-namespace \
          --scenario ${IED_SCENARIO:-configs/scenarios/l12-pole-pole.yaml} \
          --rate ${IED_RATE:-1000}
    depends_on: [r12, r21, r23, r24, r25, r32, r42, r52]
  r12:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R12 --iface eth0 --allow-root-namespace
  r21:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R21 --iface eth0 --allow-root-namespace
  r23:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R23 --iface eth0 --allow-root-namespace
  r24:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R24 --iface eth0 --allow-root-namespace
  r25:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R25 --iface eth0 --allow-root-namespace
  r32:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R32 --iface eth0 --allow-root-namespace
  r42:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R42 --iface eth0 --allow-root-namespace
  r52:
    <<: *ied
    command: relay --scl scl/microgrid.scd --ied R52 --iface eth0 --allow-root-namespace

networks:
  substation:
    internal: true

volumes:
  run:  # tmpfs: no socket outlives a run
    driver_opts: {type: tmpfs, device: tmpfs}
