"""Reading a child's line protocol with deadlines."""

from __future__ import annotations

import subprocess
import sys

import pytest

from ied.bench.process import LineReader, ProcessLineError, has_event, parse_json_line


def _child(script: str) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE)


def test_expect_and_records_skip_what_is_not_wanted() -> None:
    child = _child(
        "import json\n"
        "print('a library warning', flush=True)\n"
        "print(json.dumps({'event': 'ready'}), flush=True)\n"
        "for i in range(3): print(json.dumps({'event': 'frame', 'n': i}), flush=True)\n"
        "print('[1, 2]'); print(json.dumps({'event': 'frame', 'n': 3}))\n")
    lines = LineReader(child.stdout, "child")
    assert lines.expect(has_event("ready"), 10) == '{"event": "ready"}'
    frames = lines.records(4, 10, keep=lambda r: r["event"] == "frame")
    assert [r["n"] for r in frames] == [0, 1, 2, 3]
    assert lines.seen[0] == "a library warning"
    child.wait(10)


def test_silence_and_eof_fail_within_the_deadline() -> None:
    child = _child("import time; print('one', flush=True); time.sleep(30)")
    lines = LineReader(child.stdout, "sleeper")
    assert lines.readline(10) == "one"
    with pytest.raises(ProcessLineError, match=r"no line within 0\.2 s"):
        lines.readline(0.2)
    child.kill()
    child.wait(10)
    with pytest.raises(ProcessLineError, match="closed its output"):
        lines.expect(has_event("ready"), 10)


@pytest.mark.parametrize(("line", "record"), [
    ('{"event": "x"}', {"event": "x"}), ("{not json", None), ("[1]", None), ("text", None)])
def test_parse_json_line(line: str, record: dict[str, str] | None) -> None:
    assert parse_json_line(line) == record
