"""tshark decodes our IEC 62351-6 signed GOOSE and SV frames without an expert info or a
malformed mark, with the PDU fields it decodes for the unsigned frame (docs/security.md)."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from ied.link.pcap import PcapWriter
from ied.security.extension import sign
from ied.security.keys import Key
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128
from tests.golden import G1, S1

pytestmark = pytest.mark.skipif(shutil.which("tshark") is None,
                                reason="tshark is not installed: cannot check its decoding")
KEY = Key(0x01020304, bytes(range(16)))


def _layers(path: Path, frames: list[bytes]) -> list[dict[str, object]]:
    with PcapWriter(path) as writer:
        for i, frame in enumerate(frames):
            writer.write(frame, float(i))
    out = subprocess.run(["tshark", "-r", str(path), "-T", "json"], capture_output=True,
                         text=True, check=True, timeout=120).stdout
    return [p["_source"]["layers"] for p in json.loads(out)]


def _flags(layers: dict[str, object]) -> list[str]:
    text = json.dumps(layers)
    return [word for word in ("_ws.expert", "_ws.malformed") if word in text]


@pytest.mark.parametrize("unsigned", [G1, S1], ids=["goose", "sv"])
def test_tshark_decodes_signed_frames_cleanly(tmp_path: Path, unsigned: bytes) -> None:
    frames = [unsigned] + [sign(unsigned, KEY, a) for a in (HMAC_SHA256_128, HMAC_SHA256)]
    plain, *signed = _layers(tmp_path / "signed.pcap", frames)
    protocol = "goose" if "goose" in plain else "sv"
    for layers, algorithm in zip(signed, (HMAC_SHA256_128, HMAC_SHA256), strict=True):
        assert _flags(layers) == []
        ours, theirs = dict(layers[protocol]), dict(plain[protocol])  # type: ignore[call-overload]
        reserved1 = f"{protocol}.reserve1"
        assert int(ours.pop(reserved1), 16) == 13 + algorithm.tag_length
        theirs.pop(reserved1)
        assert ours == theirs
