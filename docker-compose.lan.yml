# Generated, with docker-compose.yml, from scl/microgrid.scd by `ied scl compose scl/microgrid.scd -o docker-compose.yml`;
# edit the SCD (or its generator) and regenerate, not this file (a test compares the two).
#
# The substation network on a host NIC instead of the internal bridge: a macvlan network
# whose parent is the NIC named by IED_LAN_PARENT, so every container has a MAC of its own
# on that LAN, and a test set, Wireshark on another port of the switch, or a real IED there
# sees the fleet's GOOSE and SV and can publish to it:
#
#   IED_LAN_PARENT=eth1 docker compose -f docker-compose.yml -f docker-compose.lan.yml up
#
# (or COMPOSE_FILE=docker-compose.yml:docker-compose.lan.yml and IED_LAN_PARENT=eth1 in .env).
# The parent must be a NIC (or VLAN subinterface) dedicated to the substation LAN, never the
# host's uplink: raw frames go wherever it is plugged in. The host itself does not see its
# macvlan children (a macvlan property): watch from another machine, or with the `tap`
# service. Across hosts: docs/multi-host.md.
networks:
  substation:
    driver: macvlan
    internal: false  # Docker gives an internal macvlan a dummy parent instead of the NIC
    driver_opts:
      parent: ${IED_LAN_PARENT:?IED_LAN_PARENT must name the NIC of the substation LAN}
    ipam:  # GOOSE and SV need no IP; the engines want a subnet, so one that routes nowhere
      config:
        - subnet: ${IED_LAN_SUBNET:-198.18.0.0/24}
