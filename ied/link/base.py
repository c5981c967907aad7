"""The one interface every frame transport offers, so the runtime does not care whether frames
travel over a raw socket, an in-memory hub in tests, or anything else."""

from __future__ import annotations

from collections.abc import Callable
from types import TracebackType
from typing import Protocol, Self, runtime_checkable

from ied.errors import LinkFailure


class LinkError(LinkFailure):
    """A link could not be opened or used; the message is one line for the operator
    (exit 3)."""


@runtime_checkable
class Link(Protocol):
    """A whole-frame Ethernet transport.

    Frames are bytes as on the wire: destination MAC first, the 802.1Q tag included when the
    frame carried one, no FCS. Timeouts are in seconds: None blocks, 0 polls.
    """

    mac: bytes  # the interface's own address, the source MAC a publisher should use

    def send(self, frame: bytes) -> None: ...

    def recv(self, timeout: float | None = None) -> bytes | None: ...

    def fileno(self) -> int: ...

    def close(self) -> None: ...

    def send_all(self, frames: list[bytes]) -> None:
        """Every frame, in order (a link may pass them to the kernel in one call)."""
        for frame in frames:
            self.send(frame)

    def recv_absorbing(self, absorb: Callable[[bytes], bool | None] | None,
                       until_ns: int | None = None) -> bytes | None:
        """The next waiting frame that `absorb` does not take (every frame is offered to it
        first), or None once none is waiting: a reader's fast path takes what it can
        without the caller seeing it (RawLink does it in C). A link that does not stamp
        its frames ignores `until_ns` (RawLink leaves frames stamped at or after it)."""
        while (frame := self.recv(0)) is not None:
            if absorb is None or not absorb(frame):
                return frame
        return None

    def recv_many(self, max_frames: int = 64, timeout: float | None = None) -> list[bytes]:
        """Wait like recv() for the first frame, then take what is already queued, so a busy
        reader pays one wake-up for a burst."""
        first = self.recv(timeout)
        if first is None:
            return []
        frames = [first]
        while len(frames) < max_frames:
            frame = self.recv(0.0)
            if frame is None:
                break
            frames.append(frame)
        return frames

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
