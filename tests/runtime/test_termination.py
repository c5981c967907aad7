"""SIGTERM and SIGINT unwind a command's stack, and wait for the end of a deferred block (a
spawn)."""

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


def test_a_sigterm_during_a_deferred_block_that_fails_still_exits_and_is_not_left() -> None:
    """A cleanup that raises after the signal came: the exit is the signal's (the error its
    context), and no later deferred block raises it again."""
    with pytest.raises(SystemExit) as stopped, sigterm_unwinds(), deferred():
        os.kill(os.getpid(), signal.SIGTERM)
        raise RuntimeError("cleanup failed")
    assert stopped.value.code == 128 + signal.SIGTERM
    assert isinstance(stopped.value.__context__, RuntimeError)
    with sigterm_unwinds(), deferred():
        pass  # nothing pending: nothing raised


def test_a_deferred_block_without_a_signal_changes_nothing() -> None:
    with sigterm_unwinds(), deferred(), deferred():
        pass  # nested, as a spawn inside another deferred block would be


def test_a_sigint_during_a_deferred_block_interrupts_at_its_end() -> None:
    """Ctrl-C is held off the same way: a KeyboardInterrupt inside a spawn would orphan the
    child just as an exit would. Outside the block it interrupts at once, as Python's own
    handler does, and that handler comes back afterwards."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        done = []
        with pytest.raises(KeyboardInterrupt), sigterm_unwinds():
            with deferred():
                os.kill(os.getpid(), signal.SIGINT)
                done.append("registered")
            done.append("after the block")
        assert done == ["registered"]
        with pytest.raises(KeyboardInterrupt), sigterm_unwinds():
            os.kill(os.getpid(), signal.SIGINT)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, previous)


def test_a_sigint_the_process_ignores_stays_ignored() -> None:
    """A background job starts with SIGINT ignored; the command must not start hearing it."""
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with sigterm_unwinds():
            assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
            with deferred():
                os.kill(os.getpid(), signal.SIGINT)
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)
