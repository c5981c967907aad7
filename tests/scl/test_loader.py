from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from ied.scl.errors import SclError
from ied.scl.loader import load, loads

from .conftest import interop_files

NS = {"s": "http://www.iec.ch/61850/2003/SCL"}

MINIMAL = """<?xml version="1.0"?>
<SCL xmlns="http://www.iec.ch/61850/2003/SCL" xmlns:v="urn:vendor" {root}>
  <Header id="t"/>
  <Communication>
    <SubNetwork name="N">
      <ConnectedAP iedName="A" apName="AP1">
        <GSE ldInst="LD" cbName="gcb">
          <Address>{address}</Address>
          <MinTime unit="s" multiplier="m">4</MinTime><MaxTime>2000</MaxTime>
        </GSE>
      </ConnectedAP>
    </SubNetwork>
  </Communication>
  <IED name="A">
    <Private type="vendor"><v:Thing x="1"/></Private>
    <v:Extension/>
    <AccessPoint name="AP1"><Server><Authentication/>
      <LDevice inst="LD">
        <LN0 lnClass="LLN0" inst="" lnType="T0">
          <DataSet name="ds"><FCDA ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind1"
            daName="stVal" fc="ST"/></DataSet>
          <GSEControl {gcb}/>
        </LN0>
        <LN lnClass="GGIO" inst="1" lnType="TG"/>
      </LDevice>
    </Server></AccessPoint>
  </IED>
</SCL>
"""
GOOD_ADDRESS = ('<P type="MAC-Address">01-0c-cd-01-00-2a</P><P type="APPID">3fFf</P>'
                '<P type="VLAN-ID">00A</P><P type="VLAN-PRIORITY">5</P><P type="IP">1.2.3.4</P>')
GOOD_GCB = 'name="gcb" appID="goose-id" datSet="ds" confRev="7"'


def minimal(root: str = 'version="2007" revision="B" release="4"',
            address: str = GOOD_ADDRESS, gcb: str = GOOD_GCB) -> bytes:
    return MINIMAL.format(root=root, address=address, gcb=gcb).encode()


def test_reads_addresses_as_the_standard_writes_them() -> None:
    doc = loads(minimal())
    gse = doc.communication.subnetworks[0].connected_aps[0].gses[0]  # type: ignore[union-attr]
    assert gse.address is not None
    assert gse.address.mac == bytes.fromhex("010CCD01002A")
    assert gse.address.appid == 0x3FFF
    assert gse.address.vlan_id == 10
    assert gse.address.vlan_priority == 5
    assert gse.address.other == (("IP", "1.2.3.4"),)
    assert (gse.min_time, gse.max_time) == (0.004, 2.0)
    gcb = doc.ieds[0].access_points[0].ldevices[0].ln0.gse_controls[0]
    assert (gcb.name, gcb.app_id, gcb.dat_set, gcb.conf_rev) == ("gcb", "goose-id", "ds", 7)


@pytest.mark.parametrize(("root", "edition"), [
    ("", "2003"), ('version="2007" revision="B"', "2007B"),
    ('version="2007" revision="B" release="4"', "2007B4"),
])
def test_editions(root: str, edition: str) -> None:
    assert loads(minimal(root=root)).edition == edition


def test_vendor_namespaces_and_private_elements_are_ignored() -> None:
    doc = loads(minimal())
    assert [ied.name for ied in doc.ieds] == ["A"]
    assert doc.ieds[0].access_points[0].ldevices[0].lns[0].name == "GGIO1"


def test_substation_only_file_loads() -> None:
    ssd = (b'<SCL xmlns="http://www.iec.ch/61850/2003/SCL" version="2007" revision="B" '
           b'release="4"><Header id="ssd"/><Substation name="S1"><VoltageLevel name="E1">'
           b'<Bay name="Q1"/></VoltageLevel></Substation></SCL>')
    doc = loads(ssd, "plant.ssd")
    assert (doc.ieds, doc.communication, doc.templates, doc.source) == (
        (), None, None, "plant.ssd")


def test_file_without_namespace_loads() -> None:
    data = minimal().replace(b' xmlns="http://www.iec.ch/61850/2003/SCL"', b"")
    assert loads(data).ieds[0].name == "A"


def line_of(data: bytes, needle: bytes) -> int:
    return data[: data.index(needle)].count(b"\n") + 1


@pytest.mark.parametrize(("address", "needle", "match"), [
    ('<P type="APPID">0x10</P>', b'type="APPID"', "APPID.*not hexadecimal"),
    ('<P type="VLAN-ID">G01</P>', b'type="VLAN-ID"', "VLAN-ID.*not hexadecimal"),
    ('<P type="MAC-Address">01:0C:CD:01:00:01</P>', b"MAC-Address", "MAC-Address"),
    ('<P type="VLAN-PRIORITY">high</P>', b"VLAN-PRIORITY", "not a decimal"),
    ('<P type="APPID">0001</P><P type="APPID">0002</P>', b'type="APPID">0002',
     "second P"),
    ("<P>0001</P>", b"<P>0001", "missing required attribute 'type'"),
])
def test_bad_fields_name_file_line_and_element(address: str, needle: bytes,
                                               match: str) -> None:
    data = minimal(address=address)
    with pytest.raises(SclError, match=match) as info:
        loads(data, source="x.scd")
    assert info.value.file == "x.scd"
    assert info.value.line == line_of(data, needle)
    assert info.value.element == "P"
    assert str(info.value).startswith(f"x.scd:{info.value.line}: <P> ")


@pytest.mark.parametrize(("gcb", "attribute"), [
    ('appID="x" datSet="ds"', "name"), ('name="gcb" datSet="ds"', "appID"),
])
def test_missing_required_attribute(gcb: str, attribute: str) -> None:
    data = minimal(gcb=gcb)
    with pytest.raises(SclError, match=f"missing required attribute '{attribute}'") as info:
        loads(data)
    assert info.value.line == line_of(data, b"<GSEControl")
    assert info.value.element == "GSEControl"


def test_bad_number_attribute() -> None:
    with pytest.raises(SclError, match="confRev"):
        loads(minimal(gcb='name="gcb" appID="x" confRev="one"'))


@pytest.mark.parametrize(("data", "match"), [
    (b"<SCL><Header id='x'>", "not well-formed XML"),
    (b"not xml at all", "not well-formed XML"),
    (b"<IED name='x'/>", "root element is <IED>"),
    (b"<SCL xmlns='urn:other'><Header id='x'/></SCL>", "not the SCL namespace"),
    (b"<SCL xmlns='http://www.iec.ch/61850/2003/SCL'/>", "missing <Header>"),
])
def test_not_scl(data: bytes, match: str) -> None:
    with pytest.raises(SclError, match=match):
        loads(data)


def test_external_entities_are_refused_not_read() -> None:
    data = (b'<?xml version="1.0"?><!DOCTYPE SCL [<!ENTITY e SYSTEM "file:///etc/passwd">]>'
            b'<SCL xmlns="http://www.iec.ch/61850/2003/SCL"><Header id="&e;"/></SCL>')
    with pytest.raises(SclError, match="external entity"):
        loads(data)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(SclError, match="cannot read"):
        load(tmp_path / "nope.scd")


@pytest.mark.parametrize("path", interop_files(), ids=lambda p: p.name)
def test_every_interop_file_loads(path: Path) -> None:
    doc = load(path)
    tree = ET.parse(path).getroot()
    assert [i.name for i in doc.ieds] == [i.get("name") for i in tree.findall("s:IED", NS)]
    ext_refs = sum(len(ln.inputs) for ied in doc.ieds for ap in ied.access_points
                   for ld in ap.ldevices for ln in ld.all_lns)
    assert ext_refs == len(tree.findall(".//s:IED//s:Inputs/s:ExtRef", NS))
    gses = [(ap.ied_name, g.ld_inst, g.cb_name) for sn in doc.communication.subnetworks
            for ap in sn.connected_aps for g in ap.gses]  # type: ignore[union-attr]
    assert gses == [(ap.get("iedName"), g.get("ldInst"), g.get("cbName"))
                    for ap in tree.iter(f"{{{NS['s']}}}ConnectedAP")
                    for g in ap.findall("s:GSE", NS)]
