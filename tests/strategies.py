"""Hypothesis strategies for the codec tests: every MMS Data type (recursively), GOOSE PDUs
and SV ASDUs. Values are canonical (what a decoder returns), so decode(encode(x)) == x."""

from __future__ import annotations

from hypothesis import strategies as st

from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import GoosePdu
from ied.sv.pdu import SvAsdu

U32 = 2**32 - 1

ascii_text = st.text(st.characters(min_codepoint=0x20, max_codepoint=0x7E), max_size=40)
bits = st.text("01", max_size=40).map(BitString)
utc_times = st.builds(UtcTime, st.integers(0, U32), st.integers(0, 2**24 - 1),
                      st.integers(0, 255))
macs = st.binary(min_size=6, max_size=6)


def _obj_ids() -> st.SearchStrategy[tuple[int, ...]]:
    head = st.one_of(
        st.tuples(st.integers(0, 1), st.integers(0, 39)),
        st.tuples(st.just(2), st.integers(0, 2**20)),
    )
    tail = st.lists(st.integers(0, 2**40), max_size=5)
    return st.builds(lambda h, t: (*h, *t), head, tail)


def _typed(kind: str, values: st.SearchStrategy[object]) -> st.SearchStrategy[Data]:
    return values.map(lambda v: Data(kind, v))


SCALAR_STRATEGIES: dict[str, st.SearchStrategy[Data]] = {
    "boolean": _typed("boolean", st.booleans()),
    "bit-string": _typed("bit-string", bits),
    "integer": _typed("integer", st.integers(-(2**70), 2**70)),
    "unsigned": _typed("unsigned", st.integers(0, 2**70)),
    "float32": _typed("float32", st.floats(width=32, allow_nan=False)),
    "float64": _typed("float64", st.floats(allow_nan=False)),
    "real": _typed("real", st.floats(allow_nan=False)),
    "octet-string": _typed("octet-string", st.binary(max_size=40)),
    "visible-string": _typed("visible-string", ascii_text),
    "generalized-time": _typed("generalized-time", ascii_text),
    "binary-time": _typed("binary-time", st.binary(min_size=4, max_size=4)
                          | st.binary(min_size=6, max_size=6)),
    "bcd": _typed("bcd", st.integers(0, 10**12)),
    "booleanArray": _typed("booleanArray", bits),
    "objId": _typed("objId", _obj_ids()),
    "mMSString": _typed("mMSString", st.text(max_size=20)),
    "utc-time": _typed("utc-time", utc_times),
}

scalar_data = st.one_of(*SCALAR_STRATEGIES.values())
data_values = st.recursive(
    scalar_data,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4).map(lambda m: Data("structure", tuple(m))),
        st.lists(inner, max_size=4).map(lambda m: Data("array", tuple(m))),
    ),
    max_leaves=16,
)

goose_pdus = st.builds(
    GoosePdu,
    gocb_ref=ascii_text,
    time_allowed_to_live=st.integers(0, U32),
    dat_set=ascii_text,
    t=utc_times,
    st_num=st.integers(0, U32),
    sq_num=st.integers(0, U32),
    conf_rev=st.integers(0, U32),
    all_data=st.lists(data_values, max_size=10).map(tuple),
    go_id=st.none() | ascii_text,
    simulation=st.booleans(),
    nds_com=st.booleans(),
    security=st.none() | st.binary(max_size=20),
)

sv_asdus = st.builds(
    SvAsdu,
    sv_id=ascii_text,
    smp_cnt=st.integers(0, 0xFFFF),
    conf_rev=st.integers(0, U32),
    smp_synch=st.integers(0, 255),
    samples=st.lists(st.tuples(st.integers(-(2**31), 2**31 - 1), st.integers(0, U32)),
                     max_size=12).map(tuple),
    dat_set=st.none() | ascii_text,
    refr_tm=st.none() | utc_times,
    smp_rate=st.none() | st.integers(0, 0xFFFF),
    smp_mod=st.none() | st.integers(0, 0xFFFF),
    gm_identity=st.none() | st.binary(min_size=8, max_size=8),
)
