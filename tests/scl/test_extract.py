from __future__ import annotations

from pathlib import Path

import pytest

from ied.scl.errors import SclError
from ied.scl.extract import extract
from ied.scl.loader import load, loads
from ied.scl.model import SclDocument
from ied.scl.resolve import IedConfiguration, resolve_all, resolve_ied
from ied.scl.validate import validate_bytes
from ied.scl.writer import to_xml

from .conftest import interop_files


def essence(c: IedConfiguration) -> object:
    """What a publisher and a subscriber are configured with."""
    return ([p.stream for p in (*c.goose, *c.sv)],
            [(s.ext_ref, s.publication.stream, s.positions, s.tags) for s in c.subscriptions],
            [u.ext_ref for u in c.unbound])


def test_every_cid_validates_and_resolves_like_the_scd(microgrid: SclDocument,
                                                       xsd_dir: Path) -> None:
    in_scd = {c.name: essence(c) for c in resolve_all(microgrid)}
    for ied in microgrid.ieds:
        xml = to_xml(extract(microgrid, ied.name))
        report = validate_bytes(xml, f"{ied.name}.cid", xsd_dir)
        assert report.findings == (), (ied.name, report.findings[:3])
        cid = loads(xml)
        assert essence(resolve_ied(cid, ied.name)) == in_scd[ied.name]


def test_r12_cid_holds_only_what_r12_needs(microgrid: SclDocument) -> None:
    cid = extract(microgrid, "R12")
    assert [i.name for i in cid.ieds] == ["R12", "R21", "R23", "R32", "R24", "R42", "R25",
                                          "R52", "GRID", "MU1"]
    assert cid.ied("R12") == microgrid.ied("R12")
    r21 = cid.ied("R21")
    assert r21 is not None
    (ld,) = r21.access_points[0].ldevices
    assert [ln.name for ln in ld.all_lns] == ["LLN0", "PTOC1", "GGIO1"]
    assert all(not ln.inputs and not ln.dois for ln in ld.all_lns)
    aps = cid.communication.subnetworks[0].connected_aps  # type: ignore[union-attr]
    assert [ap.ied_name for ap in aps] == [i.name for i in cid.ieds]


def test_templates_are_pruned_to_what_is_used(microgrid: SclDocument) -> None:
    cid = extract(microgrid, "MU4")
    assert [i.name for i in cid.ieds] == ["MU4"]
    t = cid.templates
    assert t is not None
    assert [x.id for x in t.lnode_types] == ["LLN0_Std", "LPHD_Std", "TCTR_mA"]
    assert [x.id for x in t.da_types] == ["AnalogueValue_i", "ScaledValueConfig_mA"]
    assert "IdmtCurveKind" not in {x.id for x in t.enum_types}


@pytest.mark.parametrize("path", interop_files(), ids=lambda p: p.name)
def test_interop_cids_resolve_like_their_source(path: Path) -> None:
    doc = load(path)
    for ied in doc.ieds:
        cid = loads(to_xml(extract(doc, ied.name)))
        assert essence(resolve_ied(cid, ied.name)) == essence(resolve_ied(doc, ied.name))


def test_unknown_ied(microgrid: SclDocument) -> None:
    with pytest.raises(SclError, match="no IED 'R99'"):
        extract(microgrid, "R99")
