"""`ied bench --quick`: figures on stdout (text or JSON lines), progress on stderr, the parts
chosen with --only, and no namespace left behind."""

from __future__ import annotations

import argparse
import json
import os
import subprocess

import pytest

from ied.commands import bench


def _bench(*argv: str) -> int:
    parser = argparse.ArgumentParser(prog="ied")
    bench.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["bench", *argv])
    return args.func(args)


def _namespaces() -> set[str]:
    shown = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True, check=True)
    return {line.split()[0] for line in shown.stdout.splitlines() if line.strip()}


def test_json_figures_of_the_chosen_part(capsys: pytest.CaptureFixture[str]) -> None:
    assert _bench("--quick", "--json", "--only", "codec") == 0
    out, err = capsys.readouterr()
    records = [json.loads(line) for line in out.splitlines()]
    names = [r["name"] for r in records]
    assert "GOOSE encode, 121-byte frame" in names and "GOOSE decode, 121-byte frame" in names
    assert not any(name.startswith("GOOSE round trip") for name in names)
    assert all({"value", "unit", "reference", "target", "met", "detail"} <= set(r)
               for r in records)
    assert "ied bench: quick run" in err and "ied bench: codec ..." in err


@pytest.mark.netns
@pytest.mark.skipif(os.geteuid() != 0, reason="the latency part builds lab namespaces")
def test_text_output_and_lab_cleanup(capsys: pytest.CaptureFixture[str]) -> None:
    before = _namespaces()
    assert _bench("--quick", "--only", "latency", "--only", "fuzz") == 0
    out, err = capsys.readouterr()
    assert "GOOSE round trip p50: " in out and "bare AF_PACKET echo round trip p50: " in out
    assert "target <= 1.3x the echo: " in out
    assert "GOOSE/SV fuzz throughput: " in out and "fuzz: 20,000 inputs" in err
    assert "latency: 300/300 rounds of each" in err
    ours = f"bench-{os.getpid():x}"  # the Lab names its namespaces after our pid
    assert not {ns for ns in _namespaces() - before if ns.startswith(ours)}
