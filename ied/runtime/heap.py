"""Keeping the garbage collector out of the frame path.

A daemon builds everything it needs at start (SCL model, settings, imports: tens of thousands
of objects) and then only makes short-lived ones per frame. Left alone, CPython's collector
keeps walking the start-up objects: a generation-1 pass took 0.5-1.6 ms and a full one
35-54 ms in the relay bench's measurer, each one a frame delayed by that much. Freezing the
start-up heap moves it out of the collector's sight, so a collection walks only what was
made since; collection stays on, so a reference cycle made later is still freed.
"""

from __future__ import annotations

import gc


def settle_heap() -> None:
    """Collect once, then freeze what survives: call when start-up is done, before the
    first frame."""
    gc.collect()
    gc.freeze()
