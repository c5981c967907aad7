"""SIGTERM unwinds a command's stack, and waits for the end of a deferred block (a spawn)."""

from __future__ import annotations

import os
import signal

import pytest

from ied.runtime.termination import deferred, sigterm_unwinds


def test_sigterm_unwinds_the_stack_and_the_old_handler_comes_back() -> None:
    """A SIGTERM inside a command is an exit that runs its cleanup (finally, with), not an
    end on the spot; outside it, the handler is what it was."""
    before = signal.getsignal(signal.SIGTERM)
    cleaned = []
    with pytest.raises(SystemExit) as stopped, sigterm_unwinds():
        try:
            os.kill(os.getpid(), signal.SIGTERM)  # handled before the next bytecode
        finally:
            cleaned.append(True)
    assert stopped.value.code == 128 + signal.SIGTERM
    assert cleaned == [True]
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_sigterm_during_a_deferred_block_exits_at_its_end() -> None:
    """What the block does (the Lab registering the child it spawned) is done first."""
    done = []
    with pytest.raises(SystemExit) as stopped, sigterm_unwinds():
        with deferred():
            os.kill(os.getpid(), signal.SIGTERM)
            done.append("registered")
        done.append("after the block")  # not reached: the exit comes at the block's end
    assert stopped.value.code == 128 + signal.SIGTERM
    assert done == ["registered"]


def test_a_deferred_block_without_a_signal_changes_nothing() -> None:
    with sigterm_unwinds(), deferred(), deferred():
        pass  # nested, as a spawn inside another deferred block would be
