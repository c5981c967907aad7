from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.protection.curves import CURVES
from ied.scl.errors import ConfigError
from ied.scl.extract import extract
from ied.scl.generate import GroupSetting, generate, group_settings_from
from ied.scl.loader import load
from ied.scl.model import Ied, LogicalNode, SclDocument
from ied.scl.resolve import resolve_all
from ied.scl.validate import validate_bytes
from ied.scl.writer import to_xml

from .conftest import MICROGRID_SCD, Grid


def test_committed_scd_is_what_generate_writes(microgrid_xml: bytes) -> None:
    assert MICROGRID_SCD.read_bytes() == microgrid_xml, (
        "scl/microgrid.scd is stale: run `ied scl generate configs/microgrid.yaml "
        "--settings configs/settings.yaml -o scl/microgrid.scd`")


def test_deterministic(microgrid_config: dict[str, Any]) -> None:
    assert to_xml(generate(copy.deepcopy(microgrid_config))) == to_xml(
        generate(copy.deepcopy(microgrid_config)))


def test_one_ied_per_relay_plus_grid_and_merging_units(microgrid: SclDocument,
                                                       grid: Grid) -> None:
    names = [ied.name for ied in microgrid.ieds]
    relays = [r for r, *_ in grid.relays]
    assert len(relays) == 40 and {"R12", "R21", "R612", "R126"} <= set(relays)
    assert names == [*relays, "GRID", *(f"MU{grid.number[b]}" for b in grid.number)]


def test_addresses_are_unique_per_section(microgrid: SclDocument,
                                          microgrid_config: dict[str, Any]) -> None:
    comm = microgrid_config["communication"]
    (subnet,) = microgrid.communication.subnetworks  # type: ignore[union-attr]
    assert subnet.name == comm["subnetwork"]
    gses = [g for ap in subnet.connected_aps for g in ap.gses]
    smvs = [s for ap in subnet.connected_aps for s in ap.smvs]
    assert (len(gses), len(smvs)) == (41, 14)
    for cbs, section in ((gses, comm["goose"]), (smvs, comm["sampled_values"])):
        addresses = [cb.address for cb in cbs]
        assert len({a.mac for a in addresses}) == len({a.appid for a in addresses}) == len(cbs)  # type: ignore[union-attr]
        assert {(a.vlan_id, a.vlan_priority) for a in addresses} == {  # type: ignore[union-attr]
            (section["vlan_id"], section["vlan_priority"])}
    assert {(g.min_time, g.max_time) for g in gses} == {
        (comm["goose"]["min_time_ms"] / 1000, comm["goose"]["max_time_ms"] / 1000)}


def ln(ied: Ied, name: str) -> LogicalNode:
    return next(ln for ln in ied.access_points[0].ldevices[0].all_lns if ln.name == name)


def test_default_setting_group_from_the_protection_section(
        microgrid_config: dict[str, Any]) -> None:
    r12 = generate(microgrid_config).ied("R12")  # no derived settings given
    assert r12 is not None
    sgcb = ln(r12, "LLN0").setting_control
    assert sgcb is not None and (sgcb.num_of_sgs, sgcb.act_sg) == (1, 1)
    dois = {d.name: d for d in ln(r12, "PTOC1").dois}
    assert set(dois) == {"TmMult", "TmACrv"}   # pickup is left to the settings derivation
    tm = dois["TmMult"].children[0].children[0]  # type: ignore[union-attr]
    assert [(v.text, v.s_group) for v in tm.vals] == [  # type: ignore[union-attr]
        (str(microgrid_config["protection"]["time_multiplier"]), 1)]


def _groups(relay: str, pickups: list[float], curves: list[str], tms: list[float]
            ) -> dict[str, Any]:
    """A settings-file entry, in the shape SettingGroups.to_dict writes."""
    return {"relay": relay, "width_a": 85.0, "selection": [], "groups": [
        {"sGroup": n, "lower_a": 2 * p, "upper_a": 2 * p + 85, "StrVal": p, "TmMult": tm,
         "curve": curve} for n, (p, curve, tm) in enumerate(zip(pickups, curves, tms,
                                                                   strict=True), 1)]}


def test_group_settings_fill_every_group(microgrid_config: dict[str, Any],
                                         xsd_dir: Path) -> None:
    curves = list(CURVES)
    pickups = [400.0 - 40 * n for n in range(7)]
    data = {"relays": {
        "R12": _groups("R12", pickups, [curves[n % len(curves)] for n in range(7)],
                       [0.025 * (n + 1) for n in range(7)]),
        "R21": _groups("R21", [400.5], [curves[0]], [0.025])}}
    doc = generate(microgrid_config, group_settings_from(data))
    r12 = doc.ied("R12")
    assert r12 is not None
    assert ln(r12, "LLN0").setting_control.num_of_sgs == 7  # type: ignore[union-attr]
    dois = {d.name: d for d in ln(r12, "PTOC1").dois}
    str_val = dois["StrVal"].children[0].children[0]  # type: ignore[union-attr]
    assert [(float(v.text), v.s_group) for v in str_val.vals] == [  # type: ignore[union-attr]
        (p, n + 1) for n, p in enumerate(pickups)]
    crv = dois["TmACrv"].children[0]
    assert [v.text for v in crv.vals] == [curves[n % len(curves)] for n in range(7)]  # type: ignore[union-attr]
    r21 = doc.ied("R21")
    assert r21 is not None and ln(r21, "LLN0").setting_control.num_of_sgs == 1  # type: ignore[union-attr]
    assert validate_bytes(to_xml(doc), "s.scd", xsd_dir).findings == ()


@pytest.mark.parametrize(("data", "match"), [
    ({"relays": {"R12": _groups("R12", [100.0], ["sideways/NONE"], [0.025])}},
     "unknown IDMT curve 'sideways/NONE'"),
    ({"relays": {"R12": {"groups": []}}}, "missing key 'relay'"),
    ({"relays": {"R12": _groups("R12", [100.0], [next(iter(CURVES))], [0.0])}},
     "time multiplier"),
    ({"R12": []}, "expected a mapping with `relays"),
    (["R12"], "expected a mapping"),
])
def test_bad_group_settings(data: Any, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        group_settings_from(data)


def test_settings_for_unknown_relay(microgrid_config: dict[str, Any]) -> None:
    with pytest.raises(ConfigError, match="not in the grid: R99"):
        generate(microgrid_config, {"R99": (GroupSetting(pickup_a=1.0),)})


def changed(config: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    out = copy.deepcopy(config)
    *parents, last = path.split(".")
    node = out
    for key in parents:
        node = node[key]
    if value is None:
        del node[last]
    else:
        node[last] = value
    return out


@pytest.mark.parametrize(("path", "value", "match"), [
    ("lines.L12", {"from": "B1", "to": "B99"}, "lines.L12 names unknown bus 'B99'"),
    ("lines.L12", {"from": "B1", "to": "B1"}, "starts and ends at B1"),
    ("lines.L21", {"from": "B2", "to": "B1"}, "relay name R21 occurs twice"),
    ("communication", None, "missing section 'communication'"),
    ("communication.goose.mac_base", "01:0C:CD:01:00:00", "MAC-Address"),
    ("communication.goose.appid_base", "4096", "appid_base must be a non-negative number"),
    ("communication.grid_condition.mac", "01-0C-CD-01-00-01", "get the same MAC"),
    ("buses.Bx", {"nominal_v": 1}, "bus name 'Bx' does not end in its number"),
])
def test_bad_grid_description(microgrid_config: dict[str, Any], path: str, value: Any,
                              match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        generate(changed(microgrid_config, path, value))


def test_nothing_about_the_grid_is_hard_coded(microgrid_config: dict[str, Any]) -> None:
    small = changed(microgrid_config, "lines", {"L12": {"from": "B1", "to": "B2"},
                                                "L23": {"from": "B2", "to": "B3"}})
    small = changed(small, "communication.grid_condition.ied", "PLANT")
    doc = generate(small)
    assert [i.name for i in doc.ieds] == ["R12", "R21", "R23", "R32", "PLANT", "MU1", "MU2",
                                          "MU3"]
    assert validate_bytes(to_xml(doc), "small.scd", None).findings == ()


def their_streams(scl: Any, path: Path) -> dict[str, tuple[object, ...]]:
    out: dict[str, tuple[object, ...]] = {}
    for ied in scl.load_ieds(path):
        for g in ied.goose_controls:
            out[g.gocb_ref] = (g.address, g.data_set_reference, g.conf_rev)
        for v in ied.sv_controls:
            out[f"{v.domain}/{v.reference.item}"] = (v.address, f"{v.domain}/LLN0${v.dat_set}",
                                                     v.conf_rev)
    return {ref: ((bytes.fromhex(a.mac.replace(":", "")), a.app_id, a.vlan_id,
                   a.vlan_priority), ds, rev) for ref, (a, ds, rev) in out.items()}


@pytest.mark.interop
def test_another_scl_reader_sees_the_same_streams(tmp_path: Path,
                                                  microgrid: SclDocument) -> None:
    """open61850's SCL reader (a third-party implementation) on our SCD and a CID."""
    scl = pytest.importorskip("open61850.scl")
    cid = tmp_path / "R12.cid"
    cid.write_bytes(to_xml(extract(microgrid, "R12")))
    for path in (MICROGRID_SCD, cid):
        ours = {p.cb_ref: ((s.dst_mac, s.appid, s.vlan_id, s.vlan_priority), s.dat_set,
                           s.conf_rev)
                for c in resolve_all(load(path)) for p in (*c.goose, *c.sv)
                if (s := p.stream) is not None}
        assert len(ours) == (55 if path == MICROGRID_SCD else 10)
        assert their_streams(scl, path) == ours


def test_the_committed_scd_holds_the_derived_setting_groups(microgrid: SclDocument) -> None:
    settings = yaml.safe_load((MICROGRID_SCD.parents[1] / "configs" / "settings.yaml")
                              .read_text())
    for relay, spec in settings["relays"].items():
        ied = microgrid.ied(relay)
        assert ied is not None
        sgcb = ln(ied, "LLN0").setting_control
        assert sgcb is not None and sgcb.num_of_sgs == len(spec["groups"]), relay
        str_val = {d.name: d for d in ln(ied, "PTOC1").dois}["StrVal"].children[0].children[0]
        assert [float(v.text) for v in str_val.vals] == [  # type: ignore[union-attr]
            pytest.approx(g["StrVal"]) for g in spec["groups"]], relay
