"""Name lookups over one SCL model: IEDs, logical devices and nodes, data sets, control
blocks, their Communication addresses and the DataTypeTemplates, each found by the keys
SCL references use. Built once per document; first definition wins on duplicates (the
schema and `validate` report duplicates)."""

from __future__ import annotations

from dataclasses import dataclass

from ied.scl.model import (
    LLN0,
    AccessPoint,
    DataSet,
    DaType,
    DoType,
    EnumType,
    Gse,
    GseControl,
    Ied,
    LDevice,
    LNodeType,
    LogicalNode,
    SclDocument,
    Smv,
    SmvControl,
)


@dataclass(frozen=True, slots=True)
class LnKey:
    ied: str
    ld_inst: str
    prefix: str
    ln_class: str
    ln_inst: str

    def ln_name(self) -> str:
        return f"{self.prefix}{self.ln_class}{self.ln_inst}"


@dataclass(frozen=True, slots=True)
class Located:
    """An LDevice with the IED and access point it belongs to."""

    ied: Ied
    access_point: AccessPoint
    ldevice: LDevice


def ln_key(ied: str, ld_inst: str, prefix: str | None, ln_class: str,
           ln_inst: str | None) -> LnKey:
    """The key of an LN as references write it: LLN0 has inst '', prefix may be absent."""
    return LnKey(ied, ld_inst, prefix or "", ln_class, "" if ln_class == LLN0 else ln_inst or "")


class SclIndex:
    def __init__(self, doc: SclDocument) -> None:
        self.doc = doc
        self.ieds: dict[str, Ied] = {}
        self.ldevices: dict[tuple[str, str], Located] = {}
        self.lns: dict[LnKey, LogicalNode] = {}
        self.gse_controls: dict[tuple[str, str, str], GseControl] = {}
        self.smv_controls: dict[tuple[str, str, str], SmvControl] = {}
        self.gses: dict[tuple[str, str, str, str], tuple[str, Gse]] = {}
        self.smvs: dict[tuple[str, str, str, str], tuple[str, Smv]] = {}
        for ied in doc.ieds:
            self.ieds.setdefault(ied.name, ied)
            for ap in ied.access_points:
                for ld in ap.ldevices:
                    self.ldevices.setdefault((ied.name, ld.inst), Located(ied, ap, ld))
                    for ln in ld.all_lns:
                        self.lns.setdefault(
                            ln_key(ied.name, ld.inst, ln.prefix, ln.ln_class, ln.inst), ln)
                    for gcb in ld.ln0.gse_controls:
                        self.gse_controls.setdefault((ied.name, ld.inst, gcb.name), gcb)
                    for svcb in ld.ln0.smv_controls:
                        self.smv_controls.setdefault((ied.name, ld.inst, svcb.name), svcb)
        if doc.communication is not None:
            for sn in doc.communication.subnetworks:
                for cap in sn.connected_aps:
                    for gse in cap.gses:
                        key = (cap.ied_name, cap.ap_name, gse.ld_inst, gse.cb_name)
                        self.gses.setdefault(key, (sn.name, gse))
                    for smv in cap.smvs:
                        key = (cap.ied_name, cap.ap_name, smv.ld_inst, smv.cb_name)
                        self.smvs.setdefault(key, (sn.name, smv))
        t = doc.templates
        self.lnode_types: dict[str, LNodeType] = {}
        self.do_types: dict[str, DoType] = {}
        self.da_types: dict[str, DaType] = {}
        self.enum_types: dict[str, EnumType] = {}
        if t is not None:
            for lt in t.lnode_types:
                self.lnode_types.setdefault(lt.id, lt)
            for dt in t.do_types:
                self.do_types.setdefault(dt.id, dt)
            for at in t.da_types:
                self.da_types.setdefault(at.id, at)
            for et in t.enum_types:
                self.enum_types.setdefault(et.id, et)

    def ln0_dataset(self, ied: str, ld_inst: str, name: str) -> DataSet | None:
        """The data set a control block of LN0 names (control blocks live in LN0)."""
        located = self.ldevices.get((ied, ld_inst))
        if located is None:
            return None
        return next((ds for ds in located.ldevice.ln0.datasets if ds.name == name), None)

    def gse_address(self, ied: str, ld_inst: str, cb_name: str) -> tuple[str, Gse] | None:
        """(subnetwork name, GSE) of a GOOSE control block, on its own access point."""
        located = self.ldevices.get((ied, ld_inst))
        if located is None:
            return None
        return self.gses.get((ied, located.access_point.name, ld_inst, cb_name))

    def smv_address(self, ied: str, ld_inst: str, cb_name: str) -> tuple[str, Smv] | None:
        located = self.ldevices.get((ied, ld_inst))
        if located is None:
            return None
        return self.smvs.get((ied, located.access_point.name, ld_inst, cb_name))
