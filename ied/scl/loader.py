"""Read an SCL file (SCD, ICD, CID, IID, SED, SSD; editions 2003, 2007B, 2007B4) into the
typed model of `ied.scl.model`.

Tolerant where real files differ (no version attributes, lower-case MAC addresses, Private
elements, vendor namespaces, elements the model does not cover), strict where a value is
needed: a missing required attribute or a field that does not parse raises `SclError` with
file, line and element. References between elements are not checked here (see `resolve`
and `validate`), so a file with dangling references still loads.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from lxml import etree

from ied.scl import address as addr
from ied.scl.errors import SclError
from ied.scl.model import (
    EXTREF_ATTRIBUTES,
    LLN0,
    SMV_OPTS,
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
    SdoDef,
    SettingControl,
    Smv,
    SmvControl,
    SubNetwork,
    Val,
)

SCL_NS = "http://www.iec.ch/61850/2003/SCL"

_T = TypeVar("_T")
_Element = etree._Element


def load(path: str | Path) -> SclDocument:
    """Read an SCL file. Raises SclError for unreadable files, bad XML and bad fields."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise SclError(f"cannot read: {exc.strerror or exc}", file=str(path)) from None
    return loads(data, source=str(path))


def loads(data: bytes, source: str = "<memory>") -> SclDocument:
    return from_tree(parse_xml(data, source), source)


def from_tree(root: _Element, source: str) -> SclDocument:
    """The model of an already parsed <SCL> element (see `parse_xml`)."""
    return _Reader(source).document(root)


def parse_xml(data: bytes, source: str) -> _Element:
    """Well-formed XML or SclError; no entity expansion, no network access."""
    parser = etree.XMLParser(resolve_entities=False, no_network=True, remove_comments=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        line = exc.position[0] if exc.position else None
        raise SclError(f"not well-formed XML: {exc.msg}", file=source, line=line) from None
    if etree.QName(root).localname != "SCL":
        raise SclError(f"root element is <{etree.QName(root).localname}>, not <SCL>",
                       file=source, line=root.sourceline)
    return root


class _Reader:
    """Builds the model from one parsed tree; knows the file name for error messages."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.ns = SCL_NS
        self.prefix = f"{{{SCL_NS}}}"

    # --- primitives ------------------------------------------------------------------------

    def error(self, el: _Element, message: str) -> SclError:
        return SclError(message, file=self.source, line=el.sourceline,
                        element=etree.QName(el).localname)

    def all(self, el: _Element, tag: str) -> list[_Element]:
        return el.findall(self.prefix + tag)

    def one(self, el: _Element, tag: str) -> _Element | None:
        return el.find(self.prefix + tag)

    def req(self, el: _Element, name: str) -> str:
        value = el.get(name)
        if value is None:
            raise self.error(el, f"missing required attribute {name!r}")
        return value

    def parse(self, el: _Element, name: str, fn: Callable[[str], _T], text: str) -> _T:
        try:
            return fn(text)
        except ValueError as exc:
            raise self.error(el, f"{name}: {exc}") from None

    def opt_int(self, el: _Element, name: str) -> int | None:
        text = el.get(name)
        if text is None:
            return None
        return self.parse(el, name, lambda t: addr.parse_decimal_int(t, "value"), text)

    def req_int(self, el: _Element, name: str) -> int:
        return self.parse(el, name, lambda t: addr.parse_decimal_int(t, "value"),
                          self.req(el, name))

    def count(self, el: _Element, name: str) -> int | str:
        """DA/SDO count: a number, or (2007B4) the name of the attribute holding it."""
        text = el.get(name, "0").strip()
        return int(text) if text.isdigit() else text

    def bool(self, el: _Element, name: str, default: bool) -> bool:
        text = el.get(name)
        if text is None:
            return default
        value = {"true": True, "1": True, "false": False, "0": False}.get(text.strip())
        if value is None:
            raise self.error(el, f"{name}: {text!r} is not a boolean")
        return value

    def text(self, el: _Element) -> str:
        return (el.text or "").strip()

    # --- document --------------------------------------------------------------------------

    def document(self, root: _Element) -> SclDocument:
        self.ns = etree.QName(root).namespace or ""
        if self.ns not in (SCL_NS, ""):
            raise self.error(root, f"namespace {self.ns!r} is not the SCL namespace {SCL_NS!r}")
        self.prefix = f"{{{self.ns}}}" if self.ns else ""
        header = self.one(root, "Header")
        if header is None:
            raise self.error(root, "missing <Header>")
        comm = self.one(root, "Communication")
        dtt = self.one(root, "DataTypeTemplates")
        return SclDocument(
            header=SclHeader(id=header.get("id", ""), version=header.get("version"),
                          revision=header.get("revision"), tool_id=header.get("toolID"),
                          name_structure=header.get("nameStructure")),
            version=root.get("version"), revision=root.get("revision"),
            release=root.get("release"),
            communication=None if comm is None else self.communication(comm),
            ieds=tuple(self.ied(el) for el in self.all(root, "IED")),
            templates=None if dtt is None else self.templates(dtt),
            source=self.source,
        )

    # --- Communication ---------------------------------------------------------------------

    def communication(self, el: _Element) -> Communication:
        return Communication(
            subnetworks=tuple(self.subnetwork(sn) for sn in self.all(el, "SubNetwork")),
            desc=el.get("desc"))

    def subnetwork(self, el: _Element) -> SubNetwork:
        bit_rate = self.one(el, "BitRate")
        return SubNetwork(
            name=self.req(el, "name"), type=el.get("type"), desc=el.get("desc"),
            bit_rate=None if bit_rate is None else self.bit_rate(bit_rate),
            connected_aps=tuple(self.connected_ap(ap) for ap in self.all(el, "ConnectedAP")),
            line=el.sourceline)

    def bit_rate(self, el: _Element) -> float:
        factor = {"M": 1.0, "k": 1e-3, "": 1e-6, "G": 1e3}.get(el.get("multiplier", "M"))
        if factor is None:
            raise self.error(el, f"multiplier {el.get('multiplier')!r} is not M, k or G")
        try:
            return float(self.text(el)) * factor
        except ValueError:
            raise self.error(el, f"bit rate {self.text(el)!r} is not a number") from None

    def connected_ap(self, el: _Element) -> ConnectedAp:
        address = self.one(el, "Address")
        return ConnectedAp(
            ied_name=self.req(el, "iedName"), ap_name=self.req(el, "apName"),
            address=None if address is None else self.address(address),
            gses=tuple(self.gse(g) for g in self.all(el, "GSE")),
            smvs=tuple(self.smv(s) for s in self.all(el, "SMV")),
            desc=el.get("desc"), line=el.sourceline)

    def address(self, el: _Element) -> Address:
        fields: dict[str, object] = {}
        other: list[tuple[str, str]] = []
        parsers: dict[str, tuple[str, Callable[[str], object]]] = {
            "MAC-Address": ("mac", addr.parse_mac),
            "APPID": ("appid", lambda t: addr.parse_hex(t, "APPID")),
            "VLAN-ID": ("vlan_id", lambda t: addr.parse_hex(t, "VLAN-ID")),
            "VLAN-PRIORITY": ("vlan_priority",
                              lambda t: addr.parse_decimal_int(t, "VLAN-PRIORITY")),
        }
        for p in self.all(el, "P"):
            ptype = self.req(p, "type")
            if ptype not in parsers:
                other.append((ptype, self.text(p)))
                continue
            name, fn = parsers[ptype]
            if name in fields:
                raise self.error(p, f"second P of type {ptype!r} in one Address")
            fields[name] = self.parse(p, ptype, fn, self.text(p))
        return Address(**fields, other=tuple(other), line=el.sourceline)  # type: ignore[arg-type]

    def duration(self, el: _Element | None) -> float | None:
        if el is None:
            return None
        return self.parse(el, etree.QName(el).localname,
                          lambda t: addr.parse_duration(t, el.get("unit"), el.get("multiplier")),
                          self.text(el))

    def gse(self, el: _Element) -> Gse:
        address = self.one(el, "Address")
        return Gse(
            ld_inst=self.req(el, "ldInst"), cb_name=self.req(el, "cbName"),
            address=None if address is None else self.address(address),
            min_time=self.duration(self.one(el, "MinTime")),
            max_time=self.duration(self.one(el, "MaxTime")),
            desc=el.get("desc"), line=el.sourceline)

    def smv(self, el: _Element) -> Smv:
        address = self.one(el, "Address")
        return Smv(ld_inst=self.req(el, "ldInst"), cb_name=self.req(el, "cbName"),
                   address=None if address is None else self.address(address),
                   desc=el.get("desc"), line=el.sourceline)

    # --- IED -------------------------------------------------------------------------------

    def ied(self, el: _Element) -> Ied:
        return Ied(
            name=self.req(el, "name"),
            access_points=tuple(self.access_point(ap) for ap in self.all(el, "AccessPoint")),
            desc=el.get("desc"), type=el.get("type"), manufacturer=el.get("manufacturer"),
            config_version=el.get("configVersion"), line=el.sourceline)

    def access_point(self, el: _Element) -> AccessPoint:
        server = self.one(el, "Server")
        lds = () if server is None else tuple(self.ldevice(ld)
                                              for ld in self.all(server, "LDevice"))
        return AccessPoint(name=self.req(el, "name"), ldevices=lds, desc=el.get("desc"),
                           line=el.sourceline)

    def ldevice(self, el: _Element) -> LDevice:
        ln0 = self.one(el, "LN0")
        if ln0 is None:
            raise self.error(el, "LDevice has no <LN0>")
        return LDevice(
            inst=self.req(el, "inst"), ln0=self.logical_node(ln0, is_ln0=True),
            lns=tuple(self.logical_node(ln, is_ln0=False) for ln in self.all(el, "LN")),
            ld_name=el.get("ldName"), desc=el.get("desc"), line=el.sourceline)

    def logical_node(self, el: _Element, *, is_ln0: bool) -> LogicalNode:
        inputs = self.one(el, "Inputs")
        sgcb = self.one(el, "SettingControl") if is_ln0 else None
        return LogicalNode(
            ln_class=el.get("lnClass", LLN0) if is_ln0 else self.req(el, "lnClass"),
            inst=el.get("inst", "") if is_ln0 else self.req(el, "inst"),
            ln_type=self.req(el, "lnType"), prefix=el.get("prefix", ""), desc=el.get("desc"),
            datasets=tuple(self.dataset(ds) for ds in self.all(el, "DataSet")),
            dois=tuple(self.doi(d) for d in self.all(el, "DOI")),
            inputs=() if inputs is None else tuple(self.ext_ref(x)
                                                   for x in self.all(inputs, "ExtRef")),
            gse_controls=tuple(self.gse_control(c) for c in self.all(el, "GSEControl"))
            if is_ln0 else (),
            smv_controls=tuple(self.smv_control(c) for c in self.all(el, "SampledValueControl"))
            if is_ln0 else (),
            setting_control=None if sgcb is None else SettingControl(
                num_of_sgs=self.req_int(sgcb, "numOfSGs"),
                act_sg=self.opt_int(sgcb, "actSG") or 1, desc=sgcb.get("desc"),
                line=sgcb.sourceline),
            line=el.sourceline)

    def dataset(self, el: _Element) -> DataSet:
        return DataSet(name=self.req(el, "name"),
                       fcdas=tuple(self.fcda(f) for f in self.all(el, "FCDA")),
                       desc=el.get("desc"), line=el.sourceline)

    def fcda(self, el: _Element) -> Fcda:
        return Fcda(fc=self.req(el, "fc"), ld_inst=el.get("ldInst"), prefix=el.get("prefix", ""),
                    ln_class=el.get("lnClass"), ln_inst=el.get("lnInst"),
                    do_name=el.get("doName"), da_name=el.get("daName"),
                    ix=self.opt_int(el, "ix"), line=el.sourceline)

    def gse_control(self, el: _Element) -> GseControl:
        return GseControl(
            name=self.req(el, "name"), app_id=self.req(el, "appID"), dat_set=el.get("datSet"),
            conf_rev=self.opt_int(el, "confRev"), type=el.get("type", "GOOSE"),
            fixed_offs=self.bool(el, "fixedOffs", False),
            security_enable=el.get("securityEnable", "None"), desc=el.get("desc"),
            line=el.sourceline)

    def smv_control(self, el: _Element) -> SmvControl:
        opts = self.one(el, "SmvOpts")
        flags = () if opts is None else tuple(
            name for name in SMV_OPTS if self.bool(opts, name, False))
        return SmvControl(
            name=self.req(el, "name"), smv_id=self.req(el, "smvID"),
            smp_rate=self.req_int(el, "smpRate"), nof_asdu=self.req_int(el, "nofASDU"),
            dat_set=el.get("datSet"), conf_rev=self.opt_int(el, "confRev"),
            smp_mod=el.get("smpMod", "SmpPerPeriod"), multicast=self.bool(el, "multicast", True),
            security_enable=el.get("securityEnable", "None"), smv_opts=flags,
            desc=el.get("desc"), line=el.sourceline)

    def ext_ref(self, el: _Element) -> ExtRef:
        return ExtRef(**{field: el.get(attr) for field, attr in EXTREF_ATTRIBUTES},
                      line=el.sourceline)

    def vals(self, el: _Element) -> tuple[Val, ...]:
        return tuple(Val(text=v.text or "", s_group=self.opt_int(v, "sGroup"))
                     for v in self.all(el, "Val"))

    def instance_children(self, el: _Element) -> tuple[Sdi | Dai, ...]:
        out: list[Sdi | Dai] = []
        for child in el:
            if not isinstance(child.tag, str):
                continue
            tag = etree.QName(child)
            if (tag.namespace or "") != self.ns:
                continue
            if tag.localname == "SDI":
                out.append(Sdi(name=self.req(child, "name"),
                               children=self.instance_children(child),
                               ix=self.opt_int(child, "ix"), desc=child.get("desc")))
            elif tag.localname == "DAI":
                out.append(Dai(name=self.req(child, "name"), vals=self.vals(child),
                               ix=self.opt_int(child, "ix"), val_kind=child.get("valKind"),
                               desc=child.get("desc")))
        return tuple(out)

    def doi(self, el: _Element) -> Doi:
        return Doi(name=self.req(el, "name"), children=self.instance_children(el),
                   ix=self.opt_int(el, "ix"), desc=el.get("desc"))

    # --- DataTypeTemplates -----------------------------------------------------------------

    def templates(self, el: _Element) -> DataTypeTemplates:
        return DataTypeTemplates(
            lnode_types=tuple(self.lnode_type(t) for t in self.all(el, "LNodeType")),
            do_types=tuple(self.do_type(t) for t in self.all(el, "DOType")),
            da_types=tuple(DaType(id=self.req(t, "id"),
                                  bdas=tuple(self.da_def(b, fc=None)
                                             for b in self.all(t, "BDA")),
                                  desc=t.get("desc"), line=t.sourceline)
                           for t in self.all(el, "DAType")),
            enum_types=tuple(self.enum_type(t) for t in self.all(el, "EnumType")))

    def lnode_type(self, el: _Element) -> LNodeType:
        return LNodeType(
            id=self.req(el, "id"), ln_class=self.req(el, "lnClass"),
            dos=tuple(DoDef(name=self.req(d, "name"), type=self.req(d, "type"),
                            desc=d.get("desc"), transient=self.bool(d, "transient", False))
                      for d in self.all(el, "DO")),
            desc=el.get("desc"), line=el.sourceline)

    def do_type(self, el: _Element) -> DoType:
        children: list[DaDef | SdoDef] = []
        for child in el:
            if not isinstance(child.tag, str) or (etree.QName(child).namespace or "") != self.ns:
                continue
            local = etree.QName(child).localname
            if local == "DA":
                children.append(self.da_def(child, fc=self.req(child, "fc")))
            elif local == "SDO":
                children.append(SdoDef(name=self.req(child, "name"), type=self.req(child, "type"),
                                       count=self.count(child, "count"), desc=child.get("desc")))
        return DoType(id=self.req(el, "id"), cdc=self.req(el, "cdc"), children=tuple(children),
                      desc=el.get("desc"), line=el.sourceline)

    def da_def(self, el: _Element, *, fc: str | None) -> DaDef:
        return DaDef(
            name=self.req(el, "name"), b_type=self.req(el, "bType"), fc=fc, type=el.get("type"),
            count=self.count(el, "count"), vals=self.vals(el),
            dchg=self.bool(el, "dchg", False), qchg=self.bool(el, "qchg", False),
            dupd=self.bool(el, "dupd", False), val_kind=el.get("valKind"), desc=el.get("desc"))

    def enum_type(self, el: _Element) -> EnumType:
        return EnumType(
            id=self.req(el, "id"),
            values=tuple(EnumVal(ord=self.parse(v, "ord", int, self.req(v, "ord")),
                                 text=v.text or "", desc=v.get("desc"))
                         for v in self.all(el, "EnumVal")),
            desc=el.get("desc"), line=el.sourceline)
