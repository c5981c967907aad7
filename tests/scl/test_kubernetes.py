"""`ied scl compose --format kubernetes`: the committed deploy/kubernetes.yaml is a fresh
generation, and it is the compose file's fleet as Multus pods: the macvlan attachment once,
one workload per relay and one for the grid, each on that network with the compose
service's command. No cluster here: what a cluster would check is checked on the data."""

from __future__ import annotations

import json
import re
import shlex
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.scl.loader import load

REPO = Path(__file__).resolve().parents[2]
MANIFESTS = REPO / "deploy" / "kubernetes.yaml"
NETWORKS = "k8s.v1.cni.cncf.io/networks"


def generate(run_cli: Callable[..., Any], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
             *extra: str) -> Path:
    """The manifests as the committed file's header says they are made, in a folder of
    their own with the checkout's scl/ (the paths in the file are relative)."""
    (tmp_path / "scl").symlink_to(REPO / "scl")
    (tmp_path / "deploy").mkdir()
    monkeypatch.chdir(tmp_path)
    done = run_cli("compose", "scl/microgrid.scd", "--format", "kubernetes",
                   "-o", "deploy/kubernetes.yaml", *extra)
    assert done.code == 0, done.err
    return tmp_path / "deploy" / "kubernetes.yaml"


def test_the_committed_manifests_are_a_fresh_generation(
        run_cli: Callable[..., Any], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    fresh = generate(run_cli, tmp_path, monkeypatch, "--lan-parent", "eth1")
    assert fresh.read_text() == MANIFESTS.read_text()


def compose_commands() -> dict[str, list[str]]:
    """Service -> `ied` arguments in docker-compose.yml, interpolation defaults filled in
    and the container's eth0 as the pod's net1."""
    services = yaml.safe_load((REPO / "docker-compose.yml").read_text())["services"]
    commands = {}
    for name, service in services.items():
        if service["profiles"] != ["tap"] and name != "grid-neighbourhood":
            text = service["command"] if name != "grid" else re.search(
                r"^\s*exec ied (.+)$", service["command"][0], re.M).group(1)
            text = re.sub(r"\$\{\w+:-([^}]*)\}", r"\1", text)
            commands[name] = ["net1" if arg == "eth0" else arg for arg in shlex.split(text)]
    return commands


def test_every_ied_is_a_workload_on_the_substation_network() -> None:
    docs = list(yaml.safe_load_all(MANIFESTS.read_text()))
    (nad,) = [d for d in docs if d["kind"] == "NetworkAttachmentDefinition"]
    config = json.loads(nad["spec"]["config"])
    assert (config["type"], config["master"], config["ipam"]) == ("macvlan", "eth1", {})
    workloads = [d for d in docs if d["kind"] in {"Deployment", "Pod"}]
    assert len(docs) == 1 + len(workloads) and len(workloads) == 41
    relays = {ied.name.lower() for ied in load(REPO / "scl" / "microgrid.scd").ieds
              if ied.type == "relay"}
    assert {w["metadata"]["name"] for w in workloads} == relays | {"grid"}
    commands = compose_commands()
    for workload in workloads:
        name = workload["metadata"]["name"]
        pod = workload if workload["kind"] == "Pod" else workload["spec"]["template"]
        if workload["kind"] == "Deployment":
            assert workload["spec"]["replicas"] == 1
            assert workload["spec"]["strategy"] == {"type": "Recreate"}
            assert workload["spec"]["selector"]["matchLabels"].items() <= (
                pod["metadata"]["labels"].items())
        attached = json.loads(pod["metadata"]["annotations"][NETWORKS])
        assert attached == [{"name": nad["metadata"]["name"], "interface": "net1"}], name
        (container,) = pod["spec"]["containers"]
        assert {"NET_RAW", "NET_ADMIN"} <= set(
            container["securityContext"]["capabilities"]["add"]), name
        assert container["args"] == commands[name], name
        if name != "grid":
            ied_name = container["args"][container["args"].index("--ied") + 1]
            probe = container["readinessProbe"]["exec"]["command"]
            assert probe == ["ied", "status", ied_name]
    grid = next(w for w in workloads if w["metadata"]["name"] == "grid")
    assert grid["kind"] == "Pod" and grid["spec"]["restartPolicy"] == "Never"


def test_the_workloads_match_the_kubernetes_schemas() -> None:
    """Every Deployment and Pod against the API's own schemas, unknown fields refused (the
    NetworkAttachmentDefinition is Multus's CRD, which the schemas do not hold)."""
    validator = pytest.importorskip("kubernetes_validate",
                                    reason="test extra: pip install -e '.[test]'")
    version = validator.latest_version()
    for doc in yaml.safe_load_all(MANIFESTS.read_text()):
        if doc["kind"] != "NetworkAttachmentDefinition":
            validator.validate(doc, version, strict=True)


def test_the_lan_parent_is_the_attachments_master(
        run_cli: Callable[..., Any], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    fresh = generate(run_cli, tmp_path, monkeypatch, "--lan-parent", "enp3s0.10")
    (nad, *_) = yaml.safe_load_all(fresh.read_text())
    assert json.loads(nad["spec"]["config"])["master"] == "enp3s0.10"


@pytest.mark.parametrize(("argv", "words"), [
    (["--format", "helm"], "--format 'helm': compose or kubernetes"),
    (["--lan-parent", "eth1"], "--lan-parent is for --format kubernetes; a compose file "
                               "reads IED_LAN_PARENT when it runs"),
    (["--format", "kubernetes", "--neighbourhood-of", "R21"],
     "--neighbourhood-of is for --format compose: the manifests are the whole fleet"),
])
def test_bad_options_are_one_line(run_cli: Callable[..., Any], tmp_path: Path,
                                  argv: list[str], words: str) -> None:
    done = run_cli("compose", REPO / "scl" / "microgrid.scd", "-o", tmp_path / "out.yml",
                   *argv)
    assert done.code == 2 and done.out == ""
    assert done.err.splitlines() == [f"ied scl: {words}"], done.err
    assert not list(tmp_path.iterdir())
