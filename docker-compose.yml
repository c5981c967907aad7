# Generated from scl/microgrid.scd by `ied scl compose scl/microgrid.scd -o docker-compose.yml`; edit the SCD (or
# its generator) and regenerate, not this file (a test compares the two).
#
# The 14-bus microgrid as containers, all configured from one SCD: the grid-state publisher
# and the 40 relays. Each container speaks raw GOOSE and SV on its own eth0, plugged
# into one internal bridge, as the IEDs of a substation LAN would.
#
#   docker compose up                                       # the whole fleet (.env's profile)
#   COMPOSE_PROFILES=neighbourhood docker compose up        # R12's neighbourhood only
#   IED_SCENARIO=configs/scenarios/l12-pole-ground.yaml docker compose up
#   COMPOSE_PROFILES=fleet,tap docker compose up            # and a pcap in ./captures (tap)
#   IED_LAN_PARENT=eth1 docker compose -f docker-compose.yml -f docker-compose.lan.yml up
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
    profiles: [fleet]
    # The scenario starts once each of its relays answers on its status socket; then 1000
    # SV samples/s per merging unit, as `ied fleet` runs.
    entrypoint: [sh, -ec]
    command:
      - |
        for relay in R12 R21 R15 R51 R23 R32 R24 R42 R25 R52 R34 R43 R45 R54 R47 R74 R49 R94 R56 R65 R611 R116 R612 R126 R613 R136 R78 R87 R79 R97 R910 R109 R914 R149 R1011 R1110 R1213 R1312 R1314 R1413; do
          tries=0
          until ied status "$$relay" >/dev/null 2>&1; do
            tries=$$((tries + 1))
            [ "$$tries" -le 1200 ] || { echo "grid: $$relay did not come up" >&2; exit 2; }
            sleep 0.1
          done
        done
        exec ied grid --scl scl/microgrid.scd --iface eth0 --allow-root-namespace --scenario ${IED_SCENARIO:-configs/scenarios/l12-pole-pole.yaml} --rate ${IED_RATE:-1000}
    depends_on: [r12, r21, r15, r51, r23, r32, r24, r42, r25, r52, r34, r43, r45, r54, r47, r74, r49, r94, r56, r65, r611, r116, r612, r126, r613, r136, r78, r87, r79, r97, r910, r109, r914, r149, r1011, r1110, r1213, r1312, r1314, r1413]
  grid-neighbourhood:
    <<: *ied
    profiles: [neighbourhood]
    # The scenario starts once each of its relays answers on its status socket; then 1000
    # SV samples/s per merging unit, as `ied fleet` runs.
    entrypoint: [sh, -ec]
    command:
      - |
        for relay in R12 R21 R23 R32 R24 R42 R25 R52; do
          tries=0
          until ied status "$$relay" >/dev/null 2>&1; do
            tries=$$((tries + 1))
            [ "$$tries" -le 1200 ] || { echo "grid: $$relay did not come up" >&2; exit 2; }
            sleep 0.1
          done
        done
        exec ied grid --scl scl/microgrid.scd --iface eth0 --allow-root-namespace --scenario ${IED_SCENARIO:-configs/scenarios/l12-pole-pole.yaml} --rate ${IED_RATE:-1000}
    depends_on: [r12, r21, r23, r32, r24, r42, r25, r52]
  r12:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R12 --iface eth0 --allow-root-namespace
  r21:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R21 --iface eth0 --allow-root-namespace
  r15:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R15 --iface eth0 --allow-root-namespace
  r51:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R51 --iface eth0 --allow-root-namespace
  r23:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R23 --iface eth0 --allow-root-namespace
  r32:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R32 --iface eth0 --allow-root-namespace
  r24:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R24 --iface eth0 --allow-root-namespace
  r42:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R42 --iface eth0 --allow-root-namespace
  r25:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R25 --iface eth0 --allow-root-namespace
  r52:
    <<: *ied
    profiles: [fleet, neighbourhood]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R52 --iface eth0 --allow-root-namespace
  r34:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R34 --iface eth0 --allow-root-namespace
  r43:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R43 --iface eth0 --allow-root-namespace
  r45:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R45 --iface eth0 --allow-root-namespace
  r54:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R54 --iface eth0 --allow-root-namespace
  r47:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R47 --iface eth0 --allow-root-namespace
  r74:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R74 --iface eth0 --allow-root-namespace
  r49:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R49 --iface eth0 --allow-root-namespace
  r94:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R94 --iface eth0 --allow-root-namespace
  r56:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R56 --iface eth0 --allow-root-namespace
  r65:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R65 --iface eth0 --allow-root-namespace
  r611:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R611 --iface eth0 --allow-root-namespace
  r116:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R116 --iface eth0 --allow-root-namespace
  r612:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R612 --iface eth0 --allow-root-namespace
  r126:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R126 --iface eth0 --allow-root-namespace
  r613:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R613 --iface eth0 --allow-root-namespace
  r136:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R136 --iface eth0 --allow-root-namespace
  r78:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R78 --iface eth0 --allow-root-namespace
  r87:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R87 --iface eth0 --allow-root-namespace
  r79:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R79 --iface eth0 --allow-root-namespace
  r97:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R97 --iface eth0 --allow-root-namespace
  r910:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R910 --iface eth0 --allow-root-namespace
  r109:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R109 --iface eth0 --allow-root-namespace
  r914:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R914 --iface eth0 --allow-root-namespace
  r149:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R149 --iface eth0 --allow-root-namespace
  r1011:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1011 --iface eth0 --allow-root-namespace
  r1110:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1110 --iface eth0 --allow-root-namespace
  r1213:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1213 --iface eth0 --allow-root-namespace
  r1312:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1312 --iface eth0 --allow-root-namespace
  r1314:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1314 --iface eth0 --allow-root-namespace
  r1413:
    <<: *ied
    profiles: [fleet]
    restart: on-failure:3  # as `ied fleet` restarts a relay that dies, at most 3 times
    command: relay --scl scl/microgrid.scd --ied R1413 --iface eth0 --allow-root-namespace
  tap:
    <<: *ied
    profiles: [tap]
    # Every GOOSE and SV frame of the substation LAN, VLAN tags kept, into
    # ${IED_CAPTURE_DIR:-./captures}/substation.pcap, written as it arrives and replaced by the
    # next run. It listens before the grid starts its scenario (the grid waits for its
    # relays), so the fault is in it; the relays' first GOOSE may not be. Open it with
    #   wireshark captures/substation.pcap          (display filter: goose || sv)
    #   tshark -r captures/substation.pcap -Y goose
    #   ied decode captures/substation.pcap --scl scl/microgrid.scd     (every value by its SCL name)
    # The file belongs to root (the container's user): chown it, or read it with sudo.
    command: capture --iface eth0 --allow-root-namespace -w /captures/substation.pcap
    volumes:
      - ${IED_CAPTURE_DIR:-./captures}:/captures

networks:
  substation:
    internal: true

volumes:
  run:  # tmpfs: no socket outlives a run
    driver_opts: {type: tmpfs, device: tmpfs}
