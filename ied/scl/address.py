"""Text forms of SCL address fields, as IEC 61850-6 writes them, both ways.

MAC-Address "01-0C-CD-01-00-01" (either case), APPID four and VLAN-ID three hexadecimal
digits, VLAN-PRIORITY one decimal digit, MinTime/MaxTime decimal milliseconds (unit "s",
multiplier "m" by default). Parsers raise ValueError with the offending text; the loader
adds file and line. Range checks are the validator's business, not the parser's.
"""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation

from ied.ethernet import parse_mac as _mac_octets

_MAC = re.compile(r"[0-9A-Fa-f]{2}(-[0-9A-Fa-f]{2}){5}")
_HEX = re.compile(r"[0-9A-Fa-f]+")
_DEC = re.compile(r"[0-9]+")

# IEC 61850-6 unit multipliers (tUnitMultiplierEnum) that make sense for a duration.
_MULTIPLIERS = {"": 1, "m": Decimal("1e-3"), "mu": Decimal("1e-6"), "n": Decimal("1e-9"),
                "k": 1000}

GOOSE_MAC_RANGE = (bytes.fromhex("010CCD010000"), bytes.fromhex("010CCD0101FF"))
SV_MAC_RANGE = (bytes.fromhex("010CCD040000"), bytes.fromhex("010CCD0401FF"))
GOOSE_APPID_RANGE = (0x0000, 0x3FFF)
SV_APPID_RANGE = (0x4000, 0x7FFF)
VLAN_ID_MAX = 0xFFE   # 0xFFF is reserved by IEEE 802.1Q
VLAN_PRIORITY_MAX = 7


def parse_mac(text: str) -> bytes:
    if not _MAC.fullmatch(text.strip()):
        raise ValueError(f"MAC-Address {text!r} is not of the form 01-0C-CD-01-00-01")
    return _mac_octets(text.strip())


def format_mac(mac: bytes) -> str:
    return mac.hex("-").upper()


def parse_hex(text: str, what: str) -> int:
    if not _HEX.fullmatch(text.strip()):
        raise ValueError(f"{what} {text!r} is not hexadecimal")
    return int(text.strip(), 16)


def format_appid(appid: int) -> str:
    return f"{appid:04X}"


def format_vlan_id(vlan_id: int) -> str:
    return f"{vlan_id:03X}"


def parse_decimal_int(text: str, what: str) -> int:
    if not _DEC.fullmatch(text.strip()):
        raise ValueError(f"{what} {text!r} is not a decimal number")
    return int(text.strip())


def parse_duration(text: str, unit: str | None, multiplier: str | None) -> float:
    """MinTime/MaxTime content -> seconds. Without attributes the value is in ms."""
    if unit not in (None, "s"):
        raise ValueError(f"time unit {unit!r} is not 's'")
    if multiplier is None:
        multiplier = "m"
    if multiplier not in _MULTIPLIERS:
        raise ValueError(f"time multiplier {multiplier!r} is not one of {sorted(_MULTIPLIERS)}")
    try:
        value = Decimal(text.strip())
    except InvalidOperation:
        raise ValueError(f"time {text!r} is not a decimal number") from None
    if not value.is_finite() or value < 0:
        raise ValueError(f"time {text!r} is not a non-negative number")
    return float(value * _MULTIPLIERS[multiplier])


def format_ms(seconds: float) -> str:
    """Seconds -> decimal milliseconds without a needless fraction: 0.002 -> '2'."""
    ms = Decimal(repr(seconds)) * 1000
    return format(ms.normalize(), "f")
