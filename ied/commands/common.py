"""Helpers the wire commands share: argument types, opening a raw link for the operator, an
SCL file's data-set names, and the IEC 62351-6 key file."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, overload

from ied.ethernet import parse_mac
from ied.link.raw import DEFAULT_ETHERTYPES, RawLink
from ied.scl.loader import load
from ied.scl.naming import DataSetNames
from ied.security.keys import KeyStore, load_keystore


def mac_arg(text: str) -> bytes:
    try:
        return parse_mac(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def int_arg(text: str) -> int:
    """Decimal or 0x-prefixed hexadecimal."""
    try:
        return int(text, 0)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None


def add_iface_args(parser: argparse.ArgumentParser, *, keys: bool = False) -> None:
    """The arguments of a command on the wire: its interface, and with `keys` the key file
    that authenticates what it sends and hears."""
    parser.add_argument("--iface", required=True, help="network interface (inside a netns)")
    parser.add_argument(
        "--allow-root-namespace", action="store_true",
        help="permit a raw socket in the root network namespace (off: refused for safety)",
    )
    if keys:
        add_keys_arg(parser)


def open_link(args: argparse.Namespace,
              ethertypes: tuple[int, ...] = DEFAULT_ETHERTYPES) -> RawLink:
    """The raw link of `--iface` for these EtherTypes; a LinkError (exit 3) says why it
    cannot be had."""
    return RawLink(args.iface, ethertypes, allow_root_namespace=args.allow_root_namespace)


def emit(record: dict[str, Any]) -> None:
    """One JSON line on stdout, flushed so a reader sees it at once."""
    sys.stdout.write(json.dumps(record, separators=(",", ":")) + "\n")
    sys.stdout.flush()


@overload
def scl_names(path: Path) -> DataSetNames: ...


@overload
def scl_names(path: None) -> None: ...


def scl_names(path: Path | None) -> DataSetNames | None:
    """`--scl FILE` of decode, subscribe and keys: the file's data sets by control block."""
    if path is None:
        return None
    return DataSetNames.from_document(load(path))  # or SclError (exit 2), saying where


def add_keys_arg(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--keys", type=Path, default=None,
        help="IEC 62351-6 key file (`ied keys generate`): the streams it lists are signed "
             "and must carry a valid tag (docs/security.md)")


def load_keys(args: argparse.Namespace) -> KeyStore | None:
    """`--keys FILE`, or None; a bad file is a UsageError (exit 2) naming what is wrong."""
    return None if args.keys is None else load_keystore(args.keys)
