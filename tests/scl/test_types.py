from __future__ import annotations

import pytest

from ied.scl.errors import SclError
from ied.scl.index import SclIndex
from ied.scl.model import (
    LLN0,
    AccessPoint,
    DaDef,
    DataTypeTemplates,
    DaType,
    DoDef,
    DoType,
    Fcda,
    Ied,
    LDevice,
    LNodeType,
    LogicalNode,
    SclDocument,
    SclHeader,
    SdoDef,
)
from ied.scl.types import DATA_TYPE_OF_BTYPE, TypeNode, TypeResolver


def resolver() -> TypeResolver:
    templates = DataTypeTemplates(
        lnode_types=(LNodeType("L0", LLN0, (DoDef("Mod", "INC"),)),
                     LNodeType("LM", "MMXU", (DoDef("A", "WYE"), DoDef("Hz", "MV"),
                                              DoDef("Loop", "LOOP")))),
        do_types=(
            DoType("INC", "INC", (DaDef("stVal", "INT32", "ST"), DaDef("q", "Quality", "ST"),
                                  DaDef("ctlModel", "Enum", "CF", "CtlModel"))),
            DoType("WYE", "WYE", (SdoDef("phsA", "CMV"), SdoDef("phsB", "CMV"),
                                  DaDef("d", "VisString255", "DC"))),
            DoType("CMV", "CMV", (DaDef("cVal", "Struct", "MX", "Vector"),
                                  DaDef("q", "Quality", "MX"), DaDef("t", "Timestamp", "MX"))),
            DoType("MV", "MV", (DaDef("mag", "Struct", "MX", "AV"), DaDef("q", "Quality", "MX"),
                                DaDef("hist", "FLOAT32", "MX", count=4))),
            DoType("LOOP", "SPS", (SdoDef("again", "LOOP"), DaDef("stVal", "BOOLEAN", "ST"))),
        ),
        da_types=(DaType("AV", (DaDef("f", "FLOAT32"),)),
                  DaType("Vector", (DaDef("mag", "Struct", type="AV"),
                                    DaDef("ang", "Struct", type="AV")))),
    )
    ld = LDevice("LD", LogicalNode(LLN0, "", "L0"),
                 (LogicalNode("MMXU", "1", "LM"), LogicalNode("MMXU", "2", "missing")))
    doc = SclDocument(SclHeader("t"), ieds=(Ied("I", (AccessPoint("P", (ld,)),)),),
                      templates=templates)
    return TypeResolver(SclIndex(doc))


def fcda(do: str | None, da: str | None = None, fc: str = "MX", ln: str = "MMXU",
         inst: str = "1") -> Fcda:
    return Fcda(fc=fc, ld_inst="LD", ln_class=ln, ln_inst=None if ln == LLN0 else inst,
                do_name=do, da_name=da)


def shape(node: TypeNode) -> object:
    if not node.children:
        return node.data_type
    return {c.name: shape(c) for c in node.children} if node.data_type == "structure" \
        else [shape(node.children[0])]


def test_attribute_type() -> None:
    assert resolver().fcda_type("I", fcda("A.phsA", "cVal.mag.f")).data_type == "float32"
    node = resolver().fcda_type("I", fcda("Mod", "stVal", fc="ST", ln=LLN0))
    assert (node.b_type, node.data_type) == ("INT32", "integer")


def test_data_object_is_a_structure_of_its_fc_only() -> None:
    node = resolver().fcda_type("I", fcda("A"))
    assert shape(node) == {
        "phsA": {"cVal": {"mag": {"f": "float32"}, "ang": {"f": "float32"}},
                 "q": "bit-string", "t": "utc-time"},
        "phsB": {"cVal": {"mag": {"f": "float32"}, "ang": {"f": "float32"}},
                 "q": "bit-string", "t": "utc-time"}}
    assert shape(resolver().fcda_type("I", fcda("Mod", fc="ST", ln=LLN0))) == {
        "stVal": "integer", "q": "bit-string"}


def test_arrays() -> None:
    assert shape(resolver().fcda_type("I", fcda("Hz", "hist"))) == ["float32"]
    assert resolver().fcda_type("I", fcda("Hz", "hist(2)")).data_type == "float32"


def test_logical_node_level_fcda() -> None:
    assert set(shape(resolver().fcda_type("I", fcda(None))).keys()) == {"A", "Hz"}  # type: ignore[union-attr]


def test_self_containing_type_terminates() -> None:
    assert shape(resolver().fcda_type("I", fcda("Loop", fc="ST"))) == {"stVal": "boolean"}


@pytest.mark.parametrize(("f", "match"), [
    (fcda("Mod", "ctlModel", fc="ST", ln=LLN0), "has FC CF, not ST"),
    (fcda("A", fc="ST"), "no attribute with FC ST"),
    (fcda("Hz", "nope"), "has no DA 'nope'"),
    (fcda("Hz", "mag.x"), "AV has no attribute 'x'"),
    (fcda("Nope"), "has no DO 'Nope'"),
    (fcda("A.phsC"), "has no SDO 'phsC'"),
    (fcda("A", inst="3"), "no LN MMXU3"),
    (fcda("A", inst="2"), "lnType 'missing' is not defined"),
    (Fcda(fc="MX", do_name="A"), "lacks ldInst or lnClass"),
])
def test_unresolvable(f: Fcda, match: str) -> None:
    with pytest.raises(SclError, match=match):
        resolver().fcda_type("I", f)


def test_every_basic_type_of_the_schema_has_a_data_type() -> None:
    schema_btypes = {"BOOLEAN", "INT8", "INT16", "INT24", "INT32", "INT64", "INT128", "INT8U",
                     "INT16U", "INT24U", "INT32U", "FLOAT32", "FLOAT64", "Enum", "Dbpos",
                     "Tcmd", "Quality", "Timestamp", "VisString32", "VisString64",
                     "VisString65", "VisString129", "VisString255", "Octet64", "Unicode255",
                     "Struct", "EntryTime", "Check", "ObjRef", "Currency", "PhyComAddr",
                     "TrgOps", "OptFlds", "SvOptFlds", "LogOptFlds", "EntryID", "Octet6",
                     "Octet16"}
    assert set(DATA_TYPE_OF_BTYPE) == schema_btypes
