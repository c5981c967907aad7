"""GOOSE and Sampled Values layers for scapy, which ships none.

For people who work in scapy (dissecting captures, crafting frames by hand) and for fuzz
tests that want structure-aware random PDUs (`scapy.packet.fuzz(GOOSEPDU())`). The PDUs are
written with scapy's own ASN.1 machinery, independent of ied.goose.pdu, so the two decoders
can check each other. This is far too slow for the hot path (docs/bench.md) and nothing
in the daemon imports it.

    Ether(dst=..., type=0x88B8) / GOOSE(appid=1) / GOOSEPDU(gocbRef=b"LD/LLN0$GO$gcb", ...)

Fields keep the wire form of the ASN.1: strings are bytes, `t` and the SV fixed-size fields
(smpCnt, confRev, ...) are their octets, a Data value is an MMSData holding one alternative.
`to_scapy` and `from_scapy` convert between MMSData and ied.data.Data.
"""

from __future__ import annotations

import random
import struct
from typing import Any, ClassVar

import scapy.asn1.mib  # noqa: F401 - sets up conf.mib, which ASN1F_OID needs
from scapy.asn1.asn1 import ASN1_Codecs
from scapy.asn1fields import (
    ASN1F_BIT_STRING,
    ASN1F_BOOLEAN,
    ASN1F_CHOICE,
    ASN1F_INTEGER,
    ASN1F_OID,
    ASN1F_PACKET,
    ASN1F_SEQUENCE,
    ASN1F_SEQUENCE_OF,
    ASN1F_STRING,
    ASN1F_optional,
)
from scapy.asn1packet import ASN1_Packet
from scapy.fields import BitField, ShortField, XBitField, XShortField
from scapy.layers.l2 import CookedLinux, Dot1Q, Ether
from scapy.packet import Packet, bind_layers, fuzz
from scapy.volatile import RandNum, RandString

from ied.data import BitString, Data, UtcTime, decode_data_sequence, encode_data

GOOSE_ETHERTYPE = 0x88B8
SV_ETHERTYPE = 0x88BA


class _Header(Packet):
    """APPID, Length (8 + APDU, filled in when None), Reserved1 with its S-bit, Reserved2.
    Bytes after Length are an Ethernet trailer: scapy shows them as Padding."""

    fields_desc: ClassVar[list[Any]] = [
        XShortField("appid", 0),
        ShortField("length", None),
        BitField("simulation", 0, 1),
        XBitField("reserved1", 0, 15),
        XShortField("reserved2", 0),
    ]

    def post_build(self, pkt: bytes, pay: bytes) -> bytes:
        if self.length is None:
            pkt = pkt[:2] + struct.pack(">H", len(pkt) + len(pay)) + pkt[4:]
        return pkt + pay

    def extract_padding(self, s: bytes) -> tuple[bytes, bytes]:
        apdu = max(0, (self.length or 0) - 8)
        return s[:apdu], s[apdu:]


class GOOSE(_Header):
    name = "GOOSE"


class SV(_Header):
    name = "IEC 61850-9-2 Sampled Values"


# --- MMS Data -----------------------------------------------------------------------------

def _alternative(name: str, field: Any) -> type[ASN1_Packet]:
    """One alternative of the Data CHOICE as its own packet class, as scapy's CHOICE wants."""
    return type(name, (ASN1_Packet,), {"ASN1_codec": ASN1_Codecs.BER, "ASN1_root": field})


def _data(*args: Any, **kwargs: Any) -> ASN1_Packet:
    return MMSData(*args, **kwargs)  # late: MMSData is defined below and nests itself


class _Members(ASN1F_SEQUENCE_OF):
    """Members of an array or structure, or allData. Their random value is drawn by
    random_members(): scapy's own would expand the recursive CHOICE for ever."""

    def randval(self) -> list[ASN1_Packet]:
        return random_members()


class _Bits(ASN1F_BIT_STRING):
    """A BIT STRING whose random value is bits (scapy's is random text, which it then cannot
    encode)."""

    def __init__(self) -> None:
        super().__init__("value", "", default_readable=False)

    def randval(self) -> RandString:
        return RandString(RandNum(0, 40), "01")


_SCALARS = {  # Data type -> (tag, scapy field); strings and times stay raw octets
    "boolean": (0x83, ASN1F_BOOLEAN("value", False)),
    "bit-string": (0x84, _Bits()),
    "integer": (0x85, ASN1F_INTEGER("value", 0)),
    "unsigned": (0x86, ASN1F_INTEGER("value", 0)),
    "floating-point": (0x87, ASN1F_STRING("value", b"\x08\x00\x00\x00\x00")),
    "real": (0x88, ASN1F_STRING("value", b"")),
    "octet-string": (0x89, ASN1F_STRING("value", b"")),
    "visible-string": (0x8A, ASN1F_STRING("value", b"")),
    "generalized-time": (0x8B, ASN1F_STRING("value", b"")),
    "binary-time": (0x8C, ASN1F_STRING("value", b"\x00" * 4)),
    "bcd": (0x8D, ASN1F_INTEGER("value", 0)),
    "booleanArray": (0x8E, _Bits()),
    "objId": (0x8F, ASN1F_OID("value", "1.0")),
    "mMSString": (0x90, ASN1F_STRING("value", b"")),
    "utc-time": (0x91, ASN1F_STRING("value", b"\x00" * 8)),
}
ALTERNATIVES: dict[str, type[ASN1_Packet]] = {
    "array": _alternative("MMSArray", _Members("value", [], _data)),
    "structure": _alternative("MMSStructure", _Members("value", [], _data)),
    **{kind: _alternative("MMS" + "".join(w[0].upper() + w[1:] for w in kind.split("-")), field)
       for kind, (_, field) in _SCALARS.items()},
}
_TAGS = {"array": 0xA1, "structure": 0xA2, **{k: tag for k, (tag, _) in _SCALARS.items()}}


class MMSData(ASN1_Packet):
    """The Data CHOICE: `value` is one alternative, e.g. MMSData(value=MMSBoolean(value=True))."""

    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_CHOICE("value", None, *(
        ASN1F_PACKET(kind.replace("-", "_"), None, cls, implicit_tag=_TAGS[kind])
        for kind, cls in ALTERNATIVES.items()))


def random_members(depth: int = 0, max_depth: int = 2) -> list[ASN1_Packet]:
    """Zero to five random Data values, nested arrays and structures up to `max_depth`, each
    alternative fuzzed by scapy (fuzz() leaves list fields such as allData alone)."""
    members = []
    for _ in range(random.randint(0, 5)):
        if depth < max_depth and random.random() < 0.2:
            kind = random.choice(("array", "structure"))
            value = ALTERNATIVES[kind](value=random_members(depth + 1, max_depth))
        else:
            value = fuzz(ALTERNATIVES[random.choice(list(_SCALARS))]())
        members.append(MMSData(value=value))
    return members


def to_scapy(item: Data) -> MMSData:
    """An ied Data value as MMSData."""
    kind, value = item
    v: Any = value
    if kind in ("array", "structure"):
        v = [to_scapy(member) for member in value]  # type: ignore[union-attr]
    elif kind in ("bit-string", "booleanArray"):
        v = value.bits  # type: ignore[union-attr]
    elif kind == "float32":
        kind, v = "floating-point", b"\x08" + struct.pack(">f", value)
    elif kind == "float64":
        kind, v = "floating-point", b"\x0b" + struct.pack(">d", value)
    elif kind == "real":
        v = encode_data(item)[2:]  # the REAL content rules live in ied.data, once
    elif kind in ("visible-string", "generalized-time"):
        v = value.encode("ascii")  # type: ignore[union-attr]
    elif kind == "mMSString":
        v = value.encode("utf-8")  # type: ignore[union-attr]
    elif kind == "utc-time":
        v = value.to_bytes()  # type: ignore[union-attr]
    elif kind == "objId":
        v = ".".join(map(str, value))  # type: ignore[call-overload]
    return MMSData(value=ALTERNATIVES[kind](value=v))


def from_scapy(data: MMSData) -> Data:
    """MMSData (built or dissected by scapy) as an ied Data value."""
    alternative = data.value
    kind = next(k for k, cls in ALTERNATIVES.items() if isinstance(alternative, cls))
    raw = alternative.value
    v: Any = getattr(raw, "val", raw)
    if kind in ("array", "structure"):
        return Data(kind, tuple(from_scapy(member) for member in raw))
    if kind in ("bit-string", "booleanArray"):
        return Data(kind, BitString(v))
    if kind == "boolean":
        return Data(kind, bool(v))
    if kind == "floating-point":  # exponent width 8: float32, else float64
        if v[0] == 8:
            return Data("float32", struct.unpack(">f", v[1:])[0])
        return Data("float64", struct.unpack(">d", v[1:])[0])
    if kind == "real":
        return decode_data_sequence(bytes((0x88, len(v))) + v, 0, len(v) + 2)[0]
    if kind in ("visible-string", "generalized-time"):
        return Data(kind, v.decode("ascii"))
    if kind == "mMSString":
        return Data(kind, v.decode("utf-8"))
    if kind == "utc-time":
        return Data(kind, UtcTime.from_bytes(v))
    if kind == "objId":
        # scapy splits the first subidentifier X as (X // 40, X % 40) even where X >= 80,
        # which X.690 8.19.4 reads as (2, X - 80): 2.40 comes back as 3.0
        first, second, *rest = (int(arc) for arc in v.split("."))
        if first > 2:
            first, second = 2, first * 40 + second - 80
        return Data(kind, (first, second, *rest))
    return Data(kind, v)


# --- PDUs ---------------------------------------------------------------------------------

class GOOSEPDU(ASN1_Packet):
    """IECGoosePdu, [APPLICATION 1] IMPLICIT SEQUENCE (IEC 61850-8-1)."""

    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_SEQUENCE(
        ASN1F_STRING("gocbRef", b"", implicit_tag=0x80),
        ASN1F_INTEGER("timeAllowedtoLive", 0, implicit_tag=0x81),
        ASN1F_STRING("datSet", b"", implicit_tag=0x82),
        ASN1F_optional(ASN1F_STRING("goID", None, implicit_tag=0x83)),
        ASN1F_STRING("t", b"\x00" * 8, implicit_tag=0x84),
        ASN1F_INTEGER("stNum", 1, implicit_tag=0x85),
        ASN1F_INTEGER("sqNum", 0, implicit_tag=0x86),
        ASN1F_optional(ASN1F_BOOLEAN("simulation", False, implicit_tag=0x87)),
        ASN1F_INTEGER("confRev", 1, implicit_tag=0x88),
        ASN1F_optional(ASN1F_BOOLEAN("ndsCom", False, implicit_tag=0x89)),
        ASN1F_INTEGER("numDatSetEntries", 0, implicit_tag=0x8A),
        _Members("allData", [], _data, implicit_tag=0xAB),
        ASN1F_optional(ASN1F_STRING("security", None, implicit_tag=0x8C)),
        implicit_tag=0x61,
    )


class SVASDU(ASN1_Packet):
    """One ASDU of a savPdu (IEC 61850-9-2; gmIdentity from IEC 61869-9)."""

    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_SEQUENCE(
        ASN1F_STRING("svID", b"", implicit_tag=0x80),
        ASN1F_optional(ASN1F_STRING("datSet", None, implicit_tag=0x81)),
        ASN1F_STRING("smpCnt", b"\x00\x00", implicit_tag=0x82),
        ASN1F_STRING("confRev", b"\x00\x00\x00\x01", implicit_tag=0x83),
        ASN1F_optional(ASN1F_STRING("refrTm", None, implicit_tag=0x84)),
        ASN1F_STRING("smpSynch", b"\x00", implicit_tag=0x85),
        ASN1F_optional(ASN1F_STRING("smpRate", None, implicit_tag=0x86)),
        ASN1F_STRING("sample", b"", implicit_tag=0x87),
        ASN1F_optional(ASN1F_STRING("smpMod", None, implicit_tag=0x88)),
        ASN1F_optional(ASN1F_STRING("gmIdentity", None, implicit_tag=0x89)),
    )


class SavPDU(ASN1_Packet):
    """savPdu, [APPLICATION 0] IMPLICIT SEQUENCE."""

    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_SEQUENCE(
        ASN1F_INTEGER("noASDU", 1, implicit_tag=0x80),
        ASN1F_optional(ASN1F_STRING("security", None, implicit_tag=0x81)),
        ASN1F_SEQUENCE_OF("seqASDU", [], SVASDU, implicit_tag=0xA2),
        implicit_tag=0x60,
    )


for _lower in (Ether, Dot1Q):
    bind_layers(_lower, GOOSE, type=GOOSE_ETHERTYPE)
    bind_layers(_lower, SV, type=SV_ETHERTYPE)
bind_layers(CookedLinux, GOOSE, proto=GOOSE_ETHERTYPE)
bind_layers(CookedLinux, SV, proto=SV_ETHERTYPE)
bind_layers(GOOSE, GOOSEPDU)
bind_layers(SV, SavPDU)
