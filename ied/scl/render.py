"""Resolution results and findings as JSON-ready dicts and as short text: the shapes
`ied scl inspect --json` and `ied scl validate --json` print (docs/scl-json.md)."""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

from ied.goose.stream import GooseStreamConfig
from ied.scl import address as addr
from ied.scl.model import EXTREF_ATTRIBUTES, Address, ExtRef, SclDocument
from ied.scl.resolve import (
    GoosePublication,
    IedConfiguration,
    Member,
    Subscription,
    SvPublication,
    UnboundInput,
)
from ied.scl.types import TypeNode
from ied.scl.validate import Report
from ied.sv.stream import SvStreamConfig


def inspect_json(doc: SclDocument, configs: tuple[IedConfiguration, ...]) -> dict[str, Any]:
    return {"file": doc.source, "edition": doc.edition,
            "ieds": [ied_json(c) for c in configs]}


def ied_json(c: IedConfiguration) -> dict[str, Any]:
    return {
        "name": c.name,
        "goose": [goose_json(p) for p in c.goose],
        "sv": [sv_json(p) for p in c.sv],
        "subscriptions": [subscription_json(s) for s in c.subscriptions],
        "unbound": [unbound_json(u) for u in c.unbound],
    }


def address_json(a: Address | None) -> dict[str, Any] | None:
    if a is None:
        return None
    return {"mac": None if a.mac is None else addr.format_mac(a.mac), "appid": a.appid,
            "vlan_id": a.vlan_id, "vlan_priority": a.vlan_priority}


def stream_json(stream: GooseStreamConfig | SvStreamConfig | None) -> dict[str, Any] | None:
    if stream is None:
        return None
    out = asdict(stream)
    out["dst_mac"] = addr.format_mac(stream.dst_mac)
    if "member_types" in out:
        out["member_types"] = list(out["member_types"])
    return out


def type_json(node: TypeNode) -> dict[str, Any]:
    out: dict[str, Any] = {"name": node.name, "b_type": node.b_type,
                           "data_type": node.data_type, "type_id": node.type_id}
    if node.children:
        out["children"] = [type_json(c) for c in node.children]
    return out


def member_json(m: Member) -> dict[str, Any]:
    return {"index": m.index, "ref": m.ref, "fc": m.fc, "type": type_json(m.type)}


def _ms(seconds: float | None) -> float | int | None:
    if seconds is None:
        return None
    ms = float(addr.format_ms(seconds))
    return int(ms) if ms.is_integer() else ms


def goose_json(p: GoosePublication) -> dict[str, Any]:
    c = p.control
    return {
        "kind": "GOOSE", "ld_inst": p.ld_inst, "name": c.name, "cb_ref": p.cb_ref,
        "dat_set": p.dat_set_ref, "go_id": c.app_id, "conf_rev": c.conf_rev, "type": c.type,
        "fixed_offs": c.fixed_offs, "security_enable": c.security_enable,
        "subnetwork": p.subnetwork, "address": address_json(p.gse and p.gse.address),
        "min_time_ms": _ms(p.gse and p.gse.min_time),
        "max_time_ms": _ms(p.gse and p.gse.max_time),
        "stream": stream_json(p.stream), "members": [member_json(m) for m in p.members],
        "issues": list(p.issues),
    }


def sv_json(p: SvPublication) -> dict[str, Any]:
    c = p.control
    return {
        "kind": "SV", "ld_inst": p.ld_inst, "name": c.name, "cb_ref": p.cb_ref,
        "dat_set": p.dat_set_ref, "sv_id": c.smv_id, "conf_rev": c.conf_rev,
        "smp_rate": c.smp_rate, "smp_mod": c.smp_mod, "nof_asdu": c.nof_asdu,
        "multicast": c.multicast, "security_enable": c.security_enable,
        "subnetwork": p.subnetwork, "address": address_json(p.smv and p.smv.address),
        "stream": stream_json(p.stream), "members": [member_json(m) for m in p.members],
        "issues": list(p.issues),
    }


def ext_ref_json(ext: ExtRef) -> dict[str, Any]:
    """The ExtRef's attributes as SCL spells them; absent attributes left out."""
    return {attr: getattr(ext, name) for name, attr in EXTREF_ATTRIBUTES
            if getattr(ext, name) is not None}


def subscription_json(s: Subscription) -> dict[str, Any]:
    pub = s.publication
    out = {
        "ln": s.ln_ref, "line": s.ext_ref.line, "ext_ref": ext_ref_json(s.ext_ref),
        "service": s.service,
        "publisher": s.publisher, "cb_ref": pub.cb_ref, "dat_set": pub.dat_set_ref,
        "stream": stream_json(pub.stream),
        "positions": [{"entry": p.entry, "path": list(p.path), "ref": pub.members[p.entry].ref,
                       "b_type": p.type.b_type, "data_type": p.type.data_type}
                      for p in s.positions],
        "role": s.role, "tags": dict(s.tags), "issues": list(pub.issues),
    }
    if isinstance(pub, SvPublication):
        out["channel"] = pub.channel(s.positions[0].entry)
    return out


def unbound_json(u: UnboundInput) -> dict[str, Any]:
    return {"ln": u.ln_ref, "line": u.ext_ref.line, "ext_ref": ext_ref_json(u.ext_ref),
            "reason": u.reason}


def report_json(report: Report, source: str) -> dict[str, Any]:
    return {
        "file": source,
        "schema": None if report.schema_dir is None else str(report.schema_dir),
        "schema_edition": report.schema_edition,
        "file_edition": report.file_edition,
        "note": report.note or None,
        "errors": len(report.errors),
        "warnings": len(report.findings) - len(report.errors),
        "findings": [asdict(f) for f in report.findings],
    }


# --- text ----------------------------------------------------------------------------------

def _address_text(stream: GooseStreamConfig | SvStreamConfig | None) -> str:
    if stream is None:
        return "(not publishable)"
    vlan = "untagged" if stream.vlan_id is None else \
        f"VLAN {stream.vlan_id} prio {stream.vlan_priority}"
    return f"{addr.format_mac(stream.dst_mac)} APPID 0x{stream.appid:04X} {vlan}"


def inspect_text(configs: tuple[IedConfiguration, ...]) -> str:
    lines = []
    for c in configs:
        lines.append(f"{c.name}")
        for p in (*c.goose, *c.sv):
            kind = "GOOSE" if isinstance(p, GoosePublication) else "SV"
            lines.append(f"  publishes {kind} {p.cb_ref} -> {_address_text(p.stream)}, "
                         f"datSet {p.dat_set_ref} ({len(p.members)} members)"
                         + (f"  [{'; '.join(p.issues)}]" if p.issues else ""))
            lines += [f"    {m.index:3d} {m.ref} [{m.fc}] {m.type.data_type}" for m in p.members]
        for s in c.subscriptions:
            where = ", ".join(f"[{p.entry}" + "".join(f".{i}" for i in p.path) + "] "
                              + s.publication.members[p.entry].ref for p in s.positions)
            tags = f"  {s.ext_ref.int_addr}" if s.tags else ""
            lines.append(f"  {s.ln_ref} <- {s.publication.cb_ref}{where}{tags}")
        lines += [f"  {u.ln_ref} unbound: {u.reason}" for u in c.unbound]
    return "\n".join(lines)
