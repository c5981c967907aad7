"""Fixtures for the whole suite: the namespace lab, a guard that fails any test which would
put a raw frame on an interface of the root network namespace, and Hypothesis without its
per-example deadline (a busy host slows an example down; speed is the benches' business).

With IED_PURE_PYTHON=1 (the suite's second pass, scripts/test.sh) everything runs on the
Python reference. That pass leaves out the namespace tests (marked netns) and the benches,
which exercise and time the daemons the first pass runs on C, and the tests of what calls no
C at all: the grid model and the protection machine (tests/test_accel.py checks that those
packages never load the accelerator) and the settings derived from the grid model. They
would run the same twice and double the suite's time."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import settings

from ied import _accel
from ied.fleet.lab import Lab, remove_stale_labs
from ied.link.netns import root_netns_inode, socket_netns_inode

# The test command draws the same hypothesis examples every run: a property that fails on
# a fresh clone fails on every clone (a new example found by chance once broke one CI run in
# five). `--hypothesis-profile=explore` draws fresh ones, for hunting.
settings.register_profile("ied", deadline=None, derandomize=True)
settings.register_profile("explore", deadline=None, max_examples=1000)
settings.load_profile("ied")

# A test command started in the background by a script (`cmd &` without job control)
# inherits SIGINT ignored, and an ignored signal stays ignored in every process started from
# it: the Ctrl-C tests' shells and `ied` commands would never see one (a chain of fresh-clone
# runs started so failed all of them). Caught here, SIGINT is the default again in every
# process the tests start, as in a terminal.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

_GUARDED_EVENTS = frozenset({"socket.bind", "socket.sendto", "socket.sendmsg"})
_TESTS = Path(__file__).parent
_NOT_IN_PURE_PASS = (_TESTS / "bench", _TESTS / "grid", _TESTS / "protection",
                     _TESTS / "commands" / "test_settings.py")


def pytest_report_header(config: pytest.Config) -> str:
    """Which pass this is: a run's output says what it tested on."""
    if _accel.PURE_PYTHON:
        left_out = ", ".join(str(p.relative_to(_TESTS.parent)) for p in _NOT_IN_PURE_PASS)
        return (f"accelerator: Python ({_accel.WHY_PYTHON}); left out: netns-marked tests, "
                f"{left_out}")
    return f"accelerator: {_accel.BACKEND} {_accel.WHY_PYTHON}".rstrip()


def _in_pure_pass(item: pytest.Item) -> bool:
    return item.get_closest_marker("netns") is None and not any(
        item.path.is_relative_to(p) for p in _NOT_IN_PURE_PASS)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """The pure pass deselects what it leaves out, even where named on the command line:
    counted as deselected, not skipped, so a pass left with nothing says so (exit 5)."""
    if not _accel.PURE_PYTHON:
        return
    kept: list[pytest.Item] = []
    left: list[pytest.Item] = []
    for item in items:
        (kept if _in_pure_pass(item) else left).append(item)
    if left:
        config.hook.pytest_deselected(items=left)
        items[:] = kept


def _root_namespace_guard(event: str, args: tuple[Any, ...]) -> None:
    """Audit hook: binding or addressing a packet socket to a non-loopback interface of the
    root namespace aborts the call and fails the test, whoever made the socket (RawLink,
    scapy, a test's own socket). Frames without an address go to the bound interface, which
    this already checked at bind time."""
    if event not in _GUARDED_EVENTS:
        return
    sock, address = args[0], args[1]
    if sock.family != socket.AF_PACKET or not address or address[0] == "lo":
        return
    if socket_netns_inode(sock.fileno()) == root_netns_inode():
        pytest.fail(
            f"a test tried to use a raw socket on {address[0]!r} in the root network namespace;"
            " raw frames belong in lab namespaces only",
            pytrace=True,
        )


@pytest.fixture(scope="session", autouse=True)
def root_namespace_guard() -> None:
    # Audit hooks cannot be removed; the guard lasts as long as the test process.
    sys.addaudithook(_root_namespace_guard)


@pytest.fixture(scope="session")
def lab_tools() -> None:
    """Skip unless this machine can build a lab (tests that construct Lab themselves); once
    per session, remove labs that killed test runs left behind."""
    if os.geteuid() != 0:
        pytest.skip("needs root: the lab creates network namespaces, veths and a bridge")
    for tool in ("ip", "bridge"):
        if shutil.which(tool) is None:
            pytest.skip(f"needs iproute2: {tool!r} is not on PATH")
    remove_stale_labs()


@pytest.fixture
def lab(lab_tools: None) -> Iterator[Lab]:
    """A fresh bridge + namespaces lab, removed again after the test."""
    with Lab() as network:
        yield network
