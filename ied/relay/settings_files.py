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
_RELAYS = "relays:\n"


def relay_section(text: str, relay: str) -> dict[str, Any] | None:
    """`relay`'s entry under `relays:`, parsed from its lines alone, where the file is laid
    out as `ied settings derive` writes it (block style, each relay a key two spaces in);
    None for any other layout, which the caller parses whole. Every relay process reads
    this file at start: its own part is 1/40 of the work (about 1 s less per relay here)."""
    start = 0 if text.startswith(_RELAYS) else text.find("\n" + _RELAYS) + 1
    key = text.find(f"\n  {relay}:\n", start)
    if (start == 0 and not text.startswith(_RELAYS)) or key < 0:
        return None
    if _TOP_LEVEL.search(text, start + len(_RELAYS) - 1, key):
        return None  # another top-level key came between: not under relays
    end = _SECTION_END.search(text, key + 1)
    lines = text[key + 1:end.start() + 1 if end else len(text)]
    try:
        data = yaml.load(_RELAYS + lines, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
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
