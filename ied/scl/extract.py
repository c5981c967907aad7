"""Extract one IED's configuration (a CID) from an SCD.

The CID holds the IED in full, and of every other IED only what the IED's ExtRefs need to
resolve on their own: the subscribed control blocks with their data sets, the logical nodes
those data sets and ExtRefs name (stripped of instances and inputs), the ConnectedAPs with
just the used GSE/SMV addresses, and the DataTypeTemplates those nodes use. So
`resolve_ied(extract(scd, X), X)` gives X the same streams and positions as the SCD does.
"""

from __future__ import annotations

from dataclasses import replace

from ied.scl.index import LnKey, ln_key
from ied.scl.model import (
    AccessPoint,
    DataTypeTemplates,
    DaType,
    DoType,
    EnumType,
    Ied,
    LDevice,
    LNodeType,
    LogicalNode,
    SclDocument,
)
from ied.scl.resolve import GoosePublication, Resolver, Subscription


def extract(doc: SclDocument, ied_name: str) -> SclDocument:
    """The CID of IED `ied_name`. SclError if the IED is missing or its references dangle."""
    resolver = Resolver(doc)
    config = resolver.ied(ied_name)
    used_cbs = {_cb_key(s) for s in config.subscriptions}
    wanted_lns: set[LnKey] = set()
    for key in used_cbs:
        ied, ld_inst, _, name = key
        located = resolver.index.ldevices[(ied, ld_inst)]
        controls = (*located.ldevice.ln0.gse_controls, *located.ldevice.ln0.smv_controls)
        dat_set = next(c.dat_set for c in controls if c.name == name)
        ds = resolver.index.ln0_dataset(ied, ld_inst, dat_set or "")
        for f in () if ds is None else ds.fcdas:
            wanted_lns.add(ln_key(ied, f.ld_inst or ld_inst, f.prefix, f.ln_class or "",
                                  f.ln_inst))
    for bound in (*config.subscriptions, *config.unbound):
        ext = bound.ext_ref
        if ext.ied_name not in (None, "@", ied_name) and ext.ld_inst and ext.ln_class:
            wanted_lns.add(ln_key(ext.ied_name, ext.ld_inst, ext.prefix, ext.ln_class,
                                  ext.ln_inst))

    ieds = []
    for ied in doc.ieds:
        if ied.name == ied_name:
            ieds.append(ied)
        elif stripped := _strip(ied, used_cbs, wanted_lns):
            ieds.append(stripped)
    kept = {i.name for i in ieds}
    comm = None
    if doc.communication is not None:
        subnets = []
        for sn in doc.communication.subnetworks:
            aps = []
            for ap in sn.connected_aps:
                if ap.ied_name == ied_name:
                    aps.append(ap)
                elif ap.ied_name in kept:
                    gses = tuple(g for g in ap.gses
                                 if (ap.ied_name, g.ld_inst, "GSE", g.cb_name) in used_cbs)
                    smvs = tuple(s for s in ap.smvs
                                 if (ap.ied_name, s.ld_inst, "SMV", s.cb_name) in used_cbs)
                    if gses or smvs:
                        aps.append(replace(ap, gses=gses, smvs=smvs))
            if aps:
                subnets.append(replace(sn, connected_aps=tuple(aps)))
        comm = replace(doc.communication, subnetworks=tuple(subnets))
    templates = None if doc.templates is None else _prune(doc.templates, ieds)
    return replace(doc, header=replace(doc.header, tool_id="ied scl extract"),
                   communication=comm if comm is None or comm.subnetworks else None,
                   ieds=tuple(ieds), templates=templates, source=None)


def _cb_key(sub: Subscription) -> tuple[str, str, str, str]:
    pub = sub.publication
    kind = "GSE" if isinstance(pub, GoosePublication) else "SMV"
    return pub.ied_name, pub.ld_inst, kind, pub.control.name


def _bare(ln: LogicalNode) -> LogicalNode:
    return LogicalNode(ln.ln_class, ln.inst, ln.ln_type, ln.prefix, ln.desc, line=ln.line)


def _strip(ied: Ied, used_cbs: set[tuple[str, str, str, str]],
           wanted: set[LnKey]) -> Ied | None:
    """Only the used control blocks, their data sets and the wanted LNs of a publisher."""
    aps = []
    for ap in ied.access_points:
        lds = []
        for ld in ap.ldevices:
            ln0 = ld.ln0
            gcbs = tuple(c for c in ln0.gse_controls
                         if (ied.name, ld.inst, "GSE", c.name) in used_cbs)
            svcbs = tuple(c for c in ln0.smv_controls
                          if (ied.name, ld.inst, "SMV", c.name) in used_cbs)
            names = {c.dat_set for c in (*gcbs, *svcbs)}
            lns = tuple(_bare(ln) for ln in ld.lns
                        if ln_key(ied.name, ld.inst, ln.prefix, ln.ln_class, ln.inst) in wanted)
            if not (gcbs or svcbs or lns
                    or ln_key(ied.name, ld.inst, "", ln0.ln_class, "") in wanted):
                continue
            new_ln0 = replace(_bare(ln0), gse_controls=gcbs, smv_controls=svcbs,
                              datasets=tuple(d for d in ln0.datasets if d.name in names))
            lds.append(LDevice(ld.inst, new_ln0, lns, ld.ld_name, ld.desc, line=ld.line))
        if lds:
            aps.append(AccessPoint(ap.name, tuple(lds), ap.desc, line=ap.line))
    return replace(ied, access_points=tuple(aps)) if aps else None


def _prune(t: DataTypeTemplates, ieds: list[Ied]) -> DataTypeTemplates:
    """The templates reachable from the LNs kept, in their original order."""
    lnode: dict[str, LNodeType] = {x.id: x for x in t.lnode_types}
    dos: dict[str, DoType] = {x.id: x for x in t.do_types}
    das: dict[str, DaType] = {x.id: x for x in t.da_types}
    used = {ln.ln_type for ied in ieds for ap in ied.access_points for ld in ap.ldevices
            for ln in ld.all_lns}
    todo = [do.type for lt_id in used if lt_id in lnode for do in lnode[lt_id].dos]
    while todo:
        type_id = todo.pop()
        if type_id in used:
            continue
        used.add(type_id)
        children = (dos[type_id].children if type_id in dos
                    else das[type_id].bdas if type_id in das else ())
        todo += [child.type for child in children if child.type is not None]

    def keep(items: tuple[LNodeType | DoType | DaType | EnumType, ...]) -> tuple:  # type: ignore[type-arg]
        return tuple(x for x in items if x.id in used)
    return DataTypeTemplates(keep(t.lnode_types), keep(t.do_types), keep(t.da_types),
                             keep(t.enum_types))
