from __future__ import annotations

import pytest

from ied.scl.loader import load
from ied.scl.model import SclDocument
from tests.relay.peers import SCD


@pytest.fixture(scope="session")
def scd() -> SclDocument:
    return load(SCD)
