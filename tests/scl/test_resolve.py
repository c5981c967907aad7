from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from ied.goose.stream import GooseStreamConfig
from ied.relay.wiring import relay_wiring
from ied.scl.errors import SclError
from ied.scl.loader import load, loads
from ied.scl.model import SclDocument
from ied.scl.resolve import IedConfiguration, resolve_all, resolve_ied
from ied.scl.roles import NEIGHBOUR_ROLES
from ied.sv.stream import SvStreamConfig

from .conftest import Grid


@pytest.fixture(scope="module")
def configs(microgrid: SclDocument) -> dict[str, IedConfiguration]:
    return {c.name: c for c in resolve_all(microgrid)}


def test_r12_listens_to_exactly_its_neighbours_in_their_roles(
        configs: dict[str, IedConfiguration]) -> None:
    r12 = configs["R12"]
    roles = {role: [s.publisher for s in r12.by_role(role)] for role in NEIGHBOUR_ROLES}
    assert roles == {"opposite_adjacent": ["R21"],
                     "downstream_same": ["R23", "R24", "R25"],
                     "downstream_opposite": ["R32", "R42", "R52"]}
    n = r12.neighbours()
    assert list(zip(n.downstream_same, n.downstream_opposite, strict=True)) == [
        ("R23", "R32"), ("R24", "R42"), ("R25", "R52")]
    publishers = {s.publisher for s in r12.subscriptions}
    assert publishers == {"R21", "R23", "R24", "R25", "R32", "R42", "R52", "GRID", "MU1"}
    assert [s.gocb_ref for s in r12.goose_streams()] == [
        "GRIDSTATE/LLN0$GO$gcbGrid",
        *(f"{r}PROT/LLN0$GO$gcbStatus" for r in ("R21", "R23", "R24", "R25", "R32", "R42",
                                                 "R52"))]
    assert [s.sv_id for s in r12.sv_streams()] == ["MU1MU/smvMeas"]


def test_every_relay_reads_its_roles_from_scl(configs: dict[str, IedConfiguration],
                                              grid: Grid) -> None:
    for relay, *_ in grid.relays:
        c = configs[relay]
        got = {role: {s.publisher for s in c.by_role(role)} for role in NEIGHBOUR_ROLES}
        assert got == grid.roles(relay), relay
        for s in (*c.by_role("downstream_same"), *c.by_role("downstream_opposite")):
            assert s.tag("line") in {name for name, *_ in grid.lines}
        for s in c.by_role("opposite_adjacent"):
            pub = s.publication
            assert pub.members[s.positions[0].entry].ref == f"{s.publisher}PROT/PTOC1.Str.general"
            assert s.positions[0].type.data_type == "boolean"


def test_relay_status_stream(configs: dict[str, IedConfiguration],
                             microgrid_config: dict[str, Any], grid: Grid) -> None:
    goose = microgrid_config["communication"]["goose"]
    mac_base = int(goose["mac_base"].replace("-", ""), 16)
    for n, (relay, *_) in enumerate(grid.relays, 1):
        (pub,) = configs[relay].goose
        assert pub.stream == GooseStreamConfig(
            dst_mac=(mac_base + n).to_bytes(6, "big"), appid=goose["appid_base"] + n,
            gocb_ref=f"{relay}PROT/LLN0$GO$gcbStatus", dat_set=f"{relay}PROT/LLN0$dsStatus",
            conf_rev=goose["conf_rev"], go_id=f"{relay}PROT/gcbStatus",
            vlan_id=goose["vlan_id"], vlan_priority=goose["vlan_priority"],
            min_time=goose["min_time_ms"] / 1000, max_time=goose["max_time_ms"] / 1000,
            num_entries=5,
            member_types=("boolean", "integer", "boolean", "integer", "integer"))
        assert [m.ref.split("/", 1)[1] for m in pub.members] == [
            "PTOC1.Str.general", "PTOC1.Str.dirGeneral", "PTOC1.Op.general",
            "GGIO1.IntIn1.stVal", "LLN0.Health.stVal"]


def test_grid_condition_order(configs: dict[str, IedConfiguration], grid: Grid) -> None:
    (pub,) = configs["GRID"].goose
    names = [r for r, *_ in grid.relays] + grid.sources
    assert pub.stream is not None and pub.stream.num_entries == len(names) == 45
    assert set(pub.stream.member_types) == {"boolean"}
    prefixes = [("BRK_" if n.startswith("R") else "SRC_") + n for n in names]
    assert [m.ref for m in pub.members] == [f"GRIDSTATE/{p}GGIO1.Ind1.stVal" for p in prefixes]
    for relay, *_ in grid.relays:
        subs = configs[relay].by_role("grid_condition")
        assert [s.positions[0].entry for s in subs] == list(range(45))
        assert [s.tag("relay") or s.tag("source") for s in subs] == names
    trips = configs["GRID"].by_role("trip")
    assert [s.publisher for s in trips] == [r for r, *_ in grid.relays]
    assert all(pub.members[s.positions[0].entry].ref.endswith("PTOC1.Op.general")
               for s in trips for pub in [s.publication])


def test_each_relay_finds_its_own_current_channel(configs: dict[str, IedConfiguration],
                                                  grid: Grid,
                                                  microgrid_config: dict[str, Any]) -> None:
    sv = microgrid_config["communication"]["sampled_values"]
    for relay, _, bus, _ in grid.relays:
        current, quality = configs[relay].by_role("measurement")
        pub = current.publication
        assert pub.ied_name == f"MU{grid.number[bus]}"
        stream = pub.stream
        assert isinstance(stream, SvStreamConfig)
        assert stream.num_channels == len(grid.at(bus))
        assert (stream.smp_rate, stream.vlan_id) == (sv["smp_rate"], sv["vlan_id"])
        assert stream.appid == sv["appid_base"] + grid.number[bus]
        channel = grid.at(bus).index(relay)
        assert pub.channel(current.positions[0].entry) == channel  # type: ignore[union-attr]
        assert pub.channel(quality.positions[0].entry) == channel  # type: ignore[union-attr]
        assert current.positions[0].type.b_type == "INT32"
        assert quality.positions[0].type.b_type == "Quality"


def edit(xml: bytes, old: bytes, new: bytes) -> bytes:
    assert old in xml
    return xml.replace(old, new, 1)


R21_PICKUP = (b'iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" '
              b'daName="general"')


@pytest.mark.parametrize(("old", "new", "reason"), [
    (b'srcCBName="gcbStatus"/>', b'srcCBName="gcbNope"/>', "has no GOOSE control block"),
    (R21_PICKUP, R21_PICKUP.replace(b'"general"', b'"neutral"'), "is not in data set"),
    (R21_PICKUP, R21_PICKUP.replace(b"R21", b"R99"), "IED 'R99' is not in this file"),
    (R21_PICKUP, R21_PICKUP.replace(b'lnInst="1"', b'lnInst="7"'),
     "PTOC7 does not exist in this file"),
])
def test_dangling_references_are_unbound_and_a_relay_refuses_them(
        microgrid_xml: bytes, old: bytes, new: bytes, reason: str) -> None:
    """One unresolvable ExtRef does not refuse the file (an SED or partial SCD names IEDs
    that are elsewhere): it is listed as unbound, at its line. The relay daemon, which would
    miss a neighbour, does not start on it."""
    start = microgrid_xml.index(b'<IED name="R12"')
    xml = microgrid_xml[:start] + edit(microgrid_xml[start:], old, new)
    config = resolve_ied(loads(xml, "g.scd"), "R12")
    (unbound,) = [u for u in config.unbound if reason in u.reason]
    assert xml.splitlines()[unbound.ext_ref.line - 1].strip().startswith(b"<ExtRef")  # type: ignore[operator]
    with pytest.raises(SclError, match=reason):
        relay_wiring(config)


def test_missing_dataset_is_an_issue_of_its_block(microgrid_xml: bytes) -> None:
    xml = edit(microgrid_xml, b'datSet="dsStatus"', b'datSet="dsGone"')
    config = resolve_ied(loads(xml), "R12")
    (status, *_) = config.goose
    assert status.stream is None
    assert any("names data set 'dsGone'" in issue for issue in status.issues)


def test_unknown_ied() -> None:
    with pytest.raises(SclError, match="no IED 'X'"):
        resolve_ied(loads(b'<SCL xmlns="http://www.iec.ch/61850/2003/SCL"><Header id=""/>'
                          b'</SCL>'), "X")


PAIR = """<SCL xmlns="http://www.iec.ch/61850/2003/SCL" version="2007" revision="B" release="4">
<Header id="pair"/>
<Communication><SubNetwork name="N"><ConnectedAP iedName="PUB" apName="AP">
  <GSE ldInst="LD" cbName="gcb"><Address>{gse}</Address></GSE>
  <SMV ldInst="LD" cbName="svcb"><Address><P type="MAC-Address">01-0C-CD-04-00-01</P>
    <P type="APPID">4001</P></Address></SMV>
</ConnectedAP></SubNetwork></Communication>
<IED name="PUB"><AccessPoint name="AP"><Server><Authentication/><LDevice inst="LD">
  <LN0 lnClass="LLN0" inst="" lnType="L0">
    <DataSet name="ds"><FCDA ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind1" fc="ST"/>
      <FCDA ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind2" daName="stVal" fc="ST"/>
    </DataSet>
    <DataSet name="sv"><FCDA ldInst="LD" lnClass="GGIO" lnInst="1" doName="AnIn1" fc="MX"/>
    </DataSet>
    <GSEControl name="gcb" appID="app" datSet="ds"/>
    <SampledValueControl name="svcb" smvID="sid" datSet="sv" smpRate="{rate}" smpMod="{mod}"
      nofASDU="2"><SmvOpts/></SampledValueControl>
  </LN0>
  <LN lnClass="GGIO" inst="1" lnType="G"/>
</LDevice></Server></AccessPoint></IED>
<IED name="SUB"><AccessPoint name="AP"><Server><Authentication/><LDevice inst="LD">
  <LN0 lnClass="LLN0" inst="" lnType="L0"><Inputs>
    <ExtRef iedName="PUB" ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind1" daName="q"/>
    <ExtRef iedName="PUB" ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind2"/>
    <ExtRef iedName="PUB" ldInst="LD" lnClass="GGIO" lnInst="1" doName="AnIn1"
      daName="mag.f" serviceType="SMV"/>
    <ExtRef iedName="PUB" ldInst="LD" lnClass="GGIO" lnInst="1" doName="Ind3"/>
    <ExtRef intAddr="later"/>
  </Inputs></LN0>
</LDevice></Server></AccessPoint></IED>
<DataTypeTemplates>
  <LNodeType id="L0" lnClass="LLN0"><DO name="Beh" type="INS"/></LNodeType>
  <LNodeType id="G" lnClass="GGIO"><DO name="Ind1" type="SPS"/><DO name="Ind2" type="SPS"/>
    <DO name="Ind3" type="SPS"/><DO name="AnIn1" type="MV"/></LNodeType>
  <DOType id="INS" cdc="INS"><DA name="stVal" bType="INT32" fc="ST"/></DOType>
  <DOType id="SPS" cdc="SPS"><DA name="stVal" bType="BOOLEAN" fc="ST"/>
    <DA name="q" bType="Quality" fc="ST"/><DA name="t" bType="Timestamp" fc="ST"/></DOType>
  <DOType id="MV" cdc="MV"><DA name="mag" bType="Struct" type="AV" fc="MX"/>
    <DA name="q" bType="Quality" fc="MX"/></DOType>
  <DAType id="AV"><BDA name="f" bType="FLOAT32"/></DAType>
</DataTypeTemplates></SCL>"""
TAGGED = ('<P type="MAC-Address">01-0C-CD-01-00-01</P><P type="APPID">0001</P>'
          '<P type="VLAN-ID">005</P><P type="VLAN-PRIORITY">6</P>')


def pair(gse: str = TAGGED, rate: int = 80, mod: str = "SmpPerPeriod") -> SclDocument:
    return loads(PAIR.format(gse=gse, rate=rate, mod=mod).encode())


def test_edition_1_binding_finds_the_block_by_its_data_set() -> None:
    c = resolve_ied(pair(), "SUB")
    q, ind2, sv = c.subscriptions
    assert q.publication.cb_ref == "PUBLD/LLN0$GO$gcb"
    assert [(p.entry, p.path, p.type.name) for p in q.positions] == [(0, (1,), "q")]
    assert [(p.entry, p.path) for p in ind2.positions] == [(1, ())]
    assert sv.service == "SMV" and [(p.entry, p.path) for p in sv.positions] == [(0, (0, 0))]
    assert sv.positions[0].type.data_type == "float32"
    assert [u.reason.split(":")[0] for u in c.unbound] == [
        "not in any GOOSE or SV data set of PUB (a Report or Poll input)", "no iedName"]


@pytest.mark.parametrize(("gse", "vlan_id", "priority"), [
    (TAGGED, 5, 6),
    ('<P type="MAC-Address">01-0C-CD-01-00-01</P><P type="APPID">0001</P>', None, 4),
    ('<P type="MAC-Address">01-0C-CD-01-00-01</P><P type="APPID">0001</P>'
     '<P type="VLAN-PRIORITY">3</P>', 0, 3),
])
def test_vlan_tagging_from_the_address(gse: str, vlan_id: int | None, priority: int) -> None:
    (pub,) = resolve_ied(pair(gse), "PUB").goose
    assert pub.stream is not None
    assert (pub.stream.vlan_id, pub.stream.vlan_priority) == (vlan_id, priority)
    assert pub.stream.member_types == ("structure", "boolean")
    assert (pub.stream.min_time, pub.stream.max_time) == (0.002, 1.0)  # contract defaults


@pytest.mark.parametrize(("rate", "mod", "frequency", "expected"), [
    (80, "SmpPerPeriod", 50.0, 4000), (80, "SmpPerPeriod", 60.0, 4800),
    (4800, "SmpPerSec", 50.0, 4800),
])
def test_sample_rate_per_second(rate: int, mod: str, frequency: float, expected: int) -> None:
    from ied.scl.resolve import Resolver
    (pub,) = Resolver(pair(rate=rate, mod=mod), nominal_frequency=frequency).ied("PUB").sv
    assert pub.stream is not None
    assert (pub.stream.smp_rate, pub.stream.no_asdu, pub.stream.num_channels) == (expected, 2, 1)


def test_block_without_address_is_reported_not_published() -> None:
    (pub,) = resolve_ied(pair('<P type="MAC-Address">01-0C-CD-01-00-01</P>'), "PUB").goose
    assert pub.stream is None
    assert pub.issues == ("GSE Address has no APPID",)


def test_unpaired_downstream_relays_are_refused(microgrid_xml: bytes) -> None:
    xml = edit(microgrid_xml, b"role=downstream_opposite;line=L23",
               b"role=downstream_opposite;line=L99")
    with pytest.raises(SclError, match="do not pair up"):
        resolve_ied(loads(xml), "R12").neighbours()


SECURED = Path(__file__).parent / "fixtures" / "secured-control-blocks.scd"


def test_secure_control_blocks_require_a_tag_on_both_sides() -> None:
    """securityEnable Signature or SignatureAndEncryption: the stream config requires IEC
    62351-6 authentication, for the publisher and for the subscriber that binds to it."""
    doc = load(SECURED)
    publisher = resolve_ied(doc, "PUB")
    required = {p.cb_ref: p.stream.security_required for p in (*publisher.goose, *publisher.sv)
                if p.stream is not None}
    assert required == {"PUBLD/LLN0$GO$gcbSigned": True, "PUBLD/LLN0$GO$gcbPlain": False,
                        "PUBLD/LLN0$MS$svcbSigned": True}
    subscriber = resolve_ied(doc, "SUB")
    assert [(s.publication.cb_ref, s.stream.security_required) for s in subscriber.subscriptions
            if s.stream is not None] == [("PUBLD/LLN0$GO$gcbSigned", True),
                                         ("PUBLD/LLN0$GO$gcbPlain", False),
                                         ("PUBLD/LLN0$MS$svcbSigned", True)]
