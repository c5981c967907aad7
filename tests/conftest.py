"""Fixtures for the whole suite: the namespace lab, a guard that fails any test which would
put a raw frame on an interface of the root network namespace, and Hypothesis without its
per-example deadline (a busy host slows an example down; speed is the benches' business)."""

from __future__ import annotations

import os
import shutil
import socket
import sys
from collections.abc import Iterator
from typing import Any

import pytest
from hypothesis import settings

from ied.fleet.lab import Lab, remove_stale_labs
from ied.link.netns import root_netns_inode, socket_netns_inode

settings.register_profile("ied", deadline=None)
settings.load_profile("ied")

_GUARDED_EVENTS = frozenset({"socket.bind", "socket.sendto", "socket.sendmsg"})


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
