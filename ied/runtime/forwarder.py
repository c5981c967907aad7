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

from ied.link.base import Link
from ied.link.impairment import Impairment, ImpairmentCounters, ImpairmentSpec
from ied.link.raw import DEFAULT_ETHERTYPES
from ied.runtime.loop import Loop

GOOSE_ETHERTYPE, SV_ETHERTYPE = DEFAULT_ETHERTYPES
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
        self.models: dict[str, dict[str, Impairment]] = {}
        self.links: list[Link] = []
        for port in ports:
            host, bridge = open_link(port.host_end, ethertypes), open_link(port.bridge_end,
                                                                           ethertypes)
            self.links += [host, bridge]
            self.models[port.name] = {}
            for direction, rx, tx in ((TO_HOST, bridge, host), (FROM_HOST, host, bridge)):
                applies = spec.direction in ("both", direction)
                model = Impairment(spec if applies else ImpairmentSpec(),
                                   seed_of(seed, port.name, direction))
                self.models[port.name][direction] = model
                loop.add_link(rx, self._pass_on(model, tx))
                loop.add_timer(model, self._release(model, tx))

    @staticmethod
    def _pass_on(model: Impairment, tx: Link) -> Callable[[bytes, float], None]:
        def on_frame(frame: bytes, now: float) -> None:
            model.offer(frame, now)
            if model.next_deadline() <= now:
                tx.send_all(model.due(now))
        return on_frame

    @staticmethod
    def _release(model: Impairment, tx: Link) -> Callable[[float], None]:
        def on_due(now: float) -> None:
            tx.send_all(model.due(now))
        return on_due

    def counters(self) -> dict[str, dict[str, ImpairmentCounters]]:
        return {port: {d: m.counters for d, m in by_direction.items()}
                for port, by_direction in self.models.items()}

    def close(self) -> None:
        for link in self.links:
            link.close()
