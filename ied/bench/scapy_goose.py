"""A scapy dissector for GOOSE, the reference the codec bench measures "scapy's dissection"
with: scapy ships no GOOSE layer. The APDU is an ASN1_Packet, so scapy's own BER engine
does the decoding, as a scapy user would write it. Importing this module binds the layer to
Ether (EtherType 0x88B8). Data covers the primitive MMS types (no array or structure): the
bench frame and the fuzz seeds need no more.
"""

from __future__ import annotations

from typing import Any, ClassVar

from scapy.asn1.asn1 import ASN1_Codecs
from scapy.asn1fields import (
    ASN1F_BIT_STRING,
    ASN1F_BOOLEAN,
    ASN1F_CHOICE,
    ASN1F_INTEGER,
    ASN1F_SEQUENCE,
    ASN1F_SEQUENCE_OF,
    ASN1F_STRING,
    ASN1F_optional,
)
from scapy.asn1packet import ASN1_Packet
from scapy.fields import ShortField, XShortField
from scapy.layers.l2 import Ether
from scapy.packet import Packet, bind_layers

from ied.goose.stream import GOOSE_ETHERTYPE


def _alternative(name: str, field: type[Any], tag: int) -> type[ASN1_Packet]:
    """One Data CHOICE alternative: a packet of one implicitly tagged field."""
    return type(name, (ASN1_Packet,), {"ASN1_codec": ASN1_Codecs.BER,
                                       "ASN1_root": field("value", None, implicit_tag=tag)})


class GooseData(ASN1_Packet):
    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_CHOICE(
        "value", None,
        _alternative("DataBoolean", ASN1F_BOOLEAN, 0x83),
        _alternative("DataBitString", ASN1F_BIT_STRING, 0x84),
        _alternative("DataInteger", ASN1F_INTEGER, 0x85),
        _alternative("DataUnsigned", ASN1F_INTEGER, 0x86),
        _alternative("DataFloat", ASN1F_STRING, 0x87),
        _alternative("DataOctetString", ASN1F_STRING, 0x89),
        _alternative("DataVisibleString", ASN1F_STRING, 0x8A),
        _alternative("DataUtcTime", ASN1F_STRING, 0x91),
    )


class GoosePdu(ASN1_Packet):
    ASN1_codec = ASN1_Codecs.BER
    ASN1_root = ASN1F_SEQUENCE(
        ASN1F_STRING("gocbRef", "", implicit_tag=0x80),
        ASN1F_INTEGER("timeAllowedtoLive", 0, implicit_tag=0x81),
        ASN1F_STRING("datSet", "", implicit_tag=0x82),
        ASN1F_optional(ASN1F_STRING("goID", None, implicit_tag=0x83)),
        ASN1F_STRING("t", b"", implicit_tag=0x84),
        ASN1F_INTEGER("stNum", 0, implicit_tag=0x85),
        ASN1F_INTEGER("sqNum", 0, implicit_tag=0x86),
        ASN1F_BOOLEAN("simulation", False, implicit_tag=0x87),
        ASN1F_INTEGER("confRev", 0, implicit_tag=0x88),
        ASN1F_BOOLEAN("ndsCom", False, implicit_tag=0x89),
        ASN1F_INTEGER("numDatSetEntries", 0, implicit_tag=0x8A),
        ASN1F_SEQUENCE_OF("allData", [], GooseData, implicit_tag=0xAB),
        implicit_tag=0x61,
    )


class Goose(Packet):
    """The header after the EtherType: APPID, Length, Reserved1, Reserved2; then the APDU."""

    name = "GOOSE"
    fields_desc: ClassVar[list[Any]] = [XShortField("appid", 0), ShortField("length", 8),
                                        XShortField("reserved1", 0),
                                        XShortField("reserved2", 0)]

    def guess_payload_class(self, payload: bytes) -> type[Packet]:
        return GoosePdu


bind_layers(Ether, Goose, type=GOOSE_ETHERTYPE)
