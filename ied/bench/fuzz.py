"""Fuzz throughput and memory flatness of the GOOSE/SV decoders and subscribers, through
ied.bench.mutation (`fuzz(frames, count, seed) -> FuzzStats`): one long run (1,000,000 inputs
unless --quick) that must not crash and must not grow the process's RSS. Among the seeds are
signed GOOSE and SV frames of secured streams, so mutations reach the IEC 62351-6 check."""

from __future__ import annotations

import importlib
from collections.abc import Callable

from ied.bench.codec import DST, SRC, SV_APPID, bench_frame, bench_pdu, bench_sv_frame
from ied.bench.figures import Figure
from ied.bench.security import KEY, ring
from ied.goose.pdu import encode_frame
from ied.security.extension import sign
from ied.security.keys import KeyStore
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128

LONG_RUN = 1_000_000
QUICK_RUN = 20_000
WARM_UP = 5_000  # first: imports, caches, allocator arenas, so growth means a leak
RSS_GROWTH_LIMIT_KIB = 2048  # flat: allocator noise, not a per-input leak (2 B/input at 1 M)
SEED = 61850
NAMES = ("GOOSE/SV fuzz throughput", "GOOSE/SV fuzz run, memory")


SIGNED_GOOSE_APPID, SIGNED_SV_APPID = 0x0013, SV_APPID + 1  # streams of their own, secured


def seed_frames() -> list[bytes]:
    """The bench frame, the same message tagged (VID 0x105 and priority-tagged VID 0) with
    other counters, and a Sampled Values frame; then the GOOSE message signed with
    HMAC-SHA256-128 and the SV frame with HMAC-SHA256 (see seed_keys), as mutation seeds."""
    pdu = bench_pdu()
    return [bench_frame(), encode_frame(pdu, DST, SRC, 0x0012, vlan_id=0x105, vlan_priority=4),
            encode_frame(pdu.with_state(70000, 3), DST, SRC, 0x3FFF, vlan_id=0),
            bench_sv_frame(),
            sign(encode_frame(pdu, DST, SRC, SIGNED_GOOSE_APPID), KEY, HMAC_SHA256_128),
            sign(bench_sv_frame(SIGNED_SV_APPID), KEY, HMAC_SHA256)]


def seed_keys() -> KeyStore:
    """The keys the signed seeds verify under."""
    return KeyStore({bench_pdu().gocb_ref: ring(HMAC_SHA256_128), "MU01": ring(HMAC_SHA256)})


def run(quick: bool, progress: Callable[[str], None] = lambda _: None) -> list[Figure]:
    try:
        fuzz = importlib.import_module("ied.bench.mutation").fuzz
    except (ImportError, AttributeError) as exc:
        why = f"not measured: ied.bench.mutation.fuzz is not available ({exc})"
        return [Figure(NAMES[0], None, "frames/s", target="no crash", detail=why),
                Figure(NAMES[1], None, "KiB", detail=why)]
    seeds = seed_frames()
    count = QUICK_RUN if quick else LONG_RUN
    keys = seed_keys()
    fuzz(seeds, WARM_UP, SEED, keys)
    progress(f"fuzz: {count:,} inputs")
    stats = fuzz(seeds, count, SEED + 1, keys)
    crash = (f"; first crash {stats.first_crash_error} on {stats.first_crash.hex()}"
             if stats.crashes else "")
    growth = stats.rss_after_kb - stats.rss_before_kb
    return [
        Figure(NAMES[0], stats.frames_per_s, "frames/s", target="no crash",
               met=stats.crashes == 0,
               detail=(f"{stats.cases:,} inputs mutated from {len(seeds)} seeds in "
                       f"{stats.seconds:.1f} s, each through both decoders and both subscribers:"
                       f" {stats.decoded:,} decoded, {stats.rejected:,} DecodeErrors, "
                       f"{stats.auth_rejected:,} refused by the tag check, "
                       f"{stats.crashes} crashes{crash}")),
        Figure(NAMES[1], float(growth), "KiB", reference="RSS before the run",
               reference_value=float(stats.rss_before_kb),
               target=f"growth <= {RSS_GROWTH_LIMIT_KIB} KiB", met=growth <= RSS_GROWTH_LIMIT_KIB,
               detail=(f"RSS {stats.rss_before_kb:,} KiB before and {stats.rss_after_kb:,} KiB "
                       f"after {stats.cases:,} inputs (after a {WARM_UP:,}-input warm-up)")),
    ]
