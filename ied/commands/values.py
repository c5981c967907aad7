"""Typed values on the command line: `bool:true,int:5,float:0.5,string:abc,bits:0110`."""

from __future__ import annotations

from datetime import datetime

from ied.data import BitString, Data, UtcTime

_KINDS = {
    "bool": "boolean", "int": "integer", "uint": "unsigned", "float": "float32",
    "double": "float64", "string": "visible-string", "octets": "octet-string",
    "bits": "bit-string", "utc": "utc-time",
}


def parse_value(text: str) -> Data:
    """One `type:value` item; ValueError with a readable reason otherwise."""
    kind, sep, raw = text.partition(":")
    if not sep or kind not in _KINDS:
        raise ValueError(f"{text!r}: expected TYPE:VALUE with TYPE one of {', '.join(_KINDS)}")
    try:
        if kind == "bool":
            if raw.lower() not in ("true", "false", "1", "0"):
                raise ValueError("not true/false")
            return Data("boolean", raw.lower() in ("true", "1"))
        if kind in ("int", "uint"):
            value = int(raw, 0)
            if kind == "uint" and value < 0:
                raise ValueError("negative")
            return Data(_KINDS[kind], value)
        if kind in ("float", "double"):
            return Data(_KINDS[kind], float(raw))
        if kind == "string":
            raw.encode("ascii")
            return Data("visible-string", raw)
        if kind == "octets":
            return Data("octet-string", bytes.fromhex(raw))
        if kind == "bits":
            if raw.strip("01"):
                raise ValueError("bits are 0 and 1")
            return Data("bit-string", BitString(raw))
        stamp = datetime.fromisoformat(raw.replace("Z", "+00:00")).timestamp()
        return Data("utc-time", UtcTime.from_timestamp(stamp))
    except (ValueError, UnicodeEncodeError) as exc:
        raise ValueError(f"{text!r}: {exc}") from None


def parse_values(text: str) -> tuple[Data, ...]:
    return tuple(parse_value(item) for item in text.split(",") if item)


def varied(values: tuple[Data, ...], change: int) -> tuple[Data, ...]:
    """The values of the change-th state change under --vary: booleans toggle, numbers step."""
    out = []
    for kind, value in values:
        if kind == "boolean":
            value = bool(value) ^ bool(change % 2)
        elif kind in ("integer", "unsigned"):
            value = value + change  # type: ignore[operator]
        elif kind in ("float32", "float64"):
            value = value + change * 0.5  # type: ignore[operator]
        out.append(Data(kind, value))
    return tuple(out)
