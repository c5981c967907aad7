"""GOOSE (IEC 61850-8-1): the PDU codec, the publisher's retransmission schedule and the
supervising subscriber; pure, time passed in."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "stream": ("GOOSE_ETHERTYPE", "GooseStreamConfig"),
    "pdu": ("GooseFrame", "GoosePdu", "decode_frame", "decode_pdu", "encode_frame", "encode_pdu"),
    "publisher": ("COUNTER_MAX", "GoosePublisher", "next_counter"),
    "subscriber": ("GooseSubscriber",),
})
