"""The one switch between the C accelerator (ied/_fastgoose.c) and the Python reference.

`fast` is the C module, or None where it is not built (no compiler) or where the environment
sets IED_PURE_PYTHON=1, which forces the Python reference everywhere: the C module is then
not even imported. No other module imports it; each takes its C functions from `fast`.

A C function either does the work or answers None: "not taken, run the Python reference".
The C code takes only the well-formed common case; the Python beside it is the reference,
the one that names every rejection, and tests hold the two to the same results.

The C module is configured once, on its first call, from `configuration()`: the Python types
it builds its results of and the event kinds and reasons it reports (ied.supervision), so
each is defined once, in Python. Asking on first use rather than at import keeps this module
free of import cycles: the modules that define those types import this one.
"""

from __future__ import annotations

import dataclasses
import os
from types import ModuleType

PURE_PYTHON_VARIABLE = "IED_PURE_PYTHON"
PURE_PYTHON = os.environ.get(PURE_PYTHON_VARIABLE, "") not in ("", "0")  # forced by the user


def _load() -> tuple[ModuleType | None, str]:
    """(the C module or None, why the Python reference runs; "" when C does)."""
    if PURE_PYTHON:
        value = os.environ[PURE_PYTHON_VARIABLE]
        return None, f"{PURE_PYTHON_VARIABLE}={value} forces the Python reference"
    try:
        from ied import _fastgoose
    except ImportError:  # pragma: no cover - built wherever a compiler is available
        return None, "the C accelerator is not built here (no compiler at install time)"
    return _fastgoose, ""


fast, WHY_PYTHON = _load()
BACKEND = "Python" if fast is None else "C"


def _field_names(cls: type) -> tuple[str, ...]:
    if dataclasses.is_dataclass(cls):
        return tuple(f.name for f in dataclasses.fields(cls))
    return tuple(cls._fields)  # type: ignore[attr-defined]  # a NamedTuple


def configuration() -> dict[str, object]:
    """What the C module is handed on its first call. It reads and builds these types by
    position, so their fields must be in the order its FIELDS names; a type changed on one
    side only fails here, not with a wrong value."""
    from ied.data import BitString, Data, UtcTime, encode_data
    from ied.ethernet import Header
    from ied.goose.pdu import GooseFrame, GoosePdu
    from ied.supervision import Kind, Reason, WireEvent
    from ied.sv.pdu import SvAsdu, SvFrame

    assert fast is not None
    types: dict[str, type] = {
        "Data": Data, "BitString": BitString, "UtcTime": UtcTime, "Header": Header,
        "GoosePdu": GoosePdu, "GooseFrame": GooseFrame, "SvAsdu": SvAsdu, "SvFrame": SvFrame,
        "WireEvent": WireEvent,
    }
    for name, cls in types.items():
        if _field_names(cls) != fast.FIELDS[name]:
            raise TypeError(f"{name} has fields {_field_names(cls)}; ied/_fastgoose.c "
                            f"expects {fast.FIELDS[name]}")
    return {**types, "encode_data": encode_data, "Kind": Kind, "Reason": Reason}


if fast is not None:
    fast.configure_from(configuration)
