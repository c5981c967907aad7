"""Resolution: what one IED publishes and what it subscribes to, as the stream
configurations the GOOSE/SV publisher and subscriber take (`GooseStreamConfig`,
`SvStreamConfig`), plus each subscribed value's place in the remote data set.

Mapping from SCL (documented in docs/scl-json.md):
  gocbRef  <IED><LDinst>/LLN0$GO$<GSEControl name>   datSet  <IED><LDinst>/LLN0$<DataSet>
  goID     GSEControl appID                          svID    SampledValueControl smvID
  dst MAC, APPID, VLAN-ID, VLAN-PRIORITY from the GSE/SMV Address; no VLAN-ID and no
  VLAN-PRIORITY = untagged, VLAN-PRIORITY alone = priority tagged (VLAN 0), priority 4 when
  absent; MinTime/MaxTime in seconds (the contract's defaults when absent); confRev 1 when
  absent; SV smp_rate in samples per second (SmpPerPeriod x nominal frequency);
  security_required when securityEnable is Signature or SignatureAndEncryption.

An ExtRef binds to the control block srcCBName names, or (edition 1 style, no srcCBName) to
the first GOOSE/SV control block of the named IED whose data set carries the value. A
reference to something that does not exist raises SclError; a control block without a data
set or address gives a publication with `stream` None and the reason in `issues`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TypeVar

from ied.goose.stream import GooseStreamConfig
from ied.scl.errors import SclError
from ied.scl.index import SclIndex, ln_key
from ied.scl.model import (
    LLN0,
    Address,
    DataSet,
    ExtRef,
    Gse,
    GseControl,
    Ied,
    SclDocument,
    Smv,
    SmvControl,
)
from ied.scl.roles import (
    DOWNSTREAM_OPPOSITE,
    DOWNSTREAM_SAME,
    OPPOSITE_ADJACENT,
    parse_int_addr,
)
from ied.scl.types import TypeNode, TypeResolver
from ied.sv.stream import SvStreamConfig

_T = TypeVar("_T")

DEFAULT_NOMINAL_FREQUENCY = 50.0  # Hz, for SmpPerPeriod sample rates
DEFAULT_VLAN_PRIORITY = 4


@dataclass(frozen=True, slots=True)
class Member:
    """One entry of a published data set: its place in allData (or the SV ASDU) and type."""

    index: int
    ref: str          # object reference, e.g. "R12PROT/PTOC1.Str.general"
    fc: str
    type: TypeNode


@dataclass(frozen=True, slots=True)
class GoosePublication:
    ied_name: str
    ap_name: str
    ld_inst: str
    control: GseControl
    cb_ref: str                       # gocbRef
    dat_set_ref: str | None
    members: tuple[Member, ...]
    subnetwork: str | None
    gse: Gse | None
    stream: GooseStreamConfig | None  # None when the block cannot be published (see issues)
    issues: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class SvPublication:
    ied_name: str
    ap_name: str
    ld_inst: str
    control: SmvControl
    cb_ref: str                       # <IED><LD>/LLN0$MS$<name> (US when not multicast)
    dat_set_ref: str | None
    members: tuple[Member, ...]
    subnetwork: str | None
    smv: Smv | None
    stream: SvStreamConfig | None
    issues: tuple[str, ...] = ()

    def channel(self, entry: int) -> int:
        """The channel (value + quality pair) a data-set entry belongs to, 0-based."""
        return sum(1 for m in self.members[: entry + 1] if m.type.b_type != "Quality") - 1


Publication = GoosePublication | SvPublication


@dataclass(frozen=True, slots=True)
class ValuePosition:
    """Where a subscribed value sits in the remote data set."""

    entry: int              # index of the data-set member (allData entry / SV member)
    path: tuple[int, ...]   # component indices inside a structured entry; () = the entry
    type: TypeNode


@dataclass(frozen=True, slots=True)
class Subscription:
    ext_ref: ExtRef
    ln_ref: str                          # the subscriber's LN holding the ExtRef: "LD/LN"
    publication: GoosePublication | SvPublication
    positions: tuple[ValuePosition, ...]
    tags: tuple[tuple[str, str], ...] = ()  # parsed intAddr, see ied.scl.roles

    @property
    def service(self) -> str:
        return "GOOSE" if isinstance(self.publication, GoosePublication) else "SMV"

    @property
    def publisher(self) -> str:
        return self.publication.ied_name

    @property
    def stream(self) -> GooseStreamConfig | SvStreamConfig | None:
        return self.publication.stream

    @property
    def role(self) -> str | None:
        return self.tag("role")

    def tag(self, key: str) -> str | None:
        return next((value for k, value in self.tags if k == key), None)


@dataclass(frozen=True, slots=True)
class UnboundInput:
    """An ExtRef that names no GOOSE/SV source: not bound yet, or a Report/Poll input."""

    ext_ref: ExtRef
    ln_ref: str
    reason: str


@dataclass(frozen=True, slots=True)
class IedConfiguration:
    name: str
    goose: tuple[GoosePublication, ...]
    sv: tuple[SvPublication, ...]
    subscriptions: tuple[Subscription, ...]
    unbound: tuple[UnboundInput, ...]

    def goose_streams(self) -> tuple[GooseStreamConfig, ...]:
        """The distinct GOOSE streams the IED subscribes to, in first-use order."""
        return _distinct(s.stream for s in self.subscriptions
                         if isinstance(s.stream, GooseStreamConfig))

    def sv_streams(self) -> tuple[SvStreamConfig, ...]:
        return _distinct(s.stream for s in self.subscriptions
                         if isinstance(s.stream, SvStreamConfig))

    def require_bound(self) -> None:
        """For a daemon that acts on these inputs: every ExtRef that names a GOOSE/SV source
        must be bound. `inspect` lists unbound ones; a relay missing a neighbour would
        protect wrongly, so it refuses to start."""
        for u in self.unbound:
            ext = u.ext_ref
            if ext.ied_name not in (None, "@") and ext.service_type not in ("Report", "Poll"):
                raise SclError(f"{self.name}: an ExtRef cannot be bound: {u.reason}",
                               line=ext.line, element="ExtRef")

    def by_role(self, role: str) -> tuple[Subscription, ...]:
        return tuple(s for s in self.subscriptions if s.role == role)

    def neighbours(self) -> Neighbours:
        """The neighbour relays by role, downstream pairs matched by their `line` tag."""
        opposite = {s.publisher for s in self.by_role(OPPOSITE_ADJACENT)}
        if len(opposite) > 1:
            raise SclError(f"{self.name} has {len(opposite)} opposite adjacent relays: "
                           f"{', '.join(sorted(opposite))}")
        same = _distinct((s.publisher, s.tag("line")) for s in self.by_role(DOWNSTREAM_SAME))
        far = {s.tag("line"): s.publisher for s in self.by_role(DOWNSTREAM_OPPOSITE)}
        if sorted(far, key=str) != sorted((line for _, line in same), key=str):
            raise SclError(f"{self.name}: downstream same/opposite relays do not pair up by "
                           f"line: {[s for s, _ in same]} vs {sorted(far.values())}")
        return Neighbours(next(iter(opposite), None), tuple(s for s, _ in same),
                          tuple(far[line] for _, line in same))


@dataclass(frozen=True, slots=True)
class Neighbours:
    """`downstream_same[i]` and `downstream_opposite[i]` are the two ends of one line."""

    opposite_adjacent: str | None
    downstream_same: tuple[str, ...]
    downstream_opposite: tuple[str, ...]


def _distinct(items: Iterable[_T]) -> tuple[_T, ...]:
    return tuple(dict.fromkeys(items))


def resolve_ied(doc: SclDocument, name: str, *,
                nominal_frequency: float = DEFAULT_NOMINAL_FREQUENCY) -> IedConfiguration:
    """Publications and subscriptions of IED `name`. SclError for dangling references."""
    return Resolver(doc, nominal_frequency=nominal_frequency).ied(name)


def resolve_all(doc: SclDocument, *,
                nominal_frequency: float = DEFAULT_NOMINAL_FREQUENCY
                ) -> tuple[IedConfiguration, ...]:
    resolver = Resolver(doc, nominal_frequency=nominal_frequency)
    return tuple(resolver.ied(ied.name) for ied in doc.ieds)


class Resolver:
    """Resolution over one document, caching control blocks so many ExtRefs stay cheap."""

    def __init__(self, doc: SclDocument, *,
                 nominal_frequency: float = DEFAULT_NOMINAL_FREQUENCY) -> None:
        self.index = SclIndex(doc)
        self.types = TypeResolver(self.index)
        self.nominal_frequency = nominal_frequency
        self._goose: dict[tuple[str, str, str], GoosePublication] = {}
        self._sv: dict[tuple[str, str, str], SvPublication] = {}

    def error(self, message: str, line: int | None, element: str) -> SclError:
        return SclError(message, file=self.index.doc.source, line=line, element=element)

    def ied(self, name: str) -> IedConfiguration:
        ied = self.index.ieds.get(name)
        if ied is None:
            names = [i.name for i in self.index.doc.ieds]
            known = ", ".join(names[:8]) + (", ..." if len(names) > 8 else "") or "none"
            raise SclError(f"no IED {name!r} in this file (IEDs: {known})",
                           file=self.index.doc.source)
        goose, sv = self.publications(ied)
        subs: list[Subscription] = []
        unbound: list[UnboundInput] = []
        for ap in ied.access_points:
            for ld in ap.ldevices:
                for ln in ld.all_lns:
                    ln_ref = f"{ld.inst}/{ln.name}"
                    for ext in ln.inputs:
                        try:
                            bound = self.bind(ext, ln_ref)
                        except SclError as exc:  # one dangling input does not refuse the file
                            bound = UnboundInput(ext, ln_ref, exc.message)
                        if isinstance(bound, Subscription):
                            subs.append(bound)
                        else:
                            unbound.append(bound)
        return IedConfiguration(name, goose, sv, tuple(subs), tuple(unbound))

    # --- publications ----------------------------------------------------------------------

    def publications(self, ied: Ied) -> tuple[tuple[GoosePublication, ...],
                                              tuple[SvPublication, ...]]:
        goose = tuple(self.goose(ied.name, ld.inst, gcb.name)
                      for ap in ied.access_points for ld in ap.ldevices
                      for gcb in ld.ln0.gse_controls)
        sv = tuple(self.sv(ied.name, ld.inst, svcb.name)
                   for ap in ied.access_points for ld in ap.ldevices
                   for svcb in ld.ln0.smv_controls)
        return goose, sv

    def members(self, ied: str, ld_inst: str,
                ds: DataSet) -> tuple[tuple[Member, ...], tuple[str, ...]]:
        """The data set's members, and an issue per FCDA whose type cannot be resolved (it
        keeps its place with type "unknown": one bad FCDA does not refuse the file)."""
        out, issues = [], []
        for i, f in enumerate(ds.fcdas):
            try:
                node = self.types.fcda_type(ied, f)
            except SclError as exc:
                issues.append(f"member {i} (line {f.line}): {exc.message}")
                node = TypeNode(f.da_name or f.do_name or "?", "", "unknown")
            data = ".".join(p for p in (f.do_name, f.da_name) if p)
            ln = "LLN0" if f.ln_class == LLN0 else f"{f.prefix}{f.ln_class}{f.ln_inst or ''}"
            out.append(Member(i, f"{ied}{f.ld_inst or ld_inst}/{ln}{'.' + data if data else ''}",
                              f.fc, node))
        return tuple(out), tuple(issues)

    def _dataset(self, ied: str, ld_inst: str, name: str, dat_set: str | None, line: int | None,
                 element: str) -> tuple[str | None, tuple[Member, ...], tuple[str, ...]]:
        if dat_set is None:
            return None, (), ()
        ref = f"{ied}{ld_inst}/LLN0${dat_set}"
        ds = self.index.ln0_dataset(ied, ld_inst, dat_set)
        if ds is None:
            return ref, (), (f"{element} {name!r} (line {line}) names data set {dat_set!r}, "
                             f"which {ied}/{ld_inst}/LLN0 does not have",)
        return (ref, *self.members(ied, ld_inst, ds))

    def goose(self, ied: str, ld_inst: str, cb_name: str) -> GoosePublication:
        key = (ied, ld_inst, cb_name)
        if key in self._goose:
            return self._goose[key]
        gcb = self.index.gse_controls[key]
        ap = self.index.ldevices[(ied, ld_inst)].access_point.name
        ds_ref, members, member_issues = self._dataset(ied, ld_inst, gcb.name, gcb.dat_set,
                                                       gcb.line, "GSEControl")
        found = self.index.gse_address(ied, ld_inst, cb_name)
        subnetwork, gse = found if found is not None else (None, None)
        cb_ref = f"{ied}{ld_inst}/LLN0$GO${cb_name}"
        issues = _address_issues("GSE", gse, ds_ref) + member_issues
        stream = None
        if not issues and gse is not None and gse.address is not None and ds_ref is not None:
            a = gse.address
            timing = {k: v for k, v in (("min_time", gse.min_time), ("max_time", gse.max_time))
                      if v is not None}
            stream = GooseStreamConfig(
                dst_mac=a.mac, appid=a.appid, gocb_ref=cb_ref, dat_set=ds_ref,  # type: ignore[arg-type]
                conf_rev=1 if gcb.conf_rev is None else gcb.conf_rev, go_id=gcb.app_id,
                vlan_id=_vlan_id(a), vlan_priority=_vlan_priority(a),
                num_entries=len(members),
                member_types=tuple(m.type.data_type for m in members),
                security_required=_secured(gcb.security_enable), **timing)
        pub = GoosePublication(ied, ap, ld_inst, gcb, cb_ref, ds_ref, members, subnetwork, gse,
                               stream, issues)
        self._goose[key] = pub
        return pub

    def sv(self, ied: str, ld_inst: str, cb_name: str) -> SvPublication:
        key = (ied, ld_inst, cb_name)
        if key in self._sv:
            return self._sv[key]
        svcb = self.index.smv_controls[key]
        ap = self.index.ldevices[(ied, ld_inst)].access_point.name
        ds_ref, members, member_issues = self._dataset(ied, ld_inst, svcb.name, svcb.dat_set,
                                                       svcb.line, "SampledValueControl")
        found = self.index.smv_address(ied, ld_inst, cb_name)
        subnetwork, smv = found if found is not None else (None, None)
        cb_ref = f"{ied}{ld_inst}/LLN0${'MS' if svcb.multicast else 'US'}${cb_name}"
        issues = [*_address_issues("SMV", smv, ds_ref), *member_issues]
        rate = _samples_per_second(svcb, self.nominal_frequency)
        if rate is None:
            issues.append(f"smpRate {svcb.smp_rate} with smpMod {svcb.smp_mod!r} is not a "
                          "sample rate")
        stream = None
        if not issues and smv is not None and smv.address is not None:
            a = smv.address
            stream = SvStreamConfig(
                dst_mac=a.mac, appid=a.appid, sv_id=svcb.smv_id, dat_set=ds_ref,  # type: ignore[arg-type]
                conf_rev=1 if svcb.conf_rev is None else svcb.conf_rev,
                smp_rate=rate,  # type: ignore[arg-type]
                vlan_id=_vlan_id(a), vlan_priority=_vlan_priority(a), no_asdu=svcb.nof_asdu,
                num_channels=sum(1 for m in members if m.type.b_type != "Quality"),
                security_required=_secured(svcb.security_enable))
        pub = SvPublication(ied, ap, ld_inst, svcb, cb_ref, ds_ref, members, subnetwork, smv,
                            stream, tuple(issues))
        self._sv[key] = pub
        return pub

    # --- subscriptions ---------------------------------------------------------------------

    def bind(self, ext: ExtRef, ln_ref: str) -> Subscription | UnboundInput:
        """Bind one ExtRef to its control block and data-set positions."""
        if ext.ied_name is None:
            return UnboundInput(ext, ln_ref, "no iedName: not bound to a source yet")
        if ext.ied_name == "@":
            return UnboundInput(ext, ln_ref, "iedName '@' (own IED): not a GOOSE/SV input")
        names = ext.ied_name, ext.ld_inst, ext.ln_class, ext.do_name
        if any(n is None for n in names):
            return UnboundInput(ext, ln_ref, "names an IED but lacks ldInst, lnClass or doName")
        ied, ld_inst, ln_class = ext.ied_name, ext.ld_inst, ext.ln_class
        if ied not in self.index.ieds:  # an SED or a partial SCD: the source is elsewhere
            return UnboundInput(ext, ln_ref, f"IED {ied!r} is not in this file")
        key = ln_key(ied, ld_inst, ext.prefix, ln_class, ext.ln_inst)  # type: ignore[arg-type]
        if key not in self.index.lns:
            return UnboundInput(ext, ln_ref,
                                f"{ied}{ld_inst}/{key.ln_name()} does not exist in this file")
        if ext.service_type in ("Report", "Poll"):
            return UnboundInput(ext, ln_ref, f"{ext.service_type} input: not GOOSE or SV")
        for publication in self._candidates(ext):
            positions = self._positions(publication, ext)
            if positions:
                return Subscription(ext, ln_ref, publication, positions,
                                    parse_int_addr(ext.int_addr))
            if ext.src_cb_name is not None and publication.issues:
                raise self.error(f"source {ied}/{ext.src_cb_name} does not resolve: "
                                 f"{'; '.join(publication.issues)}", ext.line, "ExtRef")
            if ext.src_cb_name is not None:
                data = ".".join(p for p in (ext.do_name, ext.da_name) if p)
                raise self.error(
                    f"ExtRef value {ied}{ld_inst}/{key.ln_name()}.{data} is not in data set "
                    f"{publication.dat_set_ref} of {publication.cb_ref}", ext.line, "ExtRef")
        if ext.service_type in ("GOOSE", "SMV"):
            raise self.error(f"ExtRef ({ext.service_type}) value is in no {ext.service_type} "
                             f"data set of {ied}", ext.line, "ExtRef")
        return UnboundInput(ext, ln_ref, f"not in any GOOSE or SV data set of {ied} "
                                         "(a Report or Poll input)")

    def _candidates(self, ext: ExtRef) -> list[Publication]:
        ied = ext.ied_name or ""
        if ext.src_cb_name is None:
            out: list[Publication] = []
            if ext.service_type in (None, "GOOSE"):
                out += [self.goose(*k) for k in self.index.gse_controls if k[0] == ied]
            if ext.service_type in (None, "SMV"):
                out += [self.sv(*k) for k in self.index.smv_controls if k[0] == ied]
            return out
        if ext.src_ln_class not in (None, LLN0):
            raise self.error(f"ExtRef srcLNClass {ext.src_ln_class!r}: control blocks are in "
                             "LLN0", ext.line, "ExtRef")
        key = (ied, ext.src_ld_inst or ext.ld_inst or "", ext.src_cb_name)
        kinds = {"GOOSE": key in self.index.gse_controls, "SMV": key in self.index.smv_controls}
        wanted = [k for k, present in kinds.items()
                  if present and ext.service_type in (None, k)]
        if not wanted:
            service = f"{ext.service_type} " if ext.service_type else ""
            raise self.error(f"ExtRef srcCBName: {ied}{key[1]}/LLN0 has no {service}control "
                             f"block {ext.src_cb_name!r}", ext.line, "ExtRef")
        return [self.goose(*key) if wanted[0] == "GOOSE" else self.sv(*key)]

    def _positions(self, pub: Publication, ext: ExtRef) -> tuple[ValuePosition, ...]:
        want = [*(ext.do_name or "").split("."), *(ext.da_name.split(".") if ext.da_name else [])]
        target = ln_key(pub.ied_name, ext.ld_inst or "", ext.prefix, ext.ln_class or "",
                        ext.ln_inst)
        ds = self.index.ln0_dataset(pub.ied_name, pub.ld_inst, pub.control.dat_set or "")
        out: list[ValuePosition] = []
        for member, f in zip(pub.members, ds.fcdas if ds else (), strict=True):
            if ln_key(pub.ied_name, f.ld_inst or pub.ld_inst, f.prefix, f.ln_class or "",
                      f.ln_inst) != target:
                continue
            have = [*(f.do_name.split(".") if f.do_name else []),
                    *(f.da_name.split(".") if f.da_name else [])]
            if have == want[: len(have)]:
                found = member.type.child_path(want[len(have):])
                if found is not None:
                    out.append(ValuePosition(member.index, found[0], found[1]))
                    break
            elif want == have[: len(want)]:
                out.append(ValuePosition(member.index, (), member.type))
        return tuple(out)


def _address_issues(kind: str, cb: Gse | Smv | None, ds_ref: str | None) -> tuple[str, ...]:
    issues = []
    if ds_ref is None:
        issues.append("control block names no data set")
    if cb is None:
        issues.append(f"no {kind} entry in Communication")
    elif cb.address is None:
        issues.append(f"{kind} has no Address")
    else:
        issues += [f"{kind} Address has no {name}"
                   for name, value in (("MAC-Address", cb.address.mac),
                                       ("APPID", cb.address.appid)) if value is None]
    return tuple(issues)


def _secured(security_enable: str) -> bool:
    """IEC 61850-6 securityEnable: Signature or SignatureAndEncryption both require a tag
    (ied.security signs only; nothing is encrypted)."""
    return security_enable != "None"


def _vlan_id(a: Address) -> int | None:
    if a.vlan_id is None:
        return None if a.vlan_priority is None else 0
    return a.vlan_id


def _vlan_priority(a: Address) -> int:
    return DEFAULT_VLAN_PRIORITY if a.vlan_priority is None else a.vlan_priority


def _samples_per_second(svcb: SmvControl, nominal_frequency: float) -> int | None:
    if svcb.smp_mod == "SmpPerSec":
        return svcb.smp_rate
    if svcb.smp_mod == "SmpPerPeriod":
        return round(svcb.smp_rate * nominal_frequency)
    if svcb.smp_mod == "SecPerSmp" and svcb.smp_rate > 0:
        return round(1 / svcb.smp_rate) or None
    return None
