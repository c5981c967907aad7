"""Check an SCL file: against the IEC 61850-6 XML schema, and semantically.

Semantic checks (each finding names file, line and element):
  error    duplicate APPID or MAC among the GSE (or among the SMV) of one subnetwork
  error    MAC not multicast; APPID outside 0x0000-0x3FFF (GOOSE) / 0x4000-0x7FFF (SV);
           VLAN-ID above 0xFFE; VLAN-PRIORITY above 7; GSE/SMV without MAC or APPID;
           MinTime above MaxTime
  warning  MAC outside 01-0C-CD-01-00-00..01-FF (GOOSE) / 01-0C-CD-04-00-00..01-FF (SV)
  error    a control block names a data set that does not exist; a GSE/SMV or ConnectedAP
           names a control block, IED or access point that does not exist
  warning  a control block without data set, or without a GSE/SMV address
  error    an FCDA or an LN whose type does not resolve in the DataTypeTemplates
  error    an ExtRef to an LN, control block or value that does not exist
  warning  an ExtRef to an IED that is not in the file (an SED or a partial SCD)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from lxml import etree

from ied.scl import address as addr
from ied.scl.errors import SclError
from ied.scl.loader import from_tree, parse_xml
from ied.scl.model import Address, ExtRef, Gse, LogicalNode, SclDocument, Smv
from ied.scl.resolve import Resolver, Subscription, UnboundInput

ERROR, WARNING = "error", "warning"


@dataclass(frozen=True, slots=True)
class Finding:
    severity: str       # "error" or "warning"
    file: str
    line: int | None
    element: str        # the element's tag, e.g. "ExtRef"
    message: str
    check: str          # "schema" or the semantic check's name

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line is not None else self.file
        return f"{where}: {self.severity}: <{self.element}> {self.message}"


@dataclass(frozen=True, slots=True)
class Report:
    findings: tuple[Finding, ...]
    schema_dir: Path | None   # None when schema validation was skipped
    schema_edition: str | None = None  # the schema's version, e.g. "2007B4"
    file_edition: str | None = None    # what the file's <SCL> declares, e.g. "2007B"
    note: str = ""                     # why a finding may be an edition difference

    @property
    def errors(self) -> tuple[Finding, ...]:
        return tuple(f for f in self.findings if f.severity == ERROR)


@lru_cache(maxsize=4)
def load_schema(xsd_dir: Path) -> etree.XMLSchema:
    """The SCL schema of a folder holding SCL.xsd; SclError if it cannot be used."""
    path = xsd_dir / "SCL.xsd"
    try:
        return etree.XMLSchema(etree.parse(str(path)))
    except (OSError, etree.XMLSchemaParseError, etree.XMLSyntaxError) as exc:
        raise SclError(f"cannot use schema: {exc}", file=str(path)) from None


def file_edition(root: etree._Element) -> str | None:
    """The edition the file's <SCL> declares: version, revision, release ("2007B4")."""
    parts = [root.get(name) or "" for name in ("version", "revision", "release")]
    return "".join(parts) or None


def schema_edition(xsd_dir: Path) -> str | None:
    """The version the schema's SCL.xsd states (xs:schema/@version), e.g. "2007B4"."""
    try:
        return etree.parse(str(xsd_dir / "SCL.xsd")).getroot().get("version")
    except (OSError, etree.XMLSyntaxError):
        return None


def choose_schema(xsd_dir: Path, edition: str | None) -> Path:
    """The schema folder for the file's edition: `xsd_dir`, or a sibling folder of schemas
    (SCL2007B, SCL2003, ...) whose version is the file's; `xsd_dir` when none is."""
    siblings = sorted(p.parent for p in xsd_dir.parent.glob("*/SCL.xsd"))
    return next((d for d in [xsd_dir, *siblings] if schema_edition(d) == edition), xsd_dir)


# Attributes an older edition's <SCL> does not carry: missing them is no error there.
_EDITION_ATTRIBUTES = ("'version'", "'revision'", "'release'")


def validate_bytes(data: bytes, source: str, xsd_dir: Path | None) -> Report:
    """Schema findings (when `xsd_dir` is given) and semantic findings of one file.
    SclError when the file cannot be read as SCL at all (bad XML, unparseable fields).
    The schema is the one of the file's edition where there is one; otherwise the note
    says which was used, and the <SCL> attributes only a newer edition requires are
    warnings ("edition"), not errors."""
    root = parse_xml(data, source)
    edition = file_edition(root)
    findings: list[Finding] = []
    used, note = None, ""
    if xsd_dir is not None:
        xsd_dir = choose_schema(xsd_dir, edition)
        used = schema_edition(xsd_dir)
        found = schema_findings(root, source, load_schema(xsd_dir))
        if edition != used:
            note = (f"the file declares edition {edition or 'none (no version attribute)'}; "
                    f"no schema of that edition at hand, so it was checked against {used}: a "
                    "finding may be an edition difference")
            found = [_as_edition_difference(f) for f in found]
        findings += found
    findings += semantic_findings(from_tree(root, source))
    return Report(tuple(findings), xsd_dir, used, edition, note)


def _as_edition_difference(finding: Finding) -> Finding:
    if finding.element == "SCL" and "is required" in finding.message and any(
            a in finding.message for a in _EDITION_ATTRIBUTES):
        return Finding(WARNING, finding.file, finding.line, finding.element,
                       f"{finding.message} (by the newer schema: an edition difference)",
                       "edition")
    return finding


def schema_findings(root: etree._Element, source: str,
                    schema: etree.XMLSchema) -> list[Finding]:
    schema.validate(root)
    out = []
    for e in schema.error_log:
        element, message = "SCL", e.message
        if message.startswith("Element '"):
            tag, _, rest = message[len("Element '"):].partition("'")
            element, message = etree.QName(tag).localname, rest.lstrip(":, ")
        out.append(Finding(ERROR, source, e.line, element, message, "schema"))
    return out


def semantic_findings(doc: SclDocument) -> list[Finding]:
    return _Checker(doc).run()


class _Checker:
    def __init__(self, doc: SclDocument) -> None:
        self.doc = doc
        self.file = doc.source or "<memory>"
        self.resolver = Resolver(doc)
        self.index = self.resolver.index
        self.findings: dict[tuple[int | None, str], Finding] = {}

    def add(self, severity: str, line: int | None, element: str, message: str,
            check: str) -> None:
        self.findings.setdefault((line, message),
                                 Finding(severity, self.file, line, element, message, check))

    def add_error(self, exc: SclError, check: str) -> None:
        self.add(ERROR, exc.line, exc.element or "SCL", exc.message, check)

    def run(self) -> list[Finding]:
        self.names()
        self.communication()
        self.ieds()
        return sorted(self.findings.values(), key=lambda f: (f.line or 0, f.message))

    def names(self) -> None:
        seen: set[str] = set()
        for ied in self.doc.ieds:
            if ied.name in seen:
                self.add(ERROR, ied.line, "IED", f"IED name {ied.name!r} occurs twice",
                         "duplicate-name")
            seen.add(ied.name)

    # --- Communication ---------------------------------------------------------------------

    def communication(self) -> None:
        if self.doc.communication is None:
            return
        for sn in self.doc.communication.subnetworks:
            used: dict[tuple[str, str, object], str] = {}
            for cap in sn.connected_aps:
                ied = self.index.ieds.get(cap.ied_name)
                if ied is None:
                    self.add(ERROR, cap.line, "ConnectedAP",
                             f"iedName {cap.ied_name!r} is not an IED of this file",
                             "dangling-reference")
                elif all(ap.name != cap.ap_name for ap in ied.access_points):
                    self.add(ERROR, cap.line, "ConnectedAP",
                             f"{cap.ied_name} has no access point {cap.ap_name!r}",
                             "dangling-reference")
                for kind, cbs in (("GSE", cap.gses), ("SMV", cap.smvs)):
                    for cb in cbs:
                        self.control_block_address(sn.name, cap.ied_name, kind, cb, used)

    def control_block_address(self, subnet: str, ied: str, kind: str, cb: Gse | Smv,
                              used: dict[tuple[str, str, object], str]) -> None:
        name = f"{ied}/{cb.ld_inst}/{cb.cb_name}"
        blocks = self.index.gse_controls if kind == "GSE" else self.index.smv_controls
        if ied in self.index.ieds and (ied, cb.ld_inst, cb.cb_name) not in blocks:
            control = "GSEControl" if kind == "GSE" else "SampledValueControl"
            self.add(ERROR, cb.line, kind, f"{name}: no {control} {cb.cb_name!r} in "
                     f"{ied}/{cb.ld_inst}/LLN0", "dangling-reference")
        a = cb.address
        if a is None or a.mac is None or a.appid is None:
            self.add(ERROR, cb.line, kind, f"{name}: Address lacks MAC-Address or APPID",
                     "address")
        if a is not None:
            self.address_ranges(name, kind, a, cb.line)
            for what, value in (("APPID", a.appid), ("MAC", a.mac)):
                if value is None:
                    continue
                display = addr.format_appid(value) if isinstance(value, int) \
                    else addr.format_mac(value)
                other = used.setdefault((kind, what, value), name)
                if other != name:
                    self.add(ERROR, cb.line, kind, f"{name}: {what} {display} is also used by "
                             f"{other} on subnetwork {subnet}", f"duplicate-{what.lower()}")
        if isinstance(cb, Gse) and None not in (cb.min_time, cb.max_time) \
                and cb.min_time > cb.max_time:  # type: ignore[operator]
            self.add(ERROR, cb.line, kind, f"{name}: MinTime is above MaxTime", "timing")

    def address_ranges(self, name: str, kind: str, a: Address, line: int | None) -> None:
        mac_range, appid_range = ((addr.GOOSE_MAC_RANGE, addr.GOOSE_APPID_RANGE)
                                  if kind == "GSE" else (addr.SV_MAC_RANGE, addr.SV_APPID_RANGE))
        label = "GOOSE" if kind == "GSE" else "SV"
        if a.mac is not None:
            text = addr.format_mac(a.mac)
            if not a.mac[0] & 1:
                self.add(ERROR, line, "P", f"{name}: MAC-Address {text} is not multicast",
                         "range")
            elif not mac_range[0] <= a.mac <= mac_range[1]:
                self.add(WARNING, line, "P", f"{name}: MAC-Address {text} is outside the "
                         f"{label} range {addr.format_mac(mac_range[0])}.."
                         f"{addr.format_mac(mac_range[1])}", "range")
        if a.appid is not None and not appid_range[0] <= a.appid <= appid_range[1]:
            self.add(ERROR, line, "P", f"{name}: APPID {addr.format_appid(a.appid)} is outside "
                     f"the {label} range {appid_range[0]:04X}..{appid_range[1]:04X}", "range")
        if a.vlan_id is not None and a.vlan_id > addr.VLAN_ID_MAX:
            self.add(ERROR, line, "P", f"{name}: VLAN-ID {a.vlan_id:03X} is above "
                     f"{addr.VLAN_ID_MAX:03X}", "range")
        if a.vlan_priority is not None and a.vlan_priority > addr.VLAN_PRIORITY_MAX:
            self.add(ERROR, line, "P", f"{name}: VLAN-PRIORITY {a.vlan_priority} is above "
                     f"{addr.VLAN_PRIORITY_MAX}", "range")

    # --- IEDs ------------------------------------------------------------------------------

    def ieds(self) -> None:
        for ied in self.doc.ieds:
            for ap in ied.access_points:
                for ld in ap.ldevices:
                    for ln in ld.all_lns:
                        self.logical_node(ied.name, ld.inst, ln)
                    self.control_blocks(ied.name, ld.inst)
                    for ln in ld.all_lns:
                        for ext in ln.inputs:
                            try:
                                bound = self.resolver.bind(ext, f"{ld.inst}/{ln.name}")
                            except SclError as exc:
                                if exc.line != ext.line:  # the source is broken, not the ExtRef
                                    exc = SclError(f"source {ext.ied_name}/{ext.src_cb_name or '?'}"
                                                   f" does not resolve: {exc.message}",
                                                   line=ext.line, element="ExtRef")
                                self.add_error(exc, "dangling-reference")
                            else:
                                self.unbound_input(ext, bound)

    def unbound_input(self, ext: ExtRef, bound: Subscription | UnboundInput) -> None:
        """An ExtRef to an IED outside the file is what an SED or a partial SCD holds: a
        warning. One to an LN missing from an IED that is here is an error."""
        if isinstance(bound, Subscription) or ext.ied_name in (None, "@") \
                or ext.service_type in ("Report", "Poll"):
            return
        if ext.ied_name not in self.index.ieds:
            self.add(WARNING, ext.line, "ExtRef", f"{bound.reason}: bound in another file "
                     "(an SED or a partial SCD)", "outside-reference")
        else:
            self.add(ERROR, ext.line, "ExtRef", bound.reason, "dangling-reference")

    def logical_node(self, ied: str, ld_inst: str, ln: LogicalNode) -> None:
        if ln.ln_type not in self.index.lnode_types:
            self.add(ERROR, ln.line, "LN0" if ln.ln_class == "LLN0" else "LN",
                     f"{ied}/{ld_inst}/{ln.name}: lnType {ln.ln_type!r} is not defined",
                     "type")
        for ds in ln.datasets:
            for f in ds.fcdas:
                try:
                    self.resolver.types.fcda_type(ied, f)
                except SclError as exc:
                    self.add_error(exc, "type")

    def control_blocks(self, ied: str, ld_inst: str) -> None:
        ln0 = self.index.ldevices[(ied, ld_inst)].ldevice.ln0
        names = {ds.name for ds in ln0.datasets}
        blocks = [("GSEControl", c, self.index.gse_address) for c in ln0.gse_controls] + \
                 [("SampledValueControl", c, self.index.smv_address) for c in ln0.smv_controls]
        for tag, cb, find_address in blocks:
            name = f"{ied}/{ld_inst}/{cb.name}"
            if cb.dat_set is None:
                self.add(WARNING, cb.line, tag, f"{name} names no data set", "missing-dataset")
            elif cb.dat_set not in names:
                self.add(ERROR, cb.line, tag, f"{name}: data set {cb.dat_set!r} does not exist "
                         f"in {ied}/{ld_inst}/LLN0", "missing-dataset")
            if find_address(ied, ld_inst, cb.name) is None:
                kind = "GSE" if tag == "GSEControl" else "SMV"
                self.add(WARNING, cb.line, tag, f"{name} has no {kind} address in "
                         "Communication", "address")
