"""Typed model of an SCL file (IEC 61850-6): the parts a GOOSE/SV configuration needs.

Immutable dataclasses with tuples, so two models compare equal exactly when they describe
the same configuration. Addresses are parsed (MAC as 6 bytes, APPID/VLAN as int, times in
seconds). `line` records where an element was read; it takes no part in equality, so a model
loaded, written and loaded again compares equal. Elements the model does not cover
(Substation, ReportControl, Private, vendor namespaces, ...) are dropped by the loader.
"""

from __future__ import annotations

from dataclasses import dataclass, field

LLN0 = "LLN0"
RELAY_TYPE = "relay"  # IED@type of a protection relay, as the generator writes it


def _line() -> int | None:
    return field(default=None, compare=False, repr=False)  # type: ignore[return-value]


# --- Communication -------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class Address:
    """An <Address>: the P entries a GOOSE/SV stream needs, parsed; other P entries as text."""

    mac: bytes | None = None
    appid: int | None = None
    vlan_id: int | None = None
    vlan_priority: int | None = None
    other: tuple[tuple[str, str], ...] = ()  # (type, text) of IP, OSI-*, ... in file order
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class Gse:
    ld_inst: str
    cb_name: str
    address: Address | None = None
    min_time: float | None = None  # seconds
    max_time: float | None = None  # seconds
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class Smv:
    ld_inst: str
    cb_name: str
    address: Address | None = None
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class ConnectedAp:
    ied_name: str
    ap_name: str
    address: Address | None = None
    gses: tuple[Gse, ...] = ()
    smvs: tuple[Smv, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class SubNetwork:
    name: str
    type: str | None = None
    desc: str | None = None
    bit_rate: float | None = None  # Mbit/s
    connected_aps: tuple[ConnectedAp, ...] = ()
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class Communication:
    subnetworks: tuple[SubNetwork, ...] = ()
    desc: str | None = None


# --- IED -----------------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class Fcda:
    fc: str
    ld_inst: str | None = None
    prefix: str = ""
    ln_class: str | None = None
    ln_inst: str | None = None
    do_name: str | None = None
    da_name: str | None = None
    ix: int | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class DataSet:
    name: str
    fcdas: tuple[Fcda, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class GseControl:
    name: str
    app_id: str  # the goID
    dat_set: str | None = None
    conf_rev: int | None = None
    type: str = "GOOSE"
    fixed_offs: bool = False
    security_enable: str = "None"
    desc: str | None = None
    line: int | None = _line()


# SmvOpts attributes in schema order.
SMV_OPTS = ("refreshTime", "sampleSynchronized", "sampleRate", "dataSet", "security",
            "timestamp", "synchSourceId")


@dataclass(frozen=True, slots=True)
class SmvControl:
    name: str
    smv_id: str
    smp_rate: int
    nof_asdu: int
    dat_set: str | None = None
    conf_rev: int | None = None
    smp_mod: str = "SmpPerPeriod"
    multicast: bool = True
    security_enable: str = "None"
    smv_opts: tuple[str, ...] = ()  # names from SMV_OPTS that are true, in schema order
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class SettingControl:
    """The setting-group control block (SGCB) of LLN0."""

    num_of_sgs: int
    act_sg: int = 1
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class Val:
    text: str
    s_group: int | None = None


@dataclass(frozen=True, slots=True)
class Dai:
    name: str
    vals: tuple[Val, ...] = ()
    ix: int | None = None
    val_kind: str | None = None
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class Sdi:
    name: str
    children: tuple[Sdi | Dai, ...] = ()
    ix: int | None = None
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class Doi:
    name: str
    children: tuple[Sdi | Dai, ...] = ()
    ix: int | None = None
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class ExtRef:
    """An <ExtRef>: every attribute of the 2007B4 schema, None when absent."""

    desc: str | None = None
    ied_name: str | None = None
    ld_inst: str | None = None
    prefix: str | None = None
    ln_class: str | None = None
    ln_inst: str | None = None
    do_name: str | None = None
    da_name: str | None = None
    int_addr: str | None = None
    service_type: str | None = None
    src_ld_inst: str | None = None
    src_prefix: str | None = None
    src_ln_class: str | None = None
    src_ln_inst: str | None = None
    src_cb_name: str | None = None
    p_serv_t: str | None = None
    p_ln: str | None = None
    p_do: str | None = None
    p_da: str | None = None
    line: int | None = _line()


# ExtRef field <-> attribute name, in schema order.
EXTREF_ATTRIBUTES: tuple[tuple[str, str], ...] = (
    ("desc", "desc"), ("ied_name", "iedName"), ("ld_inst", "ldInst"), ("prefix", "prefix"),
    ("ln_class", "lnClass"), ("ln_inst", "lnInst"), ("do_name", "doName"),
    ("da_name", "daName"), ("int_addr", "intAddr"), ("service_type", "serviceType"),
    ("src_ld_inst", "srcLDInst"), ("src_prefix", "srcPrefix"), ("src_ln_class", "srcLNClass"),
    ("src_ln_inst", "srcLNInst"), ("src_cb_name", "srcCBName"), ("p_serv_t", "pServT"),
    ("p_ln", "pLN"), ("p_do", "pDO"), ("p_da", "pDA"),
)


@dataclass(frozen=True, slots=True)
class LogicalNode:
    """An LN or the LN0 (ln_class LLN0, inst ""); control blocks occur in LN0 only."""

    ln_class: str
    inst: str
    ln_type: str
    prefix: str = ""
    desc: str | None = None
    datasets: tuple[DataSet, ...] = ()
    dois: tuple[Doi, ...] = ()
    inputs: tuple[ExtRef, ...] = ()
    gse_controls: tuple[GseControl, ...] = ()
    smv_controls: tuple[SmvControl, ...] = ()
    setting_control: SettingControl | None = None
    line: int | None = _line()

    @property
    def name(self) -> str:
        """The LN name as in an object reference: prefix + lnClass + inst, e.g. 'R12TCTR1'."""
        return f"{self.prefix}{self.ln_class}{self.inst}"


@dataclass(frozen=True, slots=True)
class LDevice:
    inst: str
    ln0: LogicalNode
    lns: tuple[LogicalNode, ...] = ()
    ld_name: str | None = None
    desc: str | None = None
    line: int | None = _line()

    @property
    def all_lns(self) -> tuple[LogicalNode, ...]:
        return (self.ln0, *self.lns)


@dataclass(frozen=True, slots=True)
class AccessPoint:
    name: str
    ldevices: tuple[LDevice, ...] = ()  # empty when the access point has no Server
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class Ied:
    name: str
    access_points: tuple[AccessPoint, ...] = ()
    desc: str | None = None
    type: str | None = None
    manufacturer: str | None = None
    config_version: str | None = None
    line: int | None = _line()


# --- DataTypeTemplates ---------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class DoDef:
    """A <DO> of an LNodeType."""

    name: str
    type: str
    desc: str | None = None
    transient: bool = False


@dataclass(frozen=True, slots=True)
class LNodeType:
    id: str
    ln_class: str
    dos: tuple[DoDef, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class SdoDef:
    name: str
    type: str
    count: int | str = 0  # a number, or the name of the attribute that holds it
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class DaDef:
    """A <DA> of a DOType (fc set) or a <BDA> of a DAType (fc None)."""

    name: str
    b_type: str
    fc: str | None = None
    type: str | None = None
    count: int | str = 0  # a number, or the name of the attribute that holds it
    vals: tuple[Val, ...] = ()
    dchg: bool = False
    qchg: bool = False
    dupd: bool = False
    val_kind: str | None = None
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class DoType:
    id: str
    cdc: str
    children: tuple[DaDef | SdoDef, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class DaType:
    id: str
    bdas: tuple[DaDef, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class EnumVal:
    ord: int
    text: str
    desc: str | None = None


@dataclass(frozen=True, slots=True)
class EnumType:
    id: str
    values: tuple[EnumVal, ...] = ()
    desc: str | None = None
    line: int | None = _line()


@dataclass(frozen=True, slots=True)
class DataTypeTemplates:
    lnode_types: tuple[LNodeType, ...] = ()
    do_types: tuple[DoType, ...] = ()
    da_types: tuple[DaType, ...] = ()
    enum_types: tuple[EnumType, ...] = ()


# --- Document ------------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class SclHeader:
    id: str
    version: str | None = None
    revision: str | None = None
    tool_id: str | None = None
    name_structure: str | None = None


@dataclass(frozen=True, slots=True)
class SclDocument:
    header: SclHeader
    version: str | None = None    # SCL@version: None for edition 2003
    revision: str | None = None
    release: str | None = None
    communication: Communication | None = None
    ieds: tuple[Ied, ...] = ()
    templates: DataTypeTemplates | None = None
    source: str | None = field(default=None, compare=False)  # file the model was read from

    @property
    def edition(self) -> str:
        """'2003', '2007B' or '2007B4' style, from the SCL version/revision/release."""
        if self.version is None:
            return "2003"
        return f"{self.version}{self.revision or ''}{self.release or ''}"

    def ied(self, name: str) -> Ied | None:
        return next((ied for ied in self.ieds if ied.name == name), None)


def relay_names(doc: SclDocument) -> list[str]:
    """The document's relay IEDs, in SCD order: one process, container or pod each."""
    return [ied.name for ied in doc.ieds if ied.type == RELAY_TYPE]
