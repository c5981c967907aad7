from __future__ import annotations

from pathlib import Path

import pytest

from ied.config_paths import SCHEMA
from ied.scl.validate import ERROR, WARNING, Finding, validate_bytes

from .conftest import MICROGRID_SCD, Grid


def test_the_shipped_schema_is_the_iec_files_unmodified(xsd_dir: Path) -> None:
    """The package's copy (for `pip install` users) against the reference copy of
    interop-data/SOURCES.md: the same files, byte for byte, and nothing else but the
    licence and attribution beside them."""
    shipped = SCHEMA.in_checkout
    assert sorted(p.name for p in shipped.iterdir()) == sorted(p.name for p in xsd_dir.iterdir())
    for reference in xsd_dir.iterdir():
        assert (shipped / reference.name).read_bytes() == reference.read_bytes(), reference.name
    notes = shipped.parent
    assert sorted(p.name for p in notes.iterdir()) == ["LICENSE-IEC-CC-EULA.txt", "README.md",
                                                       "SCL2007B4"]
    assert "IEC 61850-6:2009/AMD1:2018" in (notes / "README.md").read_text()


def test_the_package_declares_the_schema_as_package_data() -> None:
    """Every file of ied/scl/schema matches a package-data pattern of pyproject.toml, so a
    wheel carries the whole schema, its licence and its attribution."""
    import tomllib
    repo = Path(__file__).resolve().parents[2]
    patterns = tomllib.loads((repo / "pyproject.toml").read_text())["tool"]["setuptools"][
        "package-data"]["ied.scl"]
    package = repo / "ied" / "scl"
    files = [p for p in (package / "schema").rglob("*") if p.is_file()]
    assert files
    unshipped = [p for p in files if not any(p.relative_to(package).match(g) for g in patterns)]
    assert unshipped == []


def test_generated_scd_has_no_findings(microgrid_xml: bytes, xsd_dir: Path) -> None:
    report = validate_bytes(microgrid_xml, "microgrid.scd", xsd_dir)
    assert report.findings == ()
    assert report.schema_dir == xsd_dir


def test_committed_scd_has_no_findings(xsd_dir: Path) -> None:
    assert validate_bytes(MICROGRID_SCD.read_bytes(), str(MICROGRID_SCD), xsd_dir).findings == ()


def gse_block(xml: bytes, relay: str) -> tuple[int, int]:
    start = xml.index(f'<ConnectedAP iedName="{relay}"'.encode())
    return start, xml.index(b"</ConnectedAP>", start)


def in_gse(xml: bytes, relay: str, old: bytes, new: bytes) -> tuple[bytes, int]:
    """Replace text inside a relay's ConnectedAP; also return the line of its GSE."""
    start, end = gse_block(xml, relay)
    block = xml[start:end]
    assert old in block
    line = xml[: xml.index(b"<GSE", start)].count(b"\n") + 1
    return xml[:start] + block.replace(old, new, 1) + xml[end:], line


def semantic(xml: bytes) -> list[Finding]:
    return list(validate_bytes(xml, "m.scd", None).findings)


@pytest.mark.parametrize(("old", "new", "severity", "check", "match"), [
    (b">1002<", b">1001<", ERROR, "duplicate-appid", "APPID 1001 is also used by R12/PROT"),
    (b">01-0C-CD-01-00-02<", b">01-0C-CD-01-00-01<", ERROR, "duplicate-mac",
     "MAC 01-0C-CD-01-00-01 is also used by R12"),
    (b">00A<", b">FFF<", ERROR, "range", "VLAN-ID FFF is above FFE"),
    (b">1002<", b">4002<", ERROR, "range", "APPID 4002 is outside the GOOSE range"),
    (b">01-0C-CD-01-00-02<", b">00-0C-CD-01-00-02<", ERROR, "range", "is not multicast"),
    (b">01-0C-CD-01-00-02<", b">01-0C-CD-04-00-99<", WARNING, "range",
     "outside the GOOSE range 01-0C-CD-01-00-00..01-0C-CD-01-01-FF"),
    (b'>2</MinTime>', b'>2000</MinTime>', ERROR, "timing", "MinTime is above MaxTime"),
    (b'cbName="gcbStatus"', b'cbName="gcbOther"', ERROR, "dangling-reference",
     "no GSEControl 'gcbOther'"),
])
def test_address_findings(microgrid_xml: bytes, old: bytes, new: bytes, severity: str,
                          check: str, match: str) -> None:
    xml, line = in_gse(microgrid_xml, "R21", old, new)
    hits = [f for f in semantic(xml) if f.check == check]
    assert len(hits) == 1, hits
    (f,) = hits
    assert (f.severity, f.file, f.line, f.element) == (severity, "m.scd", line, f.element)
    assert match in f.message and "R21/PROT/gcb" in f.message
    assert f.element in ("GSE", "P")


def test_missing_dataset_and_dangling_ext_ref(microgrid_xml: bytes, grid: Grid) -> None:
    xml = microgrid_xml.replace(b'<GSEControl desc="relay status" name="gcbStatus" '
                                b'datSet="dsStatus"',
                                b'<GSEControl desc="relay status" name="gcbStatus" '
                                b'datSet="dsLost"', 1)
    findings = semantic(xml)
    missing = [f for f in findings if f.check == "missing-dataset"]
    assert [f.message for f in missing] == [
        "R12/PROT/gcbStatus: data set 'dsLost' does not exist in R12/PROT/LLN0"]
    assert missing[0].element == "GSEControl"
    assert xml.splitlines()[missing[0].line - 1].lstrip().startswith(b"<GSEControl")  # type: ignore[operator]
    # every ExtRef to R12's block now dangles: in R12's neighbours and in the grid IED
    dangling = [f for f in findings if f.check == "dangling-reference"]
    listeners = [r for r, *_ in grid.relays if any("R12" in v for v in grid.roles(r).values())]
    assert len(dangling) == len(listeners) + 1 == 6
    assert all(f.element == "ExtRef" and "R12/gcbStatus does not resolve" in f.message
               for f in dangling)
    assert all(f.severity == ERROR for f in findings)


def test_undefined_types(microgrid_xml: bytes) -> None:
    xml = microgrid_xml.replace(b'lnType="PTOC_Dir"', b'lnType="PTOC_Gone"', 1)
    checks = {(f.check, f.element) for f in semantic(xml)}
    assert ("type", "LN") in checks and ("type", "FCDA") in checks


def test_schema_findings_have_lines_and_elements(microgrid_xml: bytes, xsd_dir: Path) -> None:
    xml = microgrid_xml.replace(b'srcLNClass="LLN0"', b'srcLNClass="LLN0" srcLNInst=""', 1)
    report = validate_bytes(xml, "m.scd", xsd_dir)
    (f,) = report.findings
    assert (f.check, f.element, f.severity) == ("schema", "ExtRef", ERROR)
    assert "srcLNInst" in f.message
    assert b'srcLNInst=""' in xml.splitlines()[f.line - 1]  # type: ignore[operator]
    assert str(f).startswith(f"m.scd:{f.line}: error: <ExtRef> ")


SED_2007B4 = (Path(__file__).parent / "fixtures" / "sed-external-extref.scd").read_bytes()


def test_an_older_editions_missing_release_is_an_edition_difference(xsd_dir: Path) -> None:
    """A 2007 revision B file has no `release`; the 2007B4 schema requires one. With no
    2007B schema at hand that is a warning, and the report says which schema it used."""
    xml = SED_2007B4.replace(b' release="4"', b"")
    report = validate_bytes(xml, "b.scd", xsd_dir)
    assert (report.file_edition, report.schema_edition) == ("2007B", "2007B4")
    assert "a finding may be an edition difference" in report.note
    edition = [f for f in report.findings if f.check == "edition"]
    assert len(edition) == 1 and edition[0].severity == WARNING
    assert "'release' is required" in edition[0].message
    assert report.errors == ()
    same = validate_bytes(SED_2007B4, "b4.scd", xsd_dir)
    assert same.note == "" and not [f for f in same.findings if f.check == "edition"]


def test_the_schema_of_the_files_edition_is_chosen(xsd_dir: Path, tmp_path: Path) -> None:
    """Beside the given schema folder, a folder whose SCL.xsd states the file's edition
    wins."""
    for edition in ("2007B4", "2007B"):
        folder = tmp_path / f"SCL{edition}"
        folder.mkdir()
        for xsd in xsd_dir.glob("*.xsd"):
            text = xsd.read_text(encoding="utf-8")
            if xsd.name == "SCL.xsd":
                text = text.replace('version="2007B4"', f'version="{edition}"', 1)
            (folder / xsd.name).write_text(text, encoding="utf-8")
    report = validate_bytes(SED_2007B4.replace(b' release="4"', b""), "b.scd",
                            tmp_path / "SCL2007B4")
    assert report.schema_dir == tmp_path / "SCL2007B"
    assert (report.file_edition, report.schema_edition, report.note) == ("2007B", "2007B", "")
