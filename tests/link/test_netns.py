from __future__ import annotations

import os
import socket
import threading

import pytest

from ied.fleet.lab import Lab
from ied.link.base import LinkError
from ied.link.netns import (
    NETNS_DIR,
    current_netns_inode,
    enter_netns,
    is_root_netns,
    root_netns_inode,
    socket_netns_inode,
)


def test_is_root_netns_agrees_with_the_inodes() -> None:
    assert is_root_netns() == (current_netns_inode() == root_netns_inode())


@pytest.mark.parametrize("name", ["", "a/b", ".", "..", "ied-no-such-namespace-x"])
def test_enter_netns_rejects_unknown_or_invalid_names(name: str) -> None:
    before = current_netns_inode()
    with pytest.raises(LinkError), enter_netns(name):
        pass
    assert current_netns_inode() == before


@pytest.mark.netns
def test_enter_netns_switches_only_this_thread_and_back(lab: Lab) -> None:
    host = lab.add_host("a")
    home = current_netns_inode()
    target = os.stat(NETNS_DIR / host.netns).st_ino
    seen_by_other_thread: list[int] = []
    inside = threading.Event()
    checked = threading.Event()

    def other_thread() -> None:
        assert inside.wait(5)
        seen_by_other_thread.append(current_netns_inode())
        checked.set()

    worker = threading.Thread(target=other_thread)
    worker.start()
    with enter_netns(host.netns):
        assert current_netns_inode() == target
        assert not is_root_netns()
        inside.set()
        assert checked.wait(5)
    worker.join(5)
    assert seen_by_other_thread == [home]
    assert current_netns_inode() == home


@pytest.mark.netns
def test_socket_keeps_its_namespace_after_switching_back(lab: Lab) -> None:
    host = lab.add_host("a")
    with enter_netns(host.netns):
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    with sock:
        assert socket_netns_inode(sock.fileno()) == os.stat(NETNS_DIR / host.netns).st_ino
        assert socket_netns_inode(sock.fileno()) != current_netns_inode()


@pytest.mark.netns
def test_enter_netns_switches_back_when_the_body_raises(lab: Lab) -> None:
    host = lab.add_host("a")
    home = current_netns_inode()
    with pytest.raises(RuntimeError, match="inside"), enter_netns(host.netns):
        raise RuntimeError("inside")
    assert current_netns_inode() == home
