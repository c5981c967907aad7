"""Network-namespace identity and per-thread switching.

Raw frames must only ever go into namespaces the project created, so the link layer needs to
know which namespace a thread or a socket lives in. Python 3.11 has no os.setns, hence ctypes.
A socket keeps the namespace it was created in, which is how a test thread opens sockets in
several lab namespaces and then returns to where it was.
"""

from __future__ import annotations

import ctypes
import errno
import fcntl
import functools
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from ied.link.base import LinkError

NETNS_DIR = Path("/var/run/netns")  # where `ip netns add` pins named namespaces
_THREAD_NETNS = "/proc/thread-self/ns/net"
# PID 1 is always in the initial namespace, but may be unreadable (non-dumpable init, as on
# some VMs); kthreadd (PID 2) is a kernel thread and therefore in the initial namespace too.
_ROOT_NETNS_CANDIDATES = ("/proc/1/ns/net", "/proc/2/ns/net")
_CLONE_NEWNET = 0x40000000
_SIOCGSKNS = 0x894C  # ioctl: a new fd for the namespace of a socket


def current_netns_inode() -> int:
    """Inode of the calling thread's network namespace."""
    return os.stat(_THREAD_NETNS).st_ino


@functools.cache
def root_netns_inode() -> int:
    """Inode of the initial (root) network namespace, the one the real interfaces are in."""
    reasons = []
    for path in _ROOT_NETNS_CANDIDATES:
        try:
            return os.stat(path).st_ino
        except OSError as exc:
            reasons.append(f"{path}: {exc.strerror}")
    raise LinkError("cannot identify the root network namespace (" + "; ".join(reasons) + ")")


def is_root_netns() -> bool:
    """True when the calling thread is in the root network namespace."""
    return current_netns_inode() == root_netns_inode()


def socket_netns_inode(fd: int) -> int:
    """Inode of the namespace a socket belongs to (not necessarily the thread's)."""
    try:
        ns_fd = fcntl.ioctl(fd, _SIOCGSKNS)
    except OSError as exc:
        raise LinkError(f"cannot read the namespace of socket {fd}: {exc.strerror}") from None
    try:
        return os.fstat(ns_fd).st_ino
    finally:
        os.close(ns_fd)


@functools.cache
def _setns() -> Callable[[int, int], int]:
    libc = ctypes.CDLL(None, use_errno=True)
    func = libc.setns
    func.argtypes = (ctypes.c_int, ctypes.c_int)
    func.restype = ctypes.c_int
    return func


def _switch(fd: int, what: str) -> None:
    if _setns()(fd, _CLONE_NEWNET) != 0:
        code = ctypes.get_errno()
        raise LinkError(f"cannot enter {what}: {os.strerror(code)} ({errno.errorcode[code]})")


@contextmanager
def enter_netns(name: str) -> Iterator[None]:
    """Run the body with the CURRENT THREAD in the named namespace, then switch back."""
    if not name or "/" in name or name in (".", ".."):
        raise LinkError(f"invalid network namespace name {name!r}")
    try:
        target = os.open(NETNS_DIR / name, os.O_RDONLY | os.O_CLOEXEC)
    except OSError as exc:
        raise LinkError(f"no network namespace {name!r}: {exc.strerror}") from None
    try:
        home = os.open(_THREAD_NETNS, os.O_RDONLY | os.O_CLOEXEC)
        try:
            _switch(target, f"network namespace {name!r}")
            try:
                yield
            finally:
                _switch(home, "the original network namespace")
        finally:
            os.close(home)
    finally:
        os.close(target)
