"""Values by name, as IEDScout and StationScout show them: a decoded GOOSE or SV record
(ied.render's shapes) gets, per value, the FCDA reference and FC of the data set the SCL
gives for its gocbRef or svID, member names inside structures, and a check of the frame
against its control block (confRev, datSet, entry count).

The record gets `"scl"`: null when its stream is in no control block of the file, else
{"cb_ref", "dat_set", "conf_rev", "mismatch": [...]}; each allData entry (each SV sample)
gets "ref" and "fc" when the data set has a member at its place.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from ied.scl.model import SclDocument
from ied.scl.resolve import GoosePublication, Member, Resolver, SvPublication
from ied.scl.types import TypeNode


@dataclass(frozen=True, slots=True)
class StreamNames:
    """What the SCL says of one stream: its control block and data set members."""

    cb_ref: str
    dat_set: str | None
    conf_rev: int
    members: tuple[Member, ...]


class DataSetNames:
    """The file's GOOSE control blocks by gocbRef and SV control blocks by svID."""

    def __init__(self, goose: Iterable[GoosePublication], sv: Iterable[SvPublication]) -> None:
        goose = tuple(goose)
        self.goose = {p.cb_ref: _names(p.cb_ref, p.dat_set_ref, p.control.conf_rev, p.members)
                      for p in goose}
        self.goose_streams = tuple(p.stream for p in goose if p.stream is not None)
        self.sv = {p.control.smv_id: _names(p.cb_ref, p.dat_set_ref, p.control.conf_rev,
                                            p.members) for p in sv}

    @classmethod
    def from_document(cls, doc: SclDocument) -> DataSetNames:
        resolver = Resolver(doc)
        goose, sv = [], []
        for ied in doc.ieds:
            g, s = resolver.publications(resolver.index.ieds[ied.name])
            goose += g
            sv += s
        return cls(goose, sv)

    def name(self, record: dict[str, Any]) -> dict[str, Any]:
        """The record with names and the SCL check added (in place, and returned)."""
        if "error" in record:
            return record
        if record["protocol"] == "goose":
            names = self.goose.get(record["gocbRef"])
            record["scl"] = None if names is None else _check(
                names, record["datSet"], record["confRev"], record["numDatSetEntries"])
            if names is not None:
                for entry, member in zip(record["allData"], names.members, strict=False):
                    _label(entry, member.ref, member.fc, member.type)
                record["scl"]["mismatch"] += _type_mismatches(record["allData"], names.members)
            return record
        for asdu in record["asdus"]:
            names = self.sv.get(asdu["svID"])
            asdu["scl"] = None if names is None else _check(
                names, asdu["datSet"], asdu["confRev"], 2 * len(asdu["samples"]))
            if names is None:
                continue
            values = [m for m in names.members if m.type.b_type != "Quality"]
            qualities = [m for m in names.members if m.type.b_type == "Quality"]
            for i, sample in enumerate(asdu["samples"]):
                if i < len(values):
                    sample.update(ref=values[i].ref, fc=values[i].fc)
                if i < len(qualities):
                    sample["quality_ref"] = qualities[i].ref
        return record


def _names(cb_ref: str, dat_set: str | None, conf_rev: int | None,
           members: tuple[Member, ...]) -> StreamNames:
    return StreamNames(cb_ref, dat_set, 1 if conf_rev is None else conf_rev, members)


def _check(names: StreamNames, dat_set: str | None, conf_rev: int,
           entries: int) -> dict[str, Any]:
    """The control block, and where the frame disagrees with it. An SV datSet is optional
    in the frame, so only a present one is compared."""
    mismatch = []
    if conf_rev != names.conf_rev:
        mismatch.append(f"confRev {conf_rev}, the SCL says {names.conf_rev}")
    if dat_set is not None and dat_set != names.dat_set:
        mismatch.append(f"datSet {dat_set!r}, the SCL says {names.dat_set!r}")
    if entries != len(names.members):
        mismatch.append(f"{entries} entries, the SCL's data set has {len(names.members)}")
    return {"cb_ref": names.cb_ref, "dat_set": names.dat_set, "conf_rev": names.conf_rev,
            "mismatch": mismatch}


def _type_mismatches(entries: list[dict[str, Any]], members: tuple[Member, ...]) -> list[str]:
    wrong = [f"entry {i} is {e['type']}, the SCL says {m.type.data_type}"
             for i, (e, m) in enumerate(zip(entries, members, strict=False))
             if m.type.data_type != "unknown" and e["type"] != m.type.data_type]
    return wrong[:3] + ([f"... and {len(wrong) - 3} more entries"] if len(wrong) > 3 else [])


def _label(entry: dict[str, Any], ref: str, fc: str | None, node: TypeNode) -> None:
    """Name a value and, inside a structure, its members by the type's children."""
    entry["ref"] = ref
    if fc is not None:
        entry["fc"] = fc
    if entry["type"] == "structure" and isinstance(entry["value"], list):
        for child, sub in zip(entry["value"], node.children, strict=False):
            _label(child, f"{ref}.{sub.name}", None, sub)


def lines(record: dict[str, Any]) -> list[str]:
    """`ref = value` lines for the human output, and the mismatches."""
    out = []
    if record.get("protocol") == "goose":
        scl = record.get("scl")
        if scl is None:
            return ["        (not in the SCL)"] if "scl" in record else []
        out += [f"        SCL: {m}" for m in scl["mismatch"]]
        out += [f"        {ref} = {value}" for ref, value in _flat(record["allData"])]
        return out
    for asdu in record.get("asdus", []):
        scl = asdu.get("scl")
        if scl is None:
            out.append(f"        {asdu['svID']}: (not in the SCL)")
            continue
        out += [f"        SCL: {m}" for m in scl["mismatch"]]
        out += [f"        {s['ref']} = {s['value']} (q {s['quality']:#06x})"
                for s in asdu["samples"] if "ref" in s]
    return out


def _flat(entries: list[dict[str, Any]]) -> Iterable[tuple[str, Any]]:
    for entry in entries:
        if entry["type"] == "structure" and isinstance(entry["value"], list) and any(
                "ref" in c for c in entry["value"]):
            yield from _flat(entry["value"])
        elif "ref" in entry:
            yield entry["ref"], entry["value"]
