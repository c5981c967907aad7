from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.scl.loader import load, loads
from ied.scl.model import (
    EXTREF_ATTRIBUTES,
    LLN0,
    AccessPoint,
    Address,
    Communication,
    ConnectedAp,
    DataSet,
    ExtRef,
    Fcda,
    Gse,
    GseControl,
    Ied,
    LDevice,
    LogicalNode,
    SclDocument,
    SclHeader,
    SettingControl,
    SubNetwork,
    Val,
)
from ied.scl.writer import to_xml

from .conftest import interop_files

text = st.text(st.characters(min_codepoint=0x20, max_codepoint=0x2FF), max_size=12)
token = st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,7}", fullmatch=True)
opt_text = st.none() | text


@st.composite
def ext_refs(draw: st.DrawFn) -> ExtRef:
    return ExtRef(**{name: draw(opt_text) for name, _ in EXTREF_ATTRIBUTES})


addresses = st.builds(
    Address, mac=st.none() | st.binary(min_size=6, max_size=6),
    appid=st.none() | st.integers(0, 0xFFFF), vlan_id=st.none() | st.integers(0, 0xFFF),
    vlan_priority=st.none() | st.integers(0, 7),
    other=st.lists(st.tuples(st.sampled_from(["IP", "OSI-TSEL"]),
                             st.from_regex(r"[0-9.]{1,8}", fullmatch=True)),
                   max_size=2).map(tuple))
durations = st.none() | st.integers(0, 10**6).map(lambda ms: ms / 1000)
fcdas = st.builds(Fcda, fc=st.sampled_from(["ST", "MX"]), ld_inst=st.none() | token,
                  prefix=st.just("") | token, ln_class=st.none() | st.just("GGIO"),
                  ln_inst=st.none() | st.just("1"), do_name=st.none() | token,
                  da_name=st.none() | token, ix=st.none() | st.integers(0, 9))


@st.composite
def documents(draw: st.DrawFn) -> SclDocument:
    datasets = draw(st.lists(st.builds(DataSet, name=token,
                                       fcdas=st.lists(fcdas, max_size=3).map(tuple),
                                       desc=opt_text), max_size=2))
    gcbs = draw(st.lists(st.builds(GseControl, name=token, app_id=token,
                                   dat_set=st.none() | token,
                                   conf_rev=st.none() | st.integers(0, 2**32 - 1),
                                   fixed_offs=st.booleans()), max_size=2))
    sgcb = draw(st.none() | st.builds(SettingControl, num_of_sgs=st.integers(1, 8),
                                      act_sg=st.integers(1, 8)))
    ln0 = LogicalNode(LLN0, "", "T", datasets=tuple(datasets),
                      inputs=tuple(draw(st.lists(ext_refs(), max_size=3))),
                      gse_controls=tuple(gcbs), setting_control=sgcb)
    gses = draw(st.lists(st.builds(Gse, ld_inst=token, cb_name=token,
                                   address=st.none() | addresses, min_time=durations,
                                   max_time=durations), max_size=2))
    comm = Communication((SubNetwork("N", connected_aps=(
        ConnectedAp("A", "AP1", address=draw(st.none() | addresses), gses=tuple(gses)),)),))
    ied = Ied("A", (AccessPoint("AP1", (LDevice("LD", ln0),)),), desc=draw(opt_text))
    return SclDocument(SclHeader(id=draw(text)), version="2007", revision="B", release="4",
                       communication=comm, ieds=(ied,))


@settings(max_examples=60, deadline=None)
@given(documents())
def test_model_survives_write_and_load(doc: SclDocument) -> None:
    xml = to_xml(doc)
    again = loads(xml)
    assert again == doc
    assert to_xml(again) == xml


@given(st.lists(st.tuples(st.text(max_size=8).filter(str.isprintable),
                          st.none() | st.integers(1, 99)), max_size=4))
def test_setting_group_values_round_trip(vals: list[tuple[str, int | None]]) -> None:
    from ied.scl.model import Dai, Doi, Sdi
    doi = Doi("StrVal", (Sdi("setMag", (Dai("f", tuple(Val(t, g) for t, g in vals)),)),))
    ln0 = LogicalNode(LLN0, "", "T", dois=(doi,))
    doc = SclDocument(SclHeader("h"), ieds=(Ied("A", (AccessPoint("P", (LDevice("L", ln0),)),)),))
    assert loads(to_xml(doc)) == doc


@pytest.mark.parametrize("path", interop_files(), ids=lambda p: p.name)
def test_interop_files_survive_write_and_load(path: Path) -> None:
    doc = load(path)
    xml = to_xml(doc)
    assert loads(xml) == doc
    assert to_xml(loads(xml)) == xml


def test_microgrid_scd_is_a_fixed_point(microgrid: SclDocument) -> None:
    xml = to_xml(microgrid)
    assert loads(xml) == microgrid
    assert to_xml(loads(xml)) == xml
