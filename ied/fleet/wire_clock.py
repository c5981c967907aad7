"""The model clock of a capture: each merging unit's sample counter at its announced rate.

Sample n is measured at model time n / rate and carries smpCnt n (mod the rate), so a
capture read in order knows the model time of every SV sample, and every other frame sits
at the time of the latest sample before it, whatever the wall clock did meanwhile.
"""

from __future__ import annotations

from typing import Any

DEFAULT_RATE = 4800  # 9-2LE's, for an ASDU that announces none


class SampleClock:
    """Model time from the SV ASDUs of a capture, fed in capture order. A stream's clock
    starts at its first sample's smpCnt, as a relay's does."""

    def __init__(self) -> None:
        self._counted: dict[str, tuple[int, int]] = {}  # svID -> (samples so far, last smpCnt)
        self.now = 0.0  # model time of the latest sample seen

    def sample(self, asdu: dict[str, Any]) -> float:
        """The model time of this decoded ASDU (ied.render's record), the clock moved on."""
        rate = asdu["smpRate"] or DEFAULT_RATE
        total, last = self._counted.get(asdu["svID"], (asdu["smpCnt"], asdu["smpCnt"]))
        total += (asdu["smpCnt"] - last) % rate
        self._counted[asdu["svID"]] = (total, asdu["smpCnt"])
        self.now = max(self.now, total / rate)
        return total / rate
