"""Generate the microgrid's SCD from configs/microgrid.yaml: the single source of every
address, data set and subscription the relays and the grid-state publisher use.

One SCL model (written by `ied.scl.writer`) with, on one process-bus subnetwork:
  - a relay IED per line end (R<from><to> and R<to><from>, numbered in line order), LD PROT:
    LLN0 (SGCB with numOfSGs/actSG), LPHD1, PTOC1 (Str, Op, setting-group settings StrVal,
    TmMult, TmACrv), GGIO1 (IntIn1 = active setting group); GOOSE gcbStatus with data set
    dsStatus = STATUS_MEMBERS; ExtRefs to its neighbours' pickups in their roles, to the
    grid condition and to its own current channel;
  - the grid-state publisher (communication.grid_condition.ied), LD STATE: GOOSE gcbGrid,
    data set dsGrid = one BOOLEAN per breaker (relay order, True = closed) then one per
    source (file order, True = in service); it subscribes to every relay's trip;
  - a merging unit MU<n> per bus, LD MU: Sampled Values smvMeas, data set dsMeas = for each
    relay at the bus (relay order) its current instMag.i (INT32, mA) and q, 9-2LE style.
Addresses: relay n gets goose.mac_base + n and goose.appid_base + n, MU<b> gets
sampled_values.mac_base + b and .appid_base + b. Output is deterministic.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ied.protection.curves import CURVES
from ied.protection.groups import SettingGroups
from ied.scl import address as addr
from ied.scl.errors import ConfigError
from ied.scl.model import (
    LLN0,
    RELAY_TYPE,
    AccessPoint,
    Address,
    Communication,
    ConnectedAp,
    DaDef,
    Dai,
    DataSet,
    DataTypeTemplates,
    DaType,
    DoDef,
    Doi,
    DoType,
    EnumType,
    EnumVal,
    ExtRef,
    Fcda,
    Gse,
    GseControl,
    Ied,
    LDevice,
    LNodeType,
    LogicalNode,
    SclDocument,
    SclHeader,
    Sdi,
    SettingControl,
    Smv,
    SmvControl,
    SubNetwork,
    Val,
)
from ied.scl.roles import GRID_CONDITION, MEASUREMENT, TRIP, format_int_addr
from ied.scl.topology import Relay, Topology, topology

AP = "AP1"
RELAY_LD, RELAY_GCB, RELAY_DS = "PROT", "gcbStatus", "dsStatus"
GRID_LD, GRID_GCB, GRID_DS = "STATE", "gcbGrid", "dsGrid"
MU_LD, MU_SVCB, MU_DS = "MU", "smvMeas", "dsMeas"
BREAKER_PREFIX, SOURCE_PREFIX = "BRK_", "SRC_"

# dsStatus of every relay, in order: (sig, lnClass, lnInst, doName, daName).
STATUS_MEMBERS: tuple[tuple[str, str, str, str, str], ...] = (
    ("pickup", "PTOC", "1", "Str", "general"),
    ("direction", "PTOC", "1", "Str", "dirGeneral"),
    ("trip", "PTOC", "1", "Op", "general"),
    ("active_group", "GGIO", "1", "IntIn1", "stVal"),
    ("health", LLN0, "", "Health", "stVal"),
)
CURVE_ENUM = "IdmtCurveKind"  # literals: the IDMT curve keys of ied.protection.curves


@dataclass(frozen=True, slots=True)
class GroupSetting:
    """PTOC settings of one setting group; None leaves the value out of the SCL."""

    pickup_a: float | None = None
    tm_mult: float | None = None
    curve: str | None = None


@dataclass(frozen=True, slots=True)
class _Stream:
    mac_base: int
    appid_base: int
    vlan_id: int
    vlan_priority: int
    conf_rev: int


def generate(config: Mapping[str, Any],
             group_settings: Mapping[str, Sequence[GroupSetting]] | None = None) -> SclDocument:
    """The SCD model for a grid description; `group_settings` maps relay name -> groups."""
    topo = topology(config)
    comm = _section(config, "communication")
    goose, sv = _stream(comm, "goose"), _stream(comm, "sampled_values")
    grid = _section(comm, "grid_condition")
    grid_name = _text(grid, "ied", "communication.grid_condition")
    timing = (_number(_section(comm, "goose"), "min_time_ms", "communication.goose") / 1000,
              _number(_section(comm, "goose"), "max_time_ms", "communication.goose") / 1000)
    smp_rate = int(_number(_section(comm, "sampled_values"), "smp_rate",
                           "communication.sampled_values"))
    settings = dict(group_settings or {})
    unknown = sorted(set(settings) - {r.name for r in topo.relays})
    if unknown:
        raise ConfigError(f"group settings for relays not in the grid: {', '.join(unknown)}")
    default = _default_group(config)
    mu_name = {bus: f"MU{topo.bus_numbers[bus]}" for bus in topo.buses}

    grid_mac = _mac(_text(grid, "mac", "communication.grid_condition"))
    grid_appid = int(_number(grid, "appid", "communication.grid_condition"))
    aps: list[ConnectedAp] = []
    ieds: list[Ied] = []
    for relay in topo.relays:
        groups = tuple(settings.get(relay.name) or (default,))
        ieds.append(_relay_ied(topo, relay, groups, grid_name, mu_name[relay.bus],
                               goose.conf_rev))
        a = _address(goose.mac_base + relay.index, goose.appid_base + relay.index, goose)
        aps.append(ConnectedAp(relay.name, AP, gses=(Gse(RELAY_LD, RELAY_GCB, a, *timing),)))
    ieds.append(_grid_ied(topo, grid_name, goose.conf_rev))
    aps.append(ConnectedAp(grid_name, AP, gses=(
        Gse(GRID_LD, GRID_GCB, _address(grid_mac, grid_appid, goose), *timing),)))
    for bus in topo.buses:
        if not topo.relays_at(bus):
            continue
        n = topo.bus_numbers[bus]
        ieds.append(_mu_ied(topo, bus, mu_name[bus], sv.conf_rev, smp_rate))
        aps.append(ConnectedAp(mu_name[bus], AP, smvs=(
            Smv(MU_LD, MU_SVCB, _address(sv.mac_base + n, sv.appid_base + n, sv)),)))
    _check_unique(aps)
    subnet = SubNetwork(name=_text(comm, "subnetwork", "communication"), type="8-MMS",
                        desc="process bus: GOOSE and Sampled Values", bit_rate=100.0,
                        connected_aps=tuple(aps))
    return SclDocument(
        header=SclHeader(id=str(config.get("name", "microgrid")), tool_id="ied scl generate",
                      name_structure="IEDName"),
        version="2007", revision="B", release="4",
        communication=Communication((subnet,)), ieds=tuple(ieds), templates=_templates())


def group_settings_from(data: Any) -> dict[str, tuple[GroupSetting, ...]]:
    """The PTOC settings of each relay's groups from the settings file `ied settings derive`
    writes: {relays: {R12: {groups: [{sGroup, StrVal, TmMult, curve, ...}], ...}}}."""
    if not isinstance(data, Mapping) or not isinstance(data.get("relays"), Mapping):
        raise ConfigError("settings: expected a mapping with `relays: {name: groups}`")
    out: dict[str, tuple[GroupSetting, ...]] = {}
    for relay, spec in data["relays"].items():
        try:
            groups = SettingGroups.from_dict(spec)
        except (ValueError, AttributeError) as exc:
            raise ConfigError(f"settings.relays.{relay}: {exc}") from None
        out[str(relay)] = tuple(
            GroupSetting(pickup_a=g.pickup_a, tm_mult=g.time_multiplier,
                         curve=_curve(g.curve, f"settings.relays.{relay}"))
            for g in groups.groups)
    return out


# --- config access -------------------------------------------------------------------------

def _section(config: Mapping[str, Any], key: str) -> Mapping[str, Any]:
    value = config.get(key)
    if not isinstance(value, Mapping):
        raise ConfigError(f"missing section {key!r}")
    return value


def _text(section: Mapping[str, Any], key: str, where: str) -> str:
    value = section.get(key)
    if not isinstance(value, str) or not value:
        raise ConfigError(f"{where}.{key} must be a non-empty string")
    return value


def _number(section: Mapping[str, Any], key: str, where: str) -> float:
    value = section.get(key)
    if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
        raise ConfigError(f"{where}.{key} must be a non-negative number")
    return value


def _positive(group: Mapping[str, Any], key: str, where: str) -> float | None:
    value = group.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) or value <= 0:
        raise ConfigError(f"{where}.{key} must be a positive number, not {value!r}")
    return float(value)


def _curve(name: Any, where: str) -> str | None:
    if name is not None and name not in CURVES:
        raise ConfigError(f"{where}: unknown curve {name!r}; known: {', '.join(CURVES)}")
    return name


def _mac(text: str) -> int:
    try:
        return int.from_bytes(addr.parse_mac(text), "big")
    except ValueError as exc:
        raise ConfigError(f"{exc}") from None


def _stream(comm: Mapping[str, Any], key: str) -> _Stream:
    section, where = _section(comm, key), f"communication.{key}"
    return _Stream(_mac(_text(section, "mac_base", where)),
                   int(_number(section, "appid_base", where)),
                   int(_number(section, "vlan_id", where)),
                   int(_number(section, "vlan_priority", where)),
                   int(_number(section, "conf_rev", where)))


def _default_group(config: Mapping[str, Any]) -> GroupSetting:
    """Group 1 when no settings are given: the protection section's curve and multiplier."""
    protection = config.get("protection") or {}
    return GroupSetting(tm_mult=_positive(protection, "time_multiplier", "protection"),
                        curve=_curve(protection.get("default_curve"), "protection"))


def _address(mac: int, appid: int, stream: _Stream) -> Address:
    return Address(mac=mac.to_bytes(6, "big"), appid=appid, vlan_id=stream.vlan_id,
                   vlan_priority=stream.vlan_priority)


def _check_unique(aps: list[ConnectedAp]) -> None:
    seen: dict[tuple[str, object], str] = {}
    for ap in aps:
        for a in (cb.address for cb in (*ap.gses, *ap.smvs)):
            for what, value in (("MAC", a and a.mac), ("APPID", a and a.appid)):
                other = seen.setdefault((what, value), ap.ied_name)
                if other != ap.ied_name:
                    raise ConfigError(f"{ap.ied_name} and {other} get the same {what}")


# --- IEDs ----------------------------------------------------------------------------------

def _num(value: float) -> str:
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def _ext_ref(desc: str, ied: str, ld: str, ln_class: str, ln_inst: str, do: str, da: str,
             service: str, cb: str, tags: Mapping[str, str], prefix: str | None = None) -> ExtRef:
    return ExtRef(desc=desc, ied_name=ied, ld_inst=ld, prefix=prefix, ln_class=ln_class,
                  ln_inst=ln_inst or None, do_name=do, da_name=da,
                  int_addr=format_int_addr(tags), service_type=service, src_ld_inst=ld,
                  src_ln_class=LLN0, src_cb_name=cb)


def _ln(ln_class: str, ln_type: str, prefix: str = "", desc: str | None = None,
        **parts: Any) -> LogicalNode:
    return LogicalNode(ln_class=ln_class, inst="1", ln_type=ln_type, prefix=prefix, desc=desc,
                       **parts)


def _ied(name: str, desc: str, kind: str, ld_inst: str, ln0: LogicalNode,
         lns: tuple[LogicalNode, ...]) -> Ied:
    ld = LDevice(ld_inst, ln0, (_ln("LPHD", "LPHD_Std"), *lns))
    return Ied(name, (AccessPoint(AP, (ld,)),), desc=desc, type=kind,
               manufacturer="ied project", config_version="1")


def _relay_ied(topo: Topology, relay: Relay, groups: tuple[GroupSetting, ...], grid: str,
               mu: str, conf_rev: int) -> Ied:
    remote = relay.remote_bus
    neighbours = [
        _ext_ref(f"{n.relay.name} pickup ({n.role.replace('_', ' ')})", n.relay.name,
                 RELAY_LD, "PTOC", "1", "Str", "general", "GOOSE", RELAY_GCB,
                 {"role": n.role, "line": n.relay.line, "sig": "pickup"})
        for n in topo.neighbours(relay)]
    measurement = [
        _ext_ref(f"own current {sig} from {mu}", mu, MU_LD, "TCTR", "1", "Amp", da, "SMV",
                 MU_SVCB, {"role": MEASUREMENT, "sig": sig}, prefix=relay.name)
        for sig, da in (("current", "instMag.i"), ("quality", "q"))]
    ln0 = LogicalNode(
        ln_class=LLN0, inst="", ln_type="LLN0_Std",
        datasets=(DataSet(RELAY_DS, tuple(
            Fcda(fc="ST", ld_inst=RELAY_LD, ln_class=cls, ln_inst=inst or None, do_name=do,
                 da_name=da) for _, cls, inst, do, da in STATUS_MEMBERS),
            desc="status: " + ", ".join(m[0] for m in STATUS_MEMBERS)),),
        inputs=_grid_inputs(topo, grid),
        gse_controls=(GseControl(name=RELAY_GCB, app_id=f"{relay.name}{RELAY_LD}/{RELAY_GCB}",
                                 dat_set=RELAY_DS, conf_rev=conf_rev, desc="relay status"),),
        setting_control=SettingControl(num_of_sgs=len(groups), act_sg=1))
    ptoc = _ln("PTOC", "PTOC_Dir", desc=f"directional overcurrent towards {remote}",
               dois=_setting_dois(groups), inputs=(*neighbours, *measurement))
    return _ied(relay.name, f"overcurrent relay at {relay.bus} on {relay.line}, looking "
                f"towards {remote}", RELAY_TYPE, RELAY_LD, ln0,
                (ptoc, _ln("GGIO", "GGIO_ActSG", desc="IntIn1: active setting group")))


def _grid_inputs(topo: Topology, grid: str) -> tuple[ExtRef, ...]:
    breakers = [_ext_ref(f"breaker of {r.name} closed", grid, GRID_LD, "GGIO", "1", "Ind1",
                         "stVal", "GOOSE", GRID_GCB,
                         {"role": GRID_CONDITION, "sig": "breaker", "relay": r.name,
                          "line": r.line}, prefix=BREAKER_PREFIX + r.name)
                for r in topo.relays]
    sources = [_ext_ref(f"source {s} in service", grid, GRID_LD, "GGIO", "1", "Ind1", "stVal",
                        "GOOSE", GRID_GCB, {"role": GRID_CONDITION, "sig": "source",
                                            "source": s}, prefix=SOURCE_PREFIX + s)
               for s, _ in topo.sources]
    return (*breakers, *sources)


def _setting_dois(groups: tuple[GroupSetting, ...]) -> tuple[Doi, ...]:
    """PTOC settings per setting group (Val sGroup = 1..numOfSGs), where given."""
    def vals(pick: Any, fmt: Any) -> tuple[Val, ...]:
        return tuple(Val(fmt(v), s_group=n) for n, g in enumerate(groups, 1)
                     if (v := pick(g)) is not None)
    dois = []
    for do, pick in (("StrVal", lambda g: g.pickup_a), ("TmMult", lambda g: g.tm_mult)):
        if v := vals(pick, _num):
            dois.append(Doi(do, (Sdi("setMag", (Dai("f", v),)),)))
    if v := vals(lambda g: g.curve, str):
        dois.append(Doi("TmACrv", (Dai("setCharact", v),)))
    return tuple(dois)


def _grid_ied(topo: Topology, name: str, conf_rev: int) -> Ied:
    breakers = [_ln("GGIO", "GGIO_Ind", prefix=BREAKER_PREFIX + r.name,
                    desc=f"Ind1: breaker of {r.name} ({r.line} at {r.bus}) closed",
                    inputs=(_ext_ref(f"{r.name} trip", r.name, RELAY_LD, "PTOC", "1", "Op",
                                     "general", "GOOSE", RELAY_GCB,
                                     {"role": TRIP, "sig": "trip", "relay": r.name,
                                      "line": r.line}),))
                for r in topo.relays]
    sources = [_ln("GGIO", "GGIO_Ind", prefix=SOURCE_PREFIX + s,
                   desc=f"Ind1: source {s} at {bus} in service") for s, bus in topo.sources]
    members = [Fcda(fc="ST", ld_inst=GRID_LD, prefix=ln.prefix, ln_class="GGIO", ln_inst="1",
                    do_name="Ind1", da_name="stVal") for ln in (*breakers, *sources)]
    ln0 = LogicalNode(
        ln_class=LLN0, inst="", ln_type="LLN0_Std",
        datasets=(DataSet(GRID_DS, tuple(members),
                          desc="grid condition: breakers in relay order, then sources"),),
        gse_controls=(GseControl(name=GRID_GCB, app_id=f"{name}{GRID_LD}/{GRID_GCB}",
                                 dat_set=GRID_DS, conf_rev=conf_rev, desc="grid condition"),))
    return _ied(name, "grid-state publisher: breaker and source states", "grid", GRID_LD, ln0,
                (*breakers, *sources))


def _mu_ied(topo: Topology, bus: str, name: str, conf_rev: int, smp_rate: int) -> Ied:
    relays = topo.relays_at(bus)
    tctrs = [_ln("TCTR", "TCTR_mA", prefix=r.name, desc=f"current measured by {r.name}")
             for r in relays]
    members = [Fcda(fc="MX", ld_inst=MU_LD, prefix=r.name, ln_class="TCTR", ln_inst="1",
                    do_name="Amp", da_name=da) for r in relays for da in ("instMag.i", "q")]
    ln0 = LogicalNode(
        ln_class=LLN0, inst="", ln_type="LLN0_Std",
        datasets=(DataSet(MU_DS, tuple(members), desc="relay currents in mA, with quality: "
                          + ", ".join(r.name for r in relays)),),
        smv_controls=(SmvControl(name=MU_SVCB, smv_id=f"{name}{MU_LD}/{MU_SVCB}",
                                 smp_rate=smp_rate, nof_asdu=1, dat_set=MU_DS,
                                 conf_rev=conf_rev, smp_mod="SmpPerSec",
                                 smv_opts=("sampleSynchronized",),
                                 desc=f"currents of the relays at {bus}"),))
    return _ied(name, f"merging unit of {bus}", "merging-unit", MU_LD, ln0, tuple(tctrs))


# --- DataTypeTemplates ---------------------------------------------------------------------

def _da(name: str, b_type: str, fc: str | None = None, type: str | None = None,
        vals: tuple[Val, ...] = (), **triggers: bool) -> DaDef:
    return DaDef(name=name, b_type=b_type, fc=fc, type=type, vals=vals, **triggers)


def _status(fc: str = "ST") -> tuple[DaDef, ...]:
    return (_da("q", "Quality", fc, qchg=True), _da("t", "Timestamp", fc))


def _enum(id_: str, *values: tuple[int, str]) -> EnumType:
    return EnumType(id_, tuple(EnumVal(o, text) for o, text in values))


def _dc(name: str) -> DaDef:
    return _da(name, "VisString255", "DC")


def _templates() -> DataTypeTemplates:
    lnode = (
        ("LLN0_Std", LLN0, (("Mod", "ENC_Mod"), ("Beh", "ENS_Beh"), ("Health", "ENS_Health"),
                            ("NamPlt", "LPL_LD"))),
        ("LPHD_Std", "LPHD", (("PhyNam", "DPL_Std"), ("PhyHealth", "ENS_Health"),
                              ("Proxy", "SPS_Std"))),
        ("PTOC_Dir", "PTOC", (("Beh", "ENS_Beh"), ("Str", "ACD_Str"), ("Op", "ACT_Op"),
                              ("StrVal", "ASG_SG"), ("TmMult", "ASG_SG"),
                              ("TmACrv", "CURVE_SG"))),
        ("GGIO_ActSG", "GGIO", (("Beh", "ENS_Beh"), ("IntIn1", "INS_Int"))),
        ("GGIO_Ind", "GGIO", (("Beh", "ENS_Beh"), ("Ind1", "SPS_Std"))),
        ("TCTR_mA", "TCTR", (("Beh", "ENS_Beh"), ("Amp", "SAV_mA"))),
    )
    do_types = (
        DoType("ENC_Mod", "ENC", (_da("stVal", "Enum", "ST", "BehaviourModeKind", dchg=True),
                                  *_status(),
                                  _da("ctlModel", "Enum", "CF", "CtlModelKind",
                                      (Val("status-only"),)))),
        DoType("ENS_Beh", "ENS", (_da("stVal", "Enum", "ST", "BehaviourModeKind", dchg=True),
                                  *_status())),
        DoType("ENS_Health", "ENS", (_da("stVal", "Enum", "ST", "HealthKind", dchg=True),
                                     *_status())),
        DoType("LPL_LD", "LPL", (_dc("vendor"), _dc("swRev"), _dc("d"), _dc("configRev"),
                                 _da("ldNs", "VisString255", "EX",
                                     vals=(Val("IEC 61850-7-4:2007B"),)))),
        DoType("DPL_Std", "DPL", (_dc("vendor"), _dc("hwRev"), _dc("swRev"), _dc("serNum"))),
        DoType("SPS_Std", "SPS", (_da("stVal", "BOOLEAN", "ST", dchg=True), *_status())),
        DoType("ACD_Str", "ACD", (_da("general", "BOOLEAN", "ST", dchg=True),
                                  _da("dirGeneral", "Enum", "ST", "FaultDirectionKind",
                                      dchg=True), *_status())),
        DoType("ACT_Op", "ACT", (_da("general", "BOOLEAN", "ST", dchg=True), *_status())),
        DoType("INS_Int", "INS", (_da("stVal", "INT32", "ST", dchg=True), *_status())),
        DoType("ASG_SG", "ASG", (_da("setMag", "Struct", "SG", "AnalogueValue_f"),)),
        DoType("CURVE_SG", "CURVE", (_da("setCharact", "Enum", "SG", CURVE_ENUM, dchg=True),)),
        DoType("SAV_mA", "SAV", (_da("instMag", "Struct", "MX", "AnalogueValue_i"),
                                 _da("q", "Quality", "MX", qchg=True),
                                 _da("sVC", "Struct", "CF", "ScaledValueConfig_mA"))),
    )
    da_types = (
        DaType("AnalogueValue_f", (_da("f", "FLOAT32"),)),
        DaType("AnalogueValue_i", (_da("i", "INT32"),)),
        DaType("ScaledValueConfig_mA", (_da("scaleFactor", "FLOAT32", vals=(Val("0.001"),)),
                                        _da("offset", "FLOAT32", vals=(Val("0"),)))),
    )
    enums = (
        _enum("BehaviourModeKind", (1, "on"), (2, "blocked"), (3, "test"), (4, "test/blocked"),
              (5, "off")),
        _enum("HealthKind", (1, "Ok"), (2, "Warning"), (3, "Alarm")),
        _enum("CtlModelKind", (0, "status-only"), (1, "direct-with-normal-security"),
              (2, "sbo-with-normal-security"), (3, "direct-with-enhanced-security"),
              (4, "sbo-with-enhanced-security")),
        _enum("FaultDirectionKind", (0, "unknown"), (1, "forward"), (2, "backward"),
              (3, "both")),
        _enum(CURVE_ENUM, *enumerate(CURVES, 1)),
    )
    return DataTypeTemplates(
        lnode_types=tuple(LNodeType(id_, cls, tuple(DoDef(n, t) for n, t in dos))
                          for id_, cls, dos in lnode),
        do_types=do_types, da_types=da_types, enum_types=enums)
