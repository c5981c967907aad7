"""`ied keys generate`: an IEC 62351-6 key file for every control block of an SCD.

    ied keys generate [--scl scl/microgrid.scd] -o keys.yaml [--seed TEXT] [--algorithm NAME]
                      [--valid-from TIME] [--valid-for DURATION |
                       --rotate-every DURATION [--count N] [--overlap DURATION]]

Keys per GOOSE control block (by gocbRef) and per Sampled Values control block (by svID),
random, or derived from `--seed` so that a lab or a test makes the same file twice. Without
validity options one key, id 1, valid always; `--valid-for` limits it, and `--rotate-every`
writes N successive keys (ids 1..N), each kept valid `--overlap` past the next one's start.
Times are POSIX UTC seconds, the clock the IEDs check keys on (docs/security.md); TIME is
POSIX seconds or ISO 8601 with a zone, and by default now. `ied fleet --keys keys.yaml`
then signs and checks every stream (ied.security.streams). The file is written readable by
its owner only.
"""

from __future__ import annotations

import argparse
import os
import re
import secrets
import sys
import time
from datetime import datetime
from pathlib import Path

from ied.commands.common import scl_names
from ied.config_paths import MICROGRID_SCD
from ied.errors import UsageError
from ied.security.keys import dump_keystore
from ied.security.mac import HMAC_SHA256_128, algorithm_named
from ied.security.provision import ALWAYS, provision_keystore, rotation

OWNER_ONLY = 0o600
_UNIT_SECONDS = {"": 1, "s": 1, "m": 60, "h": 3600, "d": 86400}
_DURATION = re.compile(r"(\d+(?:\.\d+)?)([smhd]?)")


def duration(option: str, text: str) -> float:
    """Seconds of a DURATION: a number with an optional unit s, m, h or d ("30d")."""
    match = _DURATION.fullmatch(text.strip())
    if match is None or float(match[1]) <= 0:
        raise UsageError(f"{option}: {text!r} is not a duration such as 90s, 12h, 30d")
    return float(match[1]) * _UNIT_SECONDS[match[2]]


def utc_time(text: str) -> float:
    """POSIX seconds of a TIME: POSIX seconds, or ISO 8601 with its zone (...Z, +01:00)."""
    try:
        return float(text)
    except ValueError:
        pass
    try:
        moment = datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        raise UsageError(f"--valid-from: {text!r} is neither POSIX seconds nor ISO 8601"
                         ) from None
    if moment.tzinfo is None:
        raise UsageError(f"--valid-from: {text!r} has no zone: key times are UTC")
    return moment.timestamp()


def register(subparsers: argparse._SubParsersAction) -> None:
    keys = subparsers.add_parser("keys", help="IEC 62351-6 key files")
    sub = keys.add_subparsers(dest="keys_command", required=True)
    p = sub.add_parser("generate", help="a key per control block of an SCD")
    p.add_argument("--scl", type=Path, default=MICROGRID_SCD,
                   help="the SCD whose control blocks get keys (default: %(default)s)")
    p.add_argument("-o", "--out", type=Path, required=True, help="the key file to write")
    p.add_argument("--seed", default=None,
                   help="derive every key from this text (the same file each time; for labs "
                        "and tests, as secret as the seed)")
    p.add_argument("--algorithm", default=HMAC_SHA256_128.name,
                   help="hmac-sha256-128 (default) or hmac-sha256")
    p.add_argument("--valid-from", default=None, metavar="TIME",
                   help="when the first key becomes valid, UTC (default: now)")
    limit = p.add_mutually_exclusive_group()
    limit.add_argument("--valid-for", default=None, metavar="DURATION",
                       help="one key, valid this long (90s, 12h, 30d)")
    limit.add_argument("--rotate-every", default=None, metavar="DURATION",
                       help="a new key every DURATION (--count of them)")
    p.add_argument("--count", type=int, default=None,
                   help="how many successive keys --rotate-every writes (default 2)")
    p.add_argument("--overlap", default=None, metavar="DURATION",
                   help="how long each key stays valid past its successor's start "
                        "(default: a tenth of --rotate-every)")
    p.set_defaults(func=generate)


def _schedule(args: argparse.Namespace) -> tuple[tuple[float, float], ...]:
    """(valid_from, valid_until) of each key the options ask for, UTC."""
    if args.rotate_every is None and (args.count is not None or args.overlap is not None):
        raise UsageError("--count and --overlap go with --rotate-every")
    if args.valid_for is None and args.rotate_every is None:
        if args.valid_from is not None:
            raise UsageError("--valid-from goes with --valid-for or --rotate-every")
        return ALWAYS
    start = float(round(time.time())) if args.valid_from is None else utc_time(args.valid_from)
    if args.valid_for is not None:
        return ((start, start + duration("--valid-for", args.valid_for)),)
    every = duration("--rotate-every", args.rotate_every)
    overlap = every / 10 if args.overlap is None else duration("--overlap", args.overlap)
    count = 2 if args.count is None else args.count
    try:
        return tuple(rotation(start, every, count, overlap))
    except ValueError:
        raise UsageError("--rotate-every needs --count of 1 or more and an --overlap "
                         "shorter than it") from None


def generate(args: argparse.Namespace) -> int:
    algorithm = algorithm_named(args.algorithm)
    if args.seed == "":
        raise UsageError("--seed must not be empty")
    schedule = _schedule(args)
    names = scl_names(args.scl)  # SclError names the file
    store = provision_keystore([*names.goose, *names.sv], algorithm, seed=args.seed,
                               random_bytes=secrets.token_bytes, schedule=schedule)
    try:
        fd = os.open(args.out, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, OWNER_ONLY)
        os.fchmod(fd, OWNER_ONLY)  # open's mode applies only to a file it creates
        with os.fdopen(fd, "w") as out:
            out.write(dump_keystore(store))
    except OSError as exc:
        raise UsageError(f"{args.out}: {exc.strerror}") from None
    print(f"keys: {len(names.goose)} GOOSE and {len(names.sv)} SV control blocks of "
          f"{args.scl}, {algorithm.name}, {len(schedule)} key(s) each -> {args.out}",
          file=sys.stderr)
    return 0
