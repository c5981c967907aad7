"""`ied scl inspect|validate|generate|extract|compose`: the SCL tools on the command line.

Bad input (unreadable or malformed files, dangling references, bad config) is reported as
one line with exit code 2; `validate` exits 1 when it finds errors.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

from ied.config_paths import SCHEMA
from ied.errors import EXIT_CHECK_FAILED, EXIT_OK, UsageError
from ied.scl import render
from ied.scl.compose import ENV_FILE, HOOD_OF, compose_text, lan_text
from ied.scl.errors import ConfigError
from ied.scl.extract import extract
from ied.scl.generate import generate, group_settings_from
from ied.scl.kubernetes import DEFAULT_PARENT, kubernetes_text
from ied.scl.loader import load
from ied.scl.resolve import DEFAULT_NOMINAL_FREQUENCY, Resolver
from ied.scl.validate import validate_bytes
from ied.scl.writer import write


def register(subparsers: Any) -> None:
    scl = subparsers.add_parser("scl", help="SCL (IEC 61850-6) files: inspect, validate, "
                                            "generate the microgrid SCD, extract a CID")
    sub = scl.add_subparsers(dest="scl_command", required=True)

    p = sub.add_parser("inspect", help="control blocks, addresses, members and subscriptions")
    p.add_argument("file", type=Path)
    p.add_argument("--ied", help="only this IED")
    p.add_argument("--json", action="store_true", help="JSON (docs/scl-json.md)")
    p.add_argument("--frequency", type=float, default=DEFAULT_NOMINAL_FREQUENCY,
                   help="nominal frequency for SmpPerPeriod sample rates (Hz, default 50)")
    p.set_defaults(func=_inspect)

    p = sub.add_parser("validate", help="IEC 61850-6 schema and semantic checks")
    p.add_argument("file", type=Path)
    p.add_argument("--xsd", type=Path, help="folder with SCL.xsd (default: $IED_SCHEMA_DIR, "
                                            "else the 2007B4 schema shipped in the package)")
    p.add_argument("--json", action="store_true", help="JSON (docs/scl-json.md)")
    p.set_defaults(func=_validate)

    p = sub.add_parser("generate", help="the microgrid SCD from the grid description")
    p.add_argument("config", type=Path, help="grid description, e.g. configs/microgrid.yaml")
    p.add_argument("-o", "--output", type=Path, required=True, help="SCD file to write")
    p.add_argument("--settings", type=Path,
                   help="setting groups per relay, as `ied settings derive` writes them "
                        "(configs/settings.yaml)")
    p.set_defaults(func=_generate)

    p = sub.add_parser("extract", help="one IED's CID from an SCD")
    p.add_argument("file", type=Path)
    p.add_argument("--ied", required=True)
    p.add_argument("-o", "--output", type=Path, required=True, help="CID file to write")
    p.set_defaults(func=_extract)

    p = sub.add_parser(
        "compose", help="docker-compose.yml (or Kubernetes manifests) for the SCD's grid "
                        "and relays",
        description="The SCD's grid publisher and relays as containers: a compose file with "
                    "the profiles fleet, neighbourhood and tap (a pcap for Wireshark), and "
                    "beside it NAME.lan.yml, the override that puts the substation network "
                    "on the host NIC $IED_LAN_PARENT (macvlan); or, with --format "
                    "kubernetes, a Multus macvlan network, one Deployment per relay and a "
                    "grid Pod (docs/containers.md, docs/multi-host.md).")
    p.add_argument("file", type=Path, help="the SCD, e.g. scl/microgrid.scd")
    p.add_argument("-o", "--output", type=Path, required=True,
                   help="file to write. compose: also NAME.lan.yml beside it, and a .env "
                        "choosing the `fleet` profile when there is none")
    p.add_argument("--format", default="compose", metavar="{compose,kubernetes}",
                   help="compose (default): docker-compose.yml and its LAN override; "
                        "kubernetes: manifests for Multus, e.g. -o deploy/kubernetes.yaml")
    p.add_argument("--neighbourhood-of", default=None, metavar="RELAY",
                   help="compose: the relay whose neighbourhood is the `neighbourhood` "
                        f"profile (default {HOOD_OF})")
    p.add_argument("--lan-parent", default=None, metavar="NIC",
                   help="kubernetes: each node's NIC on the substation LAN, the macvlan "
                        f"parent (default {DEFAULT_PARENT}); compose reads $IED_LAN_PARENT "
                        "when it runs instead")
    p.set_defaults(func=_compose)


@contextlib.contextmanager
def _file(path: Path, doing: str) -> Iterator[None]:
    """An OSError on `path` as the operator's line: `PATH: cannot DOING: REASON`."""
    try:
        yield
    except OSError as exc:
        raise UsageError(f"{path}: cannot {doing}: {exc.strerror or exc}") from None


def _yaml(path: Path) -> Any:
    with _file(path, "read"):
        text = path.read_bytes()
    try:
        return yaml.safe_load(text.decode("utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise UsageError(f"{path}: not valid YAML: {' '.join(str(exc).split())}") from None


def _write(doc: Any, path: Path) -> None:
    with _file(path, "write"):
        write(doc, path)


def _inspect(args: argparse.Namespace) -> int:
    doc = load(args.file)
    resolver = Resolver(doc, nominal_frequency=args.frequency)
    names = [args.ied] if args.ied else [ied.name for ied in doc.ieds]
    configs = tuple(resolver.ied(name) for name in names)
    if args.json:
        json.dump(render.inspect_json(doc, configs), sys.stdout, indent=2)
        print()
    else:
        print(render.inspect_text(configs))
    return EXIT_OK


def _validate(args: argparse.Namespace) -> int:
    xsd_dir = args.xsd
    if xsd_dir is not None and not (xsd_dir / "SCL.xsd").is_file():
        raise UsageError(f"--xsd {xsd_dir}: no SCL.xsd there")
    if xsd_dir is None:
        xsd_dir = SCHEMA.search()
        if xsd_dir is None:
            print(f"ied scl validate: no schema folder ({SCHEMA.searched()}): schema "
                  "validation skipped, semantic checks only (use --xsd DIR)", file=sys.stderr)
    with _file(args.file, "read"):
        data = args.file.read_bytes()
    report = validate_bytes(data, str(args.file), xsd_dir)
    if args.json:
        json.dump(render.report_json(report, str(args.file)), sys.stdout, indent=2)
        print()
    else:
        for finding in report.findings:
            print(finding)
        if report.note:
            print(f"{args.file}: note: {report.note}")
        checked = "schema and semantic checks" if xsd_dir else "semantic checks"
        print(f"{args.file}: {checked}: {len(report.errors)} errors, "
              f"{len(report.findings) - len(report.errors)} warnings")
    return EXIT_CHECK_FAILED if report.errors else EXIT_OK


def _generate(args: argparse.Namespace) -> int:
    config = _yaml(args.config)
    if not isinstance(config, dict):
        raise UsageError(f"{args.config}: expected a mapping at the top level")
    settings = None
    if args.settings is not None:
        try:
            settings = group_settings_from(_yaml(args.settings))
        except ConfigError as exc:
            raise UsageError(f"{args.settings}: {exc}") from None
    try:
        doc = generate(config, settings)
    except ConfigError as exc:
        raise UsageError(f"{args.config}: {exc}") from None
    _write(doc, args.output)
    return EXIT_OK


def _lan_override(output: Path) -> Path:
    """docker-compose.yml -> docker-compose.lan.yml, beside it."""
    return output.with_name(f"{output.stem}.lan{output.suffix}")


def _compose(args: argparse.Namespace) -> int:
    if args.format not in {"compose", "kubernetes"}:
        raise UsageError(f"--format {args.format!r}: compose or kubernetes")
    if args.format == "compose" and args.lan_parent is not None:
        raise UsageError("--lan-parent is for --format kubernetes; a compose file reads "
                         "IED_LAN_PARENT when it runs")
    if args.format == "kubernetes" and args.neighbourhood_of is not None:
        raise UsageError("--neighbourhood-of is for --format compose: the manifests are "
                         "the whole fleet")
    doc = load(args.file)
    scd = args.file.as_posix()
    if args.format == "kubernetes":
        text = kubernetes_text(doc, scd, args.output.as_posix(),
                               args.lan_parent or DEFAULT_PARENT)
        with _file(args.output, "write"):
            args.output.write_text(text)
        return EXIT_OK
    hood_of = args.neighbourhood_of or HOOD_OF
    if hood_of not in {ied.name for ied in doc.ieds}:
        raise UsageError(f"{args.file}: no IED {hood_of!r}")
    lan = _lan_override(args.output)
    text = compose_text(doc, scd, hood_of=hood_of, lan_file=lan.name, file=args.output.name)
    with _file(args.output, "write"):
        args.output.write_text(text)
        lan.write_text(lan_text(scd, file=args.output.name, lan_file=lan.name))
        env = args.output.parent / ".env"
        if not env.exists():
            env.write_text(ENV_FILE)
    return EXIT_OK


def _extract(args: argparse.Namespace) -> int:
    _write(extract(load(args.file), args.ied), args.output)
    return EXIT_OK
