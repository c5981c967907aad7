"""ied._accel, the one switch between C and the Python reference: IED_PURE_PYTHON=1 keeps the
C module out of the process; without it the C module runs where it is built, configured with
the very objects the Python side defines."""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from ied import _accel
from ied.data import UtcTime
from ied.goose.pdu import GoosePdu, encode_frame
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.supervision import Kind, Reason
from tests.supervision_twins import receive_without_reference

CHECKOUT = Path(__file__).resolve().parents[1]
# Every module that takes C functions from ied._accel, then what the switch says.
SWITCH = """
import json, sys
import ied.goose.subscriber, ied.sv.subscriber, ied.relay.node, ied.link.raw
from ied import _accel
print(json.dumps([_accel.BACKEND, _accel.WHY_PYTHON, "ied._fastgoose" in sys.modules]))
"""
# Every module of the packages whose tests the pure pass leaves out (tests/conftest.py).
NO_C_TWIN = """
import importlib, json, pkgutil, sys
import ied.grid, ied.protection
for package in (ied.grid, ied.protection):
    for module in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        importlib.import_module(module.name)
print(json.dumps(sorted(m for m in sys.modules if m in ("ied._accel", "ied._fastgoose"))))
"""


def probe(script: str, pure: str | None = None) -> list[object]:
    """What `script` prints as JSON, run in a fresh interpreter with IED_PURE_PYTHON=pure
    (unset for None)."""
    env = {k: v for k, v in os.environ.items() if k != _accel.PURE_PYTHON_VARIABLE}
    if pure is not None:
        env[_accel.PURE_PYTHON_VARIABLE] = pure
    env["PYTHONPATH"] = os.pathsep.join([str(CHECKOUT), env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, check=True, timeout=60)
    answer: list[object] = json.loads(done.stdout)
    return answer


def test_pure_python_keeps_the_c_module_out_of_the_process() -> None:
    backend, why, imported = probe(SWITCH, "1")
    assert (backend, imported) == ("Python", False)
    assert "IED_PURE_PYTHON=1" in str(why)


def test_without_the_switch_c_runs_where_it_is_built() -> None:
    if importlib.util.find_spec("ied._fastgoose") is None:
        pytest.skip("the C accelerator is not built here")
    assert probe(SWITCH) == ["C", "", True]
    assert probe(SWITCH, "0") == ["C", "", True]


def test_what_the_pure_pass_leaves_out_never_loads_the_accelerator() -> None:
    assert probe(NO_C_TWIN) == []


needs_c = pytest.mark.skipif(_accel.fast is None, reason=f"needs C: {_accel.WHY_PYTHON}")


@needs_c
def test_a_type_whose_fields_disagree_with_the_c_layout_is_refused(
        monkeypatch: pytest.MonkeyPatch) -> None:
    assert _accel.fast is not None
    fields = _accel.fast.FIELDS["Header"]
    monkeypatch.setitem(_accel.fast.FIELDS, "Header", fields[::-1])
    with pytest.raises(TypeError, match="Header"):
        _accel.configuration()


@needs_c
def test_c_events_carry_the_kinds_and_reasons_python_defines() -> None:
    config = GooseStreamConfig(dst_mac=bytes.fromhex("010ccd010001"), appid=1,
                               gocb_ref="A/LLN0$GO$g", dat_set="A/LLN0$ds", conf_rev=1)
    pdu = GoosePdu(config.gocb_ref, 100, config.dat_set, UtcTime(100, 0, 10), 1, 0, 1, ())
    (event,) = receive_without_reference(
        GooseSubscriber([config]), encode_frame(pdu, config.dst_mac, bytes(6), config.appid))
    assert event.kind is Kind.ACCEPTED and event.reason is Reason.FIRST
