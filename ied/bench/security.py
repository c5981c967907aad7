"""What IEC 62351-6 authentication adds to one hop: signing a frame at the publisher plus
checking its tag at the subscriber, for the 121-byte bench GOOSE frame and the bench SV
frame, under HMAC-SHA256 truncated to 128 bits and in full. The paper left authentication
out because its HMAC cost 1.8 ms per frame; the target is under 50 us.

A subscriber of a secured stream also gives up the C whole-frame decoder (the tag lies past
Length, where it does not look), so one more figure times a whole GOOSE hop: sign, then a
subscriber's receive of the signed frame, less the receive of the same frame unsigned. A
relay's C at-rest taker, which takes a quiet sample with no Python at all, calls the
reference's tag check on a stream that requires a tag, so the last figure times R12 at rest,
per merging-unit sample: sign, then the secured sample, less the plain one, each as the
daemon takes it (in C where built)."""

from __future__ import annotations

from collections.abc import Callable
from itertools import cycle

from ied.bench.codec import bench_frame, bench_sv_frame
from ied.bench.figures import Figure, Timing, time_call, time_pair
from ied.config_paths import GRID_DESCRIPTION, MICROGRID_SCD, RELAY_SETTINGS
from ied.goose.pdu import decode_frame
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings
from ied.relay.node import RelayNode
from ied.relay.settings_files import load_groups, load_protection
from ied.relay.wiring import RelayWiring, relay_wiring
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.security.extension import sign, verify
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128, MacAlgorithm
from ied.supervision import Kind
from ied.sv.publisher import SvPublisher

TARGET_US = 50.0
PAPER_US = 1800.0
PAPER = "the paper's HMAC per frame (quoted, not measured here)"
KEY = Key(0x00000001, bytes(range(32)))
FRAMES = (("GOOSE 121-byte frame", bench_frame), ("SV frame", bench_sv_frame))
ALGORITHMS = (HMAC_SHA256_128, HMAC_SHA256)
HOP = f"GOOSE hop with authentication ({HMAC_SHA256_128.name}), through the subscriber"
AT_REST = f"relay at rest, SV sample with authentication ({HMAC_SHA256_128.name})"
AT_REST_AMPS = 10.0  # R12's load current is well below every pickup


def ring(algorithm: MacAlgorithm) -> KeyRing:
    return KeyRing(algorithm, {KEY.key_id: KEY})


def _added(name: str, added: float, detail: str) -> Figure:
    return Figure(name=name, value=added, unit="us/frame", reference=PAPER,
                  reference_value=PAPER_US, ratio=PAPER_US / added if added > 0 else None,
                  target=f"< {TARGET_US:g} us added per hop", met=added < TARGET_US,
                  detail=detail)


def _sign_and_verify(kind: str, frame: bytes, algorithm: MacAlgorithm, budget: float,
                     repeat: int) -> Figure:
    keys = ring(algorithm)
    signed = sign(frame, KEY, algorithm)
    if verify(signed, keys, 0.0) is not None:
        raise AssertionError(f"the signed {kind} does not verify")
    signing, checking = time_pair(lambda: sign(frame, KEY, algorithm),
                                  lambda: verify(signed, keys, 0.0), budget, repeat)
    return _added(f"sign + verify, {kind}, {algorithm.name}",
                  signing.median_us + checking.median_us,
                  f"sign {signing.text()}; verify {checking.text()}; "
                  f"{len(signed) - len(frame)} octets added")


def _subscriber(secured: bool) -> GooseSubscriber:
    frame = decode_frame(bench_frame())
    h, p = frame.header, frame.pdu
    config = GooseStreamConfig(h.dst or b"", h.appid, p.gocb_ref, p.dat_set, p.conf_rev,
                               num_entries=len(p.all_data), security_required=secured)
    return GooseSubscriber([config], keys=KeyStore({p.gocb_ref: ring(HMAC_SHA256_128)}))


def _hop(budget: float, repeat: int) -> Figure:
    """sign + receive(signed) - receive(plain). After its first frame each subscriber sees
    the same frame again, a duplicate: both take the same path through supervision."""
    plain, signed = bench_frame(), sign(bench_frame(), KEY, HMAC_SHA256_128)
    secured, unsecured = _subscriber(True), _subscriber(False)
    first = [e.kind for sub, frame in ((secured, signed), (unsecured, plain))
             for e in sub.receive(frame, 0.0, 0.0)]
    if first != [Kind.ACCEPTED, Kind.ACCEPTED]:
        raise AssertionError("the hop's subscribers did not accept the bench frame")
    with_tag, without = time_pair(lambda: secured.receive(signed, 0.0, 0.0),
                                  lambda: unsecured.receive(plain, 0.0, 0.0), budget, repeat)
    signing: Timing = time_call(lambda: sign(plain, KEY, HMAC_SHA256_128), budget, repeat)
    return _added(HOP, signing.median_us + with_tag.median_us - without.median_us,
                  f"sign {signing.text()}; receive signed, secured stream {with_tag.text()}; "
                  f"receive unsigned, C fast path {without.text()}")


def _resting_r12(wiring: RelayWiring, groups: SettingGroups, protection: ProtectionSettings,
                 secured: bool) -> Callable[[], object]:
    """R12 at rest on its merging unit's samples (signed if `secured`): a call that takes the
    next sample of a cycle as `ied relay` does (the C taker first, where there is one)."""
    stream = wiring.measurement.stream
    keys = KeyStore({stream.sv_id: ring(HMAC_SHA256_128)}) if secured else None
    node = RelayNode(wiring, groups, protection, bytes(6), keys=keys)
    mu = SvPublisher(stream, bytes(6), keys=keys.ring(stream.sv_id) if keys else None)
    values = [0] * stream.num_channels
    values[wiring.measurement.channel] = round(AT_REST_AMPS * 1000)
    # a second of samples: smpCnt wraps where it would, so the cycle is one steady stream
    frames = cycle([mu.sample(tuple(values), utc=0.0) or b""
                    for _ in range(stream.smp_rate)])
    node.start(0.0, 0.0)
    node.receive(next(frames), 0.0, 0.0)  # the first sample starts the stream
    if node.gate.pickup_a is None:
        raise AssertionError("R12 is not at rest on the bench's samples")
    taker, node.gate.now, node.gate.utc = node.at_rest_taker(), 0.0, 0.0
    if taker is not None:
        return lambda: taker(next(frames))
    return lambda: node.receive(next(frames), 0.0, 0.0)


def _at_rest(budget: float, repeat: int) -> Figure:
    """sign + a secured sample at rest - a plain sample at rest, of R12 from the shipped SCD
    and settings."""
    r12 = (relay_wiring(resolve_ied(load(MICROGRID_SCD.find()), "R12")),
           load_groups(RELAY_SETTINGS.find(), "R12"), load_protection(GRID_DESCRIPTION.find()))
    with_tag, without = time_pair(_resting_r12(*r12, secured=True),
                                  _resting_r12(*r12, secured=False), budget, repeat)
    unsigned = bench_sv_frame()
    signing = time_call(lambda: sign(unsigned, KEY, HMAC_SHA256_128), budget, repeat)
    return _added(AT_REST, signing.median_us + with_tag.median_us - without.median_us,
                  f"sign {signing.text()}; sample with a tag required {with_tag.text()}; "
                  f"plain sample {without.text()}")


def run(quick: bool) -> list[Figure]:
    budget, repeat = (0.01, 3) if quick else (0.2, 7)
    figures = [_sign_and_verify(kind, make(), algorithm, budget, repeat)
               for kind, make in FRAMES for algorithm in ALGORITHMS]
    return [*figures, _hop(budget, repeat), _at_rest(budget, repeat)]

