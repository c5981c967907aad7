"""The impairment stage's process: frames between a host's veth and its bridge port, through
the impairment model (ied.link.impairment), one model per port and direction.

Each impaired port is two interfaces in the bridge namespace: `host_end`, whose peer is the
host's eth0, and `bridge_end`, whose peer is the bridge port (where the port's multicast
entries are). The forwarder reads GOOSE (and Sampled Values when the spec says so) on each
and sends it on the other once the model lets it go; a direction the spec leaves alone
passes its frames on at once. Frames of other kinds do not cross here: the lab passes SV in
the kernel (a tc redirect) when they are not impaired. Delays are on the host's monotonic
clock, as a network's are.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ied.goose.stream import GOOSE_ETHERTYPE
from ied.link.base import Link
from ied.link.impairment import Impairment, ImpairmentCounters, ImpairmentSpec
from ied.runtime.loop import Loop
from ied.sv.stream import SV_ETHERTYPE

TO_HOST, FROM_HOST = "to-host", "from-host"


@dataclass(frozen=True, slots=True)
class ImpairedPort:
    name: str         # the host behind it, e.g. R12
    host_end: str     # the interface whose veth peer is the host's eth0
    bridge_end: str   # the interface whose veth peer is the bridge port


def impaired_ethertypes(spec: ImpairmentSpec) -> tuple[int, ...]:
    return (GOOSE_ETHERTYPE, SV_ETHERTYPE) if spec.sv else (GOOSE_ETHERTYPE,)


def seed_of(seed: int, port: str, direction: str) -> str:
    """Each port and direction draws from its own stream, the same for the same run seed."""
    return f"{seed}/{port}/{direction}"


class Forwarder:
    """Every port's two directions on one loop; `counters()` says what each model did."""

    def __init__(self, loop: Loop, ports: Sequence[ImpairedPort], spec: ImpairmentSpec,
                 seed: int, open_link: Callable[[str, tuple[int, ...]], Link]) -> None:
        ethertypes = impaired_ethertypes(spec)
        self.counters_of: dict[str, dict[str, ImpairmentCounters]] = {}
        self.links: list[Link] = []
        for port in ports:
            host, bridge = open_link(port.host_end, ethertypes), open_link(port.bridge_end,
                                                                           ethertypes)
            self.links += [host, bridge]
            self.counters_of[port.name] = {}
            for direction, rx, tx in ((TO_HOST, bridge, host), (FROM_HOST, host, bridge)):
                if spec.direction in ("both", direction):
                    model = Impairment(spec, seed_of(seed, port.name, direction))
                    self.counters_of[port.name][direction] = model.counters
                    loop.add_link(rx, self._impair(model, tx))
                    loop.add_timer(model, self._release(model, tx))
                else:
                    counters = ImpairmentCounters()
                    self.counters_of[port.name][direction] = counters
                    loop.add_link(rx, self._pass_through(counters, tx))

    @staticmethod
    def _impair(model: Impairment, tx: Link) -> Callable[[bytes, float], bool]:
        def on_frame(frame: bytes, now: float) -> bool:
            before = model.next_deadline()
            model.offer(frame, now)
            if model.next_deadline() <= now:
                tx.send_all(model.due(now))
            return model.next_deadline() < before  # whether the loop must look again
        return on_frame

    @staticmethod
    def _pass_through(counters: ImpairmentCounters, tx: Link) -> Callable[[bytes, float], bool]:
        """What a model of the empty spec would do (each frame offered, none held), without
        its draws, queue or timer."""
        def on_frame(frame: bytes, _now: float) -> bool:
            counters.offered += 1
            tx.send(frame)
            return False
        return on_frame

    @staticmethod
    def _release(model: Impairment, tx: Link) -> Callable[[float], None]:
        def on_due(now: float) -> None:
            tx.send_all(model.due(now))
        return on_due

    def counters(self) -> dict[str, dict[str, ImpairmentCounters]]:
        return self.counters_of

    def close(self) -> None:
        for link in self.links:
            link.close()
