"""Kubernetes manifests from the SCD: the compose file's fleet as pods on a Multus macvlan
network, so a cluster spreads the IEDs over nodes that share the substation LAN.

One NetworkAttachmentDefinition (`substation`, macvlan on a NIC of every node that carries
the LAN), one Deployment per relay (replicas 1, Recreate: two copies of one IED would
publish the same GOOSE) and one Pod for the grid, which runs its scenario once. Every
workload has the compose service's command, with the Multus interface `net1` for eth0;
`eth0` stays the cluster network and carries no GOOSE.
"""

from __future__ import annotations

import json
from typing import Any

import yaml

from ied.scl.compose import grid_command, relay_command
from ied.scl.model import SclDocument, relay_names

NETWORK = "substation"
LAN_IFACE = "net1"  # the interface Multus gives the pod for NETWORK
DEFAULT_PARENT = "eth1"
IMAGE = "ied:latest"
APP = "ied"
_COMPONENT = "app.kubernetes.io/component"

_HEADER = """\
# Generated from {scd} by
#   ied scl compose {scd} --format kubernetes --lan-parent {parent} -o {out}
# edit the SCD (or its generator) and regenerate, not this file (a test compares the two).
# The fleet of docker-compose.yml on Kubernetes with Multus: not run here (no
# cluster on these machines); docs/multi-host.md says what it needs and what breaks.
#
# - NetworkAttachmentDefinition `{network}`: macvlan on each node's NIC `{parent}`, which must
#   carry the substation LAN and nothing else (raw GOOSE/SV go wherever it is plugged in).
#   No IPAM: GOOSE and SV are Ethernet frames, not IP.
# - One Deployment per relay (replicas 1, Recreate) and one Pod for the grid, each with the
#   compose service's command on `{iface}` (the pod's second interface, from the annotation
#   k8s.v1.cni.cncf.io/networks) and NET_RAW/NET_ADMIN for its raw socket.
#   shareProcessNamespace: the pause process is PID 1 (compose's `init: true`), so SIGTERM
#   stops the IED. Status sockets are per pod (emptyDir), and the relays' readiness probe is
#   `ied status`.
# - The image: push the Dockerfile's build to a registry the nodes pull from and set it
#   here (`ied:latest` is what compose builds); the SCD and configs are the image's.
#
# The grid's compose wait (for every relay's status socket) cannot see other pods' sockets,
# so start the relays first and the grid once they are ready:
#   kubectl apply -f {out} -l '{component}!=grid'
#   kubectl wait --for=condition=Ready pod -l {component}=relay --timeout=10m
#   kubectl apply -f {out} -l {component}=grid
#   kubectl logs -f grid
"""


def _labels(component: str, instance: str) -> dict[str, str]:
    return {"app.kubernetes.io/name": APP, _COMPONENT: component,
            "app.kubernetes.io/instance": instance}


def network_attachment(parent: str) -> dict[str, Any]:
    config = {"cniVersion": "0.3.1", "name": NETWORK, "type": "macvlan", "master": parent,
              "mode": "bridge", "ipam": {}}
    return {"apiVersion": "k8s.cni.cncf.io/v1", "kind": "NetworkAttachmentDefinition",
            "metadata": {"name": NETWORK, "labels": _labels("network", NETWORK)},
            "spec": {"config": json.dumps(config)}}


def _pod_spec(args: list[str], restart: str, probe: list[str] | None) -> dict[str, Any]:
    container: dict[str, Any] = {
        "name": APP, "image": IMAGE, "imagePullPolicy": "IfNotPresent", "args": args,
        "securityContext": {"capabilities": {"add": ["NET_RAW", "NET_ADMIN"]}},
        "volumeMounts": [{"name": "run", "mountPath": "/run/ied"}],
    }
    if probe is not None:
        container["readinessProbe"] = {"exec": {"command": probe}, "periodSeconds": 2}
    return {"shareProcessNamespace": True, "restartPolicy": restart,
            "terminationGracePeriodSeconds": 5, "containers": [container],
            "volumes": [{"name": "run", "emptyDir": {"medium": "Memory"}}]}


def _pod_metadata(component: str, instance: str) -> dict[str, Any]:
    networks = json.dumps([{"name": NETWORK, "interface": LAN_IFACE}])
    return {"labels": _labels(component, instance),
            "annotations": {"k8s.v1.cni.cncf.io/networks": networks}}


def relay_deployment(scd: str, name: str) -> dict[str, Any]:
    instance = name.lower()
    template = {"metadata": _pod_metadata("relay", instance),
                "spec": _pod_spec(relay_command(scd, name, LAN_IFACE), "Always",
                                  ["ied", "status", name])}
    return {"apiVersion": "apps/v1", "kind": "Deployment",
            "metadata": {"name": instance, "labels": _labels("relay", instance)},
            "spec": {"replicas": 1, "strategy": {"type": "Recreate"},
                     "selector": {"matchLabels": _labels("relay", instance)},
                     "template": template}}


def grid_pod(scd: str) -> dict[str, Any]:
    return {"apiVersion": "v1", "kind": "Pod",
            "metadata": {"name": "grid", **_pod_metadata("grid", "grid")},
            "spec": _pod_spec(grid_command(scd, LAN_IFACE), "Never", None)}


def kubernetes_text(doc: SclDocument, scd: str, out: str, parent: str) -> str:
    """The manifests as one multi-document YAML file `out`, the macvlan on each node's NIC
    `parent`; `scd` is the path inside the image."""
    docs = [network_attachment(parent), *(relay_deployment(scd, name) for name in relay_names(doc)),
            grid_pod(scd)]
    header = _HEADER.format(scd=scd, parent=parent, out=out, network=NETWORK,
                            iface=LAN_IFACE, component=_COMPONENT)
    return header + yaml.safe_dump_all(docs, sort_keys=False, explicit_start=True, width=100)
