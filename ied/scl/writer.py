"""Write the typed model back as SCL XML (edition 2007B4 element order).

The inverse of `loader`: `loads(to_xml(doc)) == doc` for every model, and for a model the
loader produced from our own output `to_xml` gives the same bytes again. Output is
deterministic: elements in model order, attributes in a fixed order, no timestamps. The four
address fields carry `xsi:type` so schema validation also checks their text patterns.
"""

from __future__ import annotations

from pathlib import Path

from lxml import etree

from ied.scl import address as addr
from ied.scl.loader import SCL_NS
from ied.scl.model import (
    EXTREF_ATTRIBUTES,
    SMV_OPTS,
    Address,
    Communication,
    DaDef,
    Dai,
    DataSet,
    DataTypeTemplates,
    Doi,
    DoType,
    ExtRef,
    Gse,
    GseControl,
    Ied,
    LDevice,
    LogicalNode,
    SclDocument,
    Sdi,
    SdoDef,
    SmvControl,
    Val,
)

XSI_NS = "http://www.w3.org/2001/XMLSchema-instance"
_XSI_TYPE = f"{{{XSI_NS}}}type"
_E = etree._Element


def to_xml(doc: SclDocument) -> bytes:
    root = etree.Element(_q("SCL"), nsmap={None: SCL_NS, "xsi": XSI_NS})
    _attrs(root, version=doc.version, revision=doc.revision, release=doc.release)
    h = doc.header
    _attrs(_sub(root, "Header"), id=h.id, version=h.version, revision=h.revision,
           toolID=h.tool_id, nameStructure=h.name_structure)
    if doc.communication is not None:
        _communication(root, doc.communication)
    for ied in doc.ieds:
        _ied(root, ied)
    if doc.templates is not None:
        _templates(root, doc.templates)
    etree.indent(root, space="\t")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def write(doc: SclDocument, path: str | Path) -> None:
    Path(path).write_bytes(to_xml(doc))


# --- helpers -------------------------------------------------------------------------------

def _q(tag: str) -> str:
    return f"{{{SCL_NS}}}{tag}"


def _sub(parent: _E, tag: str, text: str | None = None) -> _E:
    el = etree.SubElement(parent, _q(tag))
    if text is not None:
        el.text = text
    return el


def _attrs(el: _E, **values: object) -> _E:
    """Set the attributes that are not None, in argument order; bools as 'true'/'false'."""
    for name, value in values.items():
        if value is None:
            continue
        if isinstance(value, bool):
            value = "true" if value else "false"
        el.set(name.rstrip("_"), str(value))
    return el


def _true(flag: bool) -> bool | None:
    """Write a false-by-default boolean only when it is true."""
    return True if flag else None


def _vals(parent: _E, vals: tuple[Val, ...]) -> None:
    for val in vals:
        _attrs(_sub(parent, "Val", val.text), sGroup=val.s_group)


# --- Communication -------------------------------------------------------------------------

def _communication(root: _E, comm: Communication) -> None:
    el = _attrs(_sub(root, "Communication"), desc=comm.desc)
    for sn in comm.subnetworks:
        sn_el = _attrs(_sub(el, "SubNetwork"), name=sn.name, desc=sn.desc, type=sn.type)
        if sn.bit_rate is not None:
            _attrs(_sub(sn_el, "BitRate", repr(sn.bit_rate)), unit="b/s", multiplier="M")
        for ap in sn.connected_aps:
            ap_el = _attrs(_sub(sn_el, "ConnectedAP"), iedName=ap.ied_name, apName=ap.ap_name,
                           desc=ap.desc)
            if ap.address is not None:
                _address(ap_el, ap.address)
            for gse in ap.gses:
                _gse(ap_el, gse)
            for smv in ap.smvs:
                smv_el = _attrs(_sub(ap_el, "SMV"), ldInst=smv.ld_inst, cbName=smv.cb_name,
                                desc=smv.desc)
                if smv.address is not None:
                    _address(smv_el, smv.address)


def _address(parent: _E, a: Address) -> None:
    el = _sub(parent, "Address")
    for ptype, text in a.other:
        _attrs(_sub(el, "P", text), type=ptype)
    typed = (
        ("MAC-Address", None if a.mac is None else addr.format_mac(a.mac)),
        ("APPID", None if a.appid is None else addr.format_appid(a.appid)),
        ("VLAN-ID", None if a.vlan_id is None else addr.format_vlan_id(a.vlan_id)),
        ("VLAN-PRIORITY", None if a.vlan_priority is None else str(a.vlan_priority)),
    )
    for ptype, text in typed:
        if text is not None:
            p = _attrs(_sub(el, "P", text), type=ptype)
            p.set(_XSI_TYPE, f"tP_{ptype}")


def _gse(parent: _E, gse: Gse) -> None:
    el = _attrs(_sub(parent, "GSE"), ldInst=gse.ld_inst, cbName=gse.cb_name, desc=gse.desc)
    if gse.address is not None:
        _address(el, gse.address)
    for tag, value in (("MinTime", gse.min_time), ("MaxTime", gse.max_time)):
        if value is not None:
            _attrs(_sub(el, tag, addr.format_ms(value)), unit="s", multiplier="m")


# --- IED -----------------------------------------------------------------------------------

def _ied(root: _E, ied: Ied) -> None:
    el = _attrs(_sub(root, "IED"), name=ied.name, desc=ied.desc, type=ied.type,
                manufacturer=ied.manufacturer, configVersion=ied.config_version)
    for ap in ied.access_points:
        ap_el = _attrs(_sub(el, "AccessPoint"), name=ap.name, desc=ap.desc)
        if ap.ldevices:
            server = _sub(ap_el, "Server")
            _sub(server, "Authentication")
            for ld in ap.ldevices:
                _ldevice(server, ld)


def _ldevice(server: _E, ld: LDevice) -> None:
    el = _attrs(_sub(server, "LDevice"), inst=ld.inst, ldName=ld.ld_name, desc=ld.desc)
    _logical_node(el, ld.ln0, "LN0")
    for ln in ld.lns:
        _logical_node(el, ln, "LN")


def _logical_node(parent: _E, ln: LogicalNode, tag: str) -> None:
    el = _attrs(_sub(parent, tag), desc=ln.desc, prefix=ln.prefix or None,
                lnClass=ln.ln_class, inst=ln.inst, lnType=ln.ln_type)
    for ds in ln.datasets:
        _dataset(el, ds)
    for doi in ln.dois:
        _instance(el, doi)
    if ln.inputs:
        inputs = _sub(el, "Inputs")
        for ext in ln.inputs:
            _ext_ref(inputs, ext)
    for gcb in ln.gse_controls:
        _gse_control(el, gcb)
    for svcb in ln.smv_controls:
        _smv_control(el, svcb)
    if ln.setting_control is not None:
        sg = ln.setting_control
        _attrs(_sub(el, "SettingControl"), desc=sg.desc, numOfSGs=sg.num_of_sgs, actSG=sg.act_sg)


def _dataset(parent: _E, ds: DataSet) -> None:
    el = _attrs(_sub(parent, "DataSet"), name=ds.name, desc=ds.desc)
    for f in ds.fcdas:
        _attrs(_sub(el, "FCDA"), ldInst=f.ld_inst, prefix=f.prefix or None, lnClass=f.ln_class,
               lnInst=f.ln_inst, doName=f.do_name, daName=f.da_name, fc=f.fc, ix=f.ix)


def _instance(parent: _E, node: Doi | Sdi | Dai) -> None:
    if isinstance(node, Dai):
        el = _attrs(_sub(parent, "DAI"), desc=node.desc, name=node.name, valKind=node.val_kind,
                    ix=node.ix)
        _vals(el, node.vals)
        return
    tag = "DOI" if isinstance(node, Doi) else "SDI"
    el = _attrs(_sub(parent, tag), desc=node.desc, name=node.name, ix=node.ix)
    for child in node.children:
        _instance(el, child)


def _ext_ref(parent: _E, ext: ExtRef) -> None:
    el = _sub(parent, "ExtRef")
    for field, attr in EXTREF_ATTRIBUTES:
        value = getattr(ext, field)
        if value is not None:
            el.set(attr, value)


def _gse_control(parent: _E, gcb: GseControl) -> None:
    _attrs(_sub(parent, "GSEControl"), desc=gcb.desc, name=gcb.name, datSet=gcb.dat_set,
           confRev=gcb.conf_rev, type=gcb.type, appID=gcb.app_id,
           fixedOffs=_true(gcb.fixed_offs),
           securityEnable=None if gcb.security_enable == "None" else gcb.security_enable)


def _smv_control(parent: _E, svcb: SmvControl) -> None:
    el = _attrs(_sub(parent, "SampledValueControl"), desc=svcb.desc, name=svcb.name,
                datSet=svcb.dat_set, confRev=svcb.conf_rev, smvID=svcb.smv_id,
                multicast=None if svcb.multicast else False, smpRate=svcb.smp_rate,
                nofASDU=svcb.nof_asdu, smpMod=svcb.smp_mod,
                securityEnable=None if svcb.security_enable == "None" else svcb.security_enable)
    opts = _sub(el, "SmvOpts")
    for name in SMV_OPTS:
        if name in svcb.smv_opts:
            opts.set(name, "true")


# --- DataTypeTemplates ---------------------------------------------------------------------

def _templates(root: _E, dtt: DataTypeTemplates) -> None:
    el = _sub(root, "DataTypeTemplates")
    for lt in dtt.lnode_types:
        lt_el = _attrs(_sub(el, "LNodeType"), id=lt.id, desc=lt.desc, lnClass=lt.ln_class)
        for do in lt.dos:
            _attrs(_sub(lt_el, "DO"), name=do.name, type=do.type, desc=do.desc,
                   transient=_true(do.transient))
    for dt in dtt.do_types:
        _do_type(el, dt)
    for at in dtt.da_types:
        at_el = _attrs(_sub(el, "DAType"), id=at.id, desc=at.desc)
        for bda in at.bdas:
            _da_def(at_el, bda, "BDA")
    for et in dtt.enum_types:
        et_el = _attrs(_sub(el, "EnumType"), id=et.id, desc=et.desc)
        for ev in et.values:
            _attrs(_sub(et_el, "EnumVal", ev.text), ord=ev.ord, desc=ev.desc)


def _do_type(parent: _E, dt: DoType) -> None:
    el = _attrs(_sub(parent, "DOType"), id=dt.id, desc=dt.desc, cdc=dt.cdc)
    for child in dt.children:
        if isinstance(child, SdoDef):
            _attrs(_sub(el, "SDO"), name=child.name, type=child.type, desc=child.desc,
                   count=child.count or None)
        else:
            _da_def(el, child, "DA")


def _da_def(parent: _E, da: DaDef, tag: str) -> None:
    el = _attrs(_sub(parent, tag), desc=da.desc, name=da.name, fc=da.fc, bType=da.b_type,
                type=da.type, count=da.count or None, valKind=da.val_kind,
                dchg=_true(da.dchg), qchg=_true(da.qchg), dupd=_true(da.dupd))
    _vals(el, da.vals)
