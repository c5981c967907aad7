"""The grid description every grid test reads: the project's own configs/microgrid.yaml."""

from __future__ import annotations

import pytest

from ied.grid.topology import Grid, load_grid


@pytest.fixture(scope="session")
def grid() -> Grid:
    return load_grid()
