"""Reading a child's line protocol with deadlines, from its pipe or from its log file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from ied.runtime.child_output import (
    LineReader,
    LogFollower,
    ProcessLineError,
    has_event,
    parse_json_line,
)


def _child(script: str, **kw: object) -> subprocess.Popen[bytes]:
    kw.setdefault("stdout", subprocess.PIPE)
    return subprocess.Popen([sys.executable, "-c", script], **kw)  # type: ignore[call-overload]


def _logging_child(script: str, log: Path) -> subprocess.Popen[bytes]:
    """A child whose stderr goes to `log`, as the fleet's daemons log."""
    with log.open("wb") as err:
        return _child(script, stdout=subprocess.DEVNULL, stderr=err)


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


def test_a_child_that_exits_first_is_named_with_its_exit_code() -> None:
    child = _child("import sys; print('cannot start: no such device', flush=True); "
                   "sys.exit(3)")
    lines = LineReader(child.stdout, "peer", child)
    with pytest.raises(ProcessLineError, match=r"peer exited with code 3; last lines: "
                                               r"\['cannot start: no such device'\]"):
        lines.expect(has_event("ready"), 10)


def test_a_text_mode_pipe_and_a_last_line_without_newline() -> None:
    child = _child("import sys; sys.stdout.write('listening on br0, link-type EN10MB')",
                   text=True)
    lines = LineReader(child.stdout, "tcpdump", child)
    assert lines.expect(lambda line: "listening on" in line, 10).endswith("EN10MB")
    assert lines.so_far() == "listening on br0, link-type EN10MB\n"


def test_so_far_keeps_the_part_line_the_caller_has_not_asked_for() -> None:
    child = _child("import sys; sys.stdout.write('ready\\n12 packets captured'); "
                   "sys.stdout.flush(); sys.stdin.read()", stdin=subprocess.PIPE)
    assert child.stdin is not None
    lines = LineReader(child.stdout, "child", child)
    assert lines.readline(10) == "ready"
    assert lines.so_far() == "ready\n12 packets captured"  # one write: read at once
    child.stdin.close()
    child.wait(10)
    assert lines.readline(10) == "12 packets captured"
    with pytest.raises(ProcessLineError, match="child exited with code 0"):
        lines.readline(10)


def test_a_log_written_line_by_line_is_followed_as_it_grows(tmp_path: Path) -> None:
    """The child logs its lines only after the parent has read the earlier ones (a pipe on
    stdin paces it), so each is found by a later look at the file, never by re-reading."""
    log = tmp_path / "R12.jsonl"
    with log.open("wb") as err:
        child = _child(
            "import json, sys\n"
            "for n in range(3):\n"
            "    sys.stdin.readline()\n"
            "    sys.stderr.write(json.dumps({'event': 'step', 'n': n}))\n"
            "    sys.stderr.flush()\n"
            "    sys.stderr.write('\\n'); sys.stderr.flush()\n"
            "sys.stdin.readline()\n"
            "print(json.dumps({'event': 'relay running'}), file=sys.stderr, flush=True)\n"
            "sys.stdin.read()\n",
            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=err)
    assert child.stdin is not None
    log_lines = LogFollower(log, child)
    try:
        for n in range(3):
            child.stdin.write(b"go\n")
            child.stdin.flush()
            assert log_lines.records(1, 10) == [{"event": "step", "n": n}]
        with pytest.raises(ProcessLineError, match=r"R12: no line within 0\.1 s"):
            log_lines.readline(0.1)
        child.stdin.write(b"go\n")
        child.stdin.flush()
        assert log_lines.expect(has_event("relay running"), 10)
    finally:
        child.stdin.close()
        child.wait(10)


def test_a_log_whose_child_exits_first(tmp_path: Path) -> None:
    log = tmp_path / "R99.jsonl"
    child = _logging_child("import json, sys\n"
                           "print(json.dumps({'event': 'no such IED'}), file=sys.stderr)\n"
                           "sys.exit(2)\n", log)
    with pytest.raises(ProcessLineError, match=r"R99 exited with code 2; last lines: "
                                               r"\['{\"event\": \"no such IED\"}'\]"):
        LogFollower(log, child).expect(has_event("relay running"), 10)


def test_what_a_child_logged_before_it_exited_is_found(tmp_path: Path) -> None:
    """The grid logs "grid stopped" and exits: waiting after its exit still finds it."""
    log = tmp_path / "GRID.jsonl"
    child = _logging_child("import json, sys\n"
                           "print(json.dumps({'event': 'grid stopped'}), file=sys.stderr)\n",
                           log)
    child.wait(10)
    follower = LogFollower(log, child)
    assert follower.expect(has_event("grid stopped"), 10) == '{"event": "grid stopped"}'


def test_a_log_file_not_created_yet_is_waited_for(tmp_path: Path) -> None:
    child = _child("import sys; sys.stdin.read()", stdin=subprocess.PIPE,
                   stdout=subprocess.DEVNULL)
    try:
        with pytest.raises(ProcessLineError, match="no line within"):
            LogFollower(tmp_path / "later.jsonl", child).readline(0.05)
    finally:
        child.communicate(b"", timeout=10)


@pytest.mark.parametrize(("line", "record"), [
    ('{"event": "x"}', {"event": "x"}), ("{not json", None), ("[1]", None), ("text", None)])
def test_parse_json_line(line: str, record: dict[str, str] | None) -> None:
    assert parse_json_line(line) == record
