"""A relay reads its own part of the settings file, and the same groups as from the whole."""

from __future__ import annotations

import functools
import re
from pathlib import Path

import pytest
import yaml

from ied.config_paths import RELAY_SETTINGS
from ied.errors import UsageError
from ied.relay.settings_files import load_groups, relay_section

SHIPPED = RELAY_SETTINGS.find()


def whole(text: str) -> dict[str, dict[str, object]]:
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))["relays"]


@functools.cache
def shipped() -> dict[str, dict[str, object]]:
    return whole(SHIPPED.read_text())


def test_every_shipped_relays_section_is_its_entry_in_the_whole_file() -> None:
    text = SHIPPED.read_text()
    relays = shipped()
    assert len(relays) == 40
    for relay, entry in relays.items():
        assert relay_section(text, relay) == entry, relay


def two_relays(tmp_path: Path, *, flow: bool = False, before: str = "") -> tuple[Path, str]:
    relays = shipped()
    picked = {name: relays[name] for name in ("R12", "R21")}
    text = before + yaml.safe_dump({"relays": picked}, default_flow_style=flow)
    path = tmp_path / "settings.yaml"
    path.write_text(text)
    return path, text


def test_a_file_in_another_layout_is_read_whole_with_the_same_groups(tmp_path: Path) -> None:
    flow, text = two_relays(tmp_path, flow=True)
    assert relay_section(text, "R12") is None
    assert load_groups(flow, "R12") == load_groups(SHIPPED, "R12")


def test_comments_inside_a_section_belong_to_it(tmp_path: Path) -> None:
    _, text = two_relays(tmp_path)
    commented = text.replace("    groups:\n", "# a note at column 0\n    groups:\n\n", 1)
    assert relay_section(commented, "R12") == whole(commented)["R12"]


def test_the_same_key_under_another_top_level_key_is_not_taken(tmp_path: Path) -> None:
    _, text = two_relays(tmp_path)
    decoy = "notes:\n  R12:\n    width_a: -1\n"
    assert relay_section(decoy + text, "R12") is None  # two such keys: the whole file decides
    assert relay_section(text.replace("  R12:\n", "  R12x:\n") + decoy, "R12") is None
    assert relay_section(text.replace("relays:\n", "other:\n") + decoy, "R12") is None


def test_an_alias_to_another_section_falls_back_to_the_whole_file(tmp_path: Path) -> None:
    _, text = two_relays(tmp_path)
    r21 = text.index("  R21:\n")
    assert text.index("  R12:\n") < r21
    anchored = re.sub(r"(?m)^(    width_a:) ", r"\1 &w ", text[:r21], count=1)
    aliased = anchored + re.sub(r"(?m)^(    width_a:) .*$", r"\1 *w", text[r21:], count=1)
    assert relay_section(aliased, "R21") is None
    path = tmp_path / "aliased.yaml"
    path.write_text(aliased)
    assert load_groups(path, "R21").width_a == whole(text)["R12"]["width_a"]


def test_a_missing_relay_or_file_is_a_usage_error(tmp_path: Path) -> None:
    path, _ = two_relays(tmp_path)
    with pytest.raises(UsageError, match="no setting groups for R99"):
        load_groups(path, "R99")
    with pytest.raises(UsageError, match="no such settings file"):
        load_groups(tmp_path / "none.yaml", "R12")


@pytest.mark.parametrize("text", [
    "relays:\n  R12:\n    width_a: 1\nrelays:\n  R12:\n    width_a: 2\n",  # the last counts
    "relays:\n  R12:\n    width_a: 1\n  R12:\n    width_a: 2\n",
    "relays:\n R1:\n  R12:\n   width_a: 1\n",  # relays' keys one space in: R12 is R1's
    "relays:\n  R12:\n    width_a: 1\n---\nrelays: {}\n",  # two documents
    "relays:\n  R12:\n    width_a: 1\n...\n",
], ids=["relays-twice", "key-twice", "one-space-in", "two-documents", "document-end"])
def test_a_layout_it_cannot_vouch_for_is_left_to_the_whole_parse(text: str) -> None:
    assert relay_section(text, "R12") is None
