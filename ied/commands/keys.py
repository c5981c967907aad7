"""`ied keys generate`: an IEC 62351-6 key file for every control block of an SCD.

    ied keys generate [--scl scl/microgrid.scd] -o keys.yaml [--seed TEXT] [--algorithm NAME]

One key (id 1, no validity limits) per GOOSE control block (by gocbRef) and per Sampled
Values control block (by svID), random, or derived from `--seed` so that a lab or a test
makes the same file twice. `ied fleet --keys keys.yaml` then signs and checks every stream
(ied.security.streams). The file is written readable by its owner only.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from ied.config_paths import MICROGRID_SCD
from ied.errors import UsageError
from ied.scl.loader import load
from ied.scl.naming import DataSetNames
from ied.security.keys import dump_keystore
from ied.security.mac import HMAC_SHA256_128, algorithm_named
from ied.security.provision import provision

OWNER_ONLY = 0o600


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
    p.set_defaults(func=generate)


def generate(args: argparse.Namespace) -> int:
    algorithm = algorithm_named(args.algorithm)
    if args.seed == "":
        raise UsageError("--seed must not be empty")
    names = DataSetNames.from_document(load(args.scl))  # SclError names the file
    store = provision([*names.goose, *names.sv], algorithm, seed=args.seed)
    try:
        fd = os.open(args.out, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, OWNER_ONLY)
        with os.fdopen(fd, "w") as out:
            out.write(dump_keystore(store))
    except OSError as exc:
        raise UsageError(f"{args.out}: {exc.strerror}") from None
    print(f"keys: {len(names.goose)} GOOSE and {len(names.sv)} SV control blocks of "
          f"{args.scl}, {algorithm.name} -> {args.out}", file=sys.stderr)
    return 0
