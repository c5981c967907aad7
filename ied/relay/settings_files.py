"""A relay's two settings files, read with errors that name the file: its setting groups
from the derived settings (configs/settings.yaml) and the protection section of the grid
description (configs/microgrid.yaml). `ied relay`, `ied fleet`, `ied paper` and the benches
read them alike."""

from __future__ import annotations

from pathlib import Path

import yaml

from ied.errors import UsageError
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings


def load_groups(path: Path, relay: str) -> SettingGroups:
    try:  # libyaml where present: the file holds every relay's selection map
        data = yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except FileNotFoundError:
        raise UsageError(f"{path}: no such settings file (run `ied settings derive`)") from None
    except yaml.YAMLError as exc:
        raise UsageError(f"{path}: not valid YAML ({exc.__class__.__name__})") from None
    relays = (data or {}).get("relays") or {}
    if relay not in relays:
        raise UsageError(f"{path}: no setting groups for {relay}")
    try:
        return SettingGroups.from_dict(relays[relay])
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
