"""A relay's two settings files, read with errors that name the file: its setting groups
from the derived settings (configs/settings.yaml) and the protection section of the grid
description (configs/microgrid.yaml). `ied relay`, `ied fleet`, `ied paper` and the benches
read them alike."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from ied.errors import UsageError
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings

# In block-style YAML, a relay's mapping under `relays:` ends at the next line with content
# two spaces in or less (comments and blank lines belong to it); a top-level key is at 0.
_SECTION_END = re.compile(r"\n {0,2}[^ \n#]")
_TOP_LEVEL = re.compile(r"\n[^ \n#]")
_RELAYS = re.compile(r"^relays:\n", re.MULTILINE)
_DOCUMENT_MARKER = re.compile(r"^(?:---|\.\.\.)", re.MULTILINE)
_TWO_SPACES_IN = re.compile(r"(?:[ ]*(?:#[^\n]*)?\n)*  [^ \n#]")  # past blanks and comments


def relay_section(text: str, relay: str) -> dict[str, Any] | None:
    """`relay`'s entry under `relays:`, parsed from its lines alone, where the file is laid
    out as `ied settings derive` writes it: one document, block style, one `relays:` at the
    top level, each relay a key two spaces in, once. None for any other layout, which the
    caller parses whole. Every relay process reads this file at start: its own part is 1/40
    of the work (about 1 s less per relay here). What it does not read, it does not check:
    a relay whose own part is sound starts though another relay's part is broken (that one
    does not start)."""
    heads = [m.end() for m in _RELAYS.finditer(text)]
    keys = [m.start() for m in re.finditer(rf"^  {re.escape(relay)}:\n", text, re.MULTILINE)]
    if len(heads) != 1 or len(keys) != 1 or _DOCUMENT_MARKER.search(text):
        return None
    (body,), (key,) = heads, keys
    if key < body or not _TWO_SPACES_IN.match(text, body) or _TOP_LEVEL.search(text, body - 1,
                                                                               key):
        return None  # relays' keys are not two spaces in, or the key is not under relays
    end = _SECTION_END.search(text, key)
    lines = text[key:end.start() + 1 if end else len(text)]
    try:
        data = yaml.load("relays:\n" + lines, Loader=getattr(yaml, "CSafeLoader",
                                                             yaml.SafeLoader))
    except yaml.YAMLError:  # e.g. an alias whose anchor is elsewhere: read the whole file
        return None
    if not (isinstance(data, dict) and isinstance(data.get("relays"), dict)
            and list(data["relays"]) == [relay]):
        return None
    return data["relays"][relay]


def load_groups(path: Path, relay: str) -> SettingGroups:
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise UsageError(f"{path}: no such settings file (run `ied settings derive`)") from None
    section = relay_section(text, relay)
    if section is None:
        try:  # libyaml where present: the file holds every relay's selection map
            data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        except yaml.YAMLError as exc:
            raise UsageError(f"{path}: not valid YAML ({exc.__class__.__name__})") from None
        relays = (data or {}).get("relays") or {}
        if relay not in relays:
            raise UsageError(f"{path}: no setting groups for {relay}")
        section = relays[relay]
    try:
        return SettingGroups.from_dict(section)
    except ValueError as exc:
        raise UsageError(f"{path}: {exc}") from None


def load_protection(path: Path) -> ProtectionSettings:
    try:
        data = yaml.safe_load(path.read_text())
        return ProtectionSettings.from_mapping(data["protection"])
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file") from None
    except (yaml.YAMLError, KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"{path}: protection section unusable: {exc}") from None
