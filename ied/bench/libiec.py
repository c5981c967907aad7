"""libiec61850's own GOOSE parse entry, GooseReceiver_handleMessage, called through ctypes.

The SWIG binding of pyiec61850-ng cannot pass a Python buffer as `uint8_t *`, so the C
library it loads is called directly. This gives the C parse time (the floor for any GOOSE
decoder on this machine, plus one ctypes call) and a way to see what libiec61850 reads from
frames with their 802.1Q tag in place: its live receiver never sees a tag, because the Linux
kernel strips it before a packet socket and libiec61850 does not read PACKET_AUXDATA.

libiec61850 records the VLAN fields only for an *observer* subscriber, and it reads them
wrongly: priority = first TCI octet & 0x07 (the top VID bits, not the PCP) and
VID = TCI & 0x07FF (bit 11 lost). `libiec_vlan_reading` states that arithmetic.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from functools import cache
from typing import Any

from ied.errors import LinkFailure


class LibiecUnavailable(LinkFailure, RuntimeError):
    """pyiec61850-ng (and so libiec61850) is not installed or its library cannot be loaded:
    a tool the host lacks (exit 3), as for the container engine."""


@cache
def _library() -> ctypes.CDLL:
    try:
        import pyiec61850.pyiec61850  # noqa: F401 - loads libiec61850 into this process
    except ImportError as exc:
        raise LibiecUnavailable(f"pyiec61850-ng is not importable: {exc}") from None
    with open("/proc/self/maps") as maps:
        paths = {line.split()[-1] for line in maps if "libiec61850" in line}
    if not paths:
        raise LibiecUnavailable("pyiec61850 imported but no libiec61850 library is mapped")
    lib = ctypes.CDLL(sorted(paths)[0])
    vp = ctypes.c_void_p
    signatures: dict[str, tuple[list[Any], Any]] = {
        "GooseReceiver_create": ([], vp),
        "GooseReceiver_destroy": ([vp], None),
        "GooseReceiver_addSubscriber": ([vp, vp], None),
        "GooseReceiver_handleMessage": ([vp, ctypes.c_char_p, ctypes.c_int], None),
        "GooseSubscriber_create": ([ctypes.c_char_p, vp], vp),
        "GooseSubscriber_setAppId": ([vp, ctypes.c_uint16], None),
        "GooseSubscriber_setObserver": ([vp], None),
        "GooseSubscriber_getStNum": ([vp], ctypes.c_uint32),
        "GooseSubscriber_getSqNum": ([vp], ctypes.c_uint32),
        "GooseSubscriber_getAppId": ([vp], ctypes.c_int32),
        "GooseSubscriber_isValid": ([vp], ctypes.c_bool),
        "GooseSubscriber_getParseError": ([vp], ctypes.c_int),
        "GooseSubscriber_isVlanSet": ([vp], ctypes.c_bool),
        "GooseSubscriber_getVlanId": ([vp], ctypes.c_uint16),
        "GooseSubscriber_getVlanPrio": ([vp], ctypes.c_uint8),
    }
    for name, (argtypes, restype) in signatures.items():
        func = getattr(lib, name)
        func.argtypes = argtypes
        func.restype = restype
    return lib


@dataclass(frozen=True)
class LibiecView:
    """What libiec61850's subscriber holds after the last message it accepted."""

    st_num: int
    sq_num: int
    appid: int
    valid: bool
    parse_error: int
    vlan_set: bool
    vlan_id: int
    vlan_priority: int


def libiec_vlan_reading(tci: int) -> tuple[int, int]:
    """(VID, priority) as libiec61850 reads a TCI: its known bit-mask bug, stated exactly."""
    first = tci >> 8
    return ((first & 0x07) << 8) | (tci & 0xFF), first & 0x07


class LibiecParser:
    """One GooseReceiver with one subscriber, fed frames by hand (no socket, no thread).

    gocb_ref None makes the subscriber an observer: it takes every GOOSE frame and records
    its VLAN fields; with a gocbRef (and optional APPID) it filters like a real subscriber.
    """

    def __init__(self, gocb_ref: str | None = None, appid: int | None = None) -> None:
        lib = _library()
        self._lib = lib
        self._receiver = lib.GooseReceiver_create()
        self._subscriber = lib.GooseSubscriber_create((gocb_ref or "observer").encode(), None)
        if not self._receiver or not self._subscriber:
            raise LibiecUnavailable("libiec61850 could not create a receiver or subscriber")
        if gocb_ref is None:
            lib.GooseSubscriber_setObserver(self._subscriber)
        if appid is not None:
            lib.GooseSubscriber_setAppId(self._subscriber, appid)
        lib.GooseReceiver_addSubscriber(self._receiver, self._subscriber)  # receiver owns it
        self.handle_message = lib.GooseReceiver_handleMessage

    @property
    def receiver(self) -> int:
        """The C receiver pointer, for timing handle_message(receiver, frame, len) directly."""
        return int(self._receiver)

    def parse(self, frame: bytes) -> None:
        self.handle_message(self._receiver, frame, len(frame))

    def view(self) -> LibiecView:
        lib, sub = self._lib, self._subscriber
        return LibiecView(
            st_num=lib.GooseSubscriber_getStNum(sub),
            sq_num=lib.GooseSubscriber_getSqNum(sub),
            appid=lib.GooseSubscriber_getAppId(sub),
            valid=lib.GooseSubscriber_isValid(sub),
            parse_error=lib.GooseSubscriber_getParseError(sub),
            vlan_set=lib.GooseSubscriber_isVlanSet(sub),
            vlan_id=lib.GooseSubscriber_getVlanId(sub),
            vlan_priority=lib.GooseSubscriber_getVlanPrio(sub),
        )

    def close(self) -> None:
        if self._receiver:
            self._lib.GooseReceiver_destroy(self._receiver)  # frees the subscriber too
            self._receiver = self._subscriber = None

    def __enter__(self) -> LibiecParser:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
