"""Fuzz throughput and memory flatness of the GOOSE decoder, through ied.goose.fuzz
(`fuzz(frames, count, seed) -> FuzzStats`): frames/s on a short run, then one long run
(1,000,000 frames unless --quick) that must neither crash nor grow the process's RSS."""

from __future__ import annotations

import importlib
import time
from collections.abc import Callable
from pathlib import Path

from ied.bench.codec import DST, SRC, bench_frame, bench_pdu
from ied.bench.figures import Figure
from ied.goose.pdu import encode_frame

LONG_RUN = 1_000_000
QUICK_RUN = 20_000
RSS_GROWTH_LIMIT_KIB = 2048  # "flat": allocator noise, not a per-frame leak (0.002 B/frame)
SEED = 61850


def rss_kib() -> int:
    """Resident set size of this process (VmRSS), KiB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def seed_frames() -> list[bytes]:
    """The bench frame, and the same message tagged and with more Data, as mutation seeds."""
    pdu = bench_pdu()
    return [bench_frame(), encode_frame(pdu, DST, SRC, 0x0012, vlan_id=0x105, vlan_priority=4),
            encode_frame(pdu.with_state(70000, 3), DST, SRC, 0x3FFF, vlan_id=0)]


def run(quick: bool, progress: Callable[[str], None] = lambda _: None) -> list[Figure]:
    names = ("GOOSE fuzz throughput", "GOOSE fuzz run, memory")
    try:
        fuzz = importlib.import_module("ied.goose.fuzz").fuzz
    except (ImportError, AttributeError) as exc:
        return [Figure(name, None, unit, detail=f"not measured: ied.goose.fuzz.fuzz is "
                                               f"not available ({exc})")
                for name, unit in zip(names, ("frames/s", "KiB"), strict=True)]
    seeds = seed_frames()
    count = QUICK_RUN if quick else LONG_RUN
    warm = max(count // 50, 1000)
    fuzz(seeds, warm, SEED)  # warm-up: imports, caches, allocator arenas
    before = rss_kib()
    progress(f"fuzz: {count:,} frames")
    start = time.perf_counter()
    try:
        stats = fuzz(seeds, count, SEED + 1)
    except Exception as exc:  # a crash is the finding, reported as a figure
        return [Figure(names[0], None, "frames/s", target="no crash", met=False,
                       detail=f"crashed: {type(exc).__name__}: {exc}")]
    elapsed = time.perf_counter() - start
    growth = rss_kib() - before
    return [
        Figure(names[0], count / elapsed, "frames/s", target="no crash", met=True,
               detail=f"{count:,} mutated frames from {len(seeds)} seeds in {elapsed:.1f} s; "
                      f"{stats}"),
        Figure(names[1], float(growth), "KiB", reference=f"RSS before the run {before:,} KiB",
               reference_value=float(before), target=f"growth <= {RSS_GROWTH_LIMIT_KIB} KiB",
               met=growth <= RSS_GROWTH_LIMIT_KIB,
               detail=f"RSS after {count:,} frames: {before + growth:,} KiB"),
    ]
