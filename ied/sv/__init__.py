"""Sampled Values (IEC 61850-9-2): the APDU codec, the merging unit's publisher and the
supervising subscriber; pure, time passed in."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "stream": ("SV_ETHERTYPE", "SvStreamConfig"),
    "pdu": ("SvAsdu", "SvFrame", "decode_frame", "decode_pdu", "encode_frame", "encode_pdu"),
    "publisher": ("QUALITY_GOOD", "SvPublisher"),
    "subscriber": ("SvSubscriber",),
})
