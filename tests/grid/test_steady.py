from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import yaml

from ied.config_paths import GRID_DESCRIPTION
from ied.grid.circuit import Switching, build_network
from ied.grid.converters import Converters
from ied.grid.steady import OperatingPointError, operating_point
from ied.grid.topology import Grid, grid_from_mapping

NORMAL = Switching()


def _solve(grid: Grid, switching: Switching = NORMAL):  # type: ignore[no-untyped-def]
    conv = Converters(grid, 1.0 / grid.model.steps_per_second)
    net = build_network(grid, conv, switching)
    enabled = np.array([n not in switching.sources_out for n in conv.names])
    x, currents = operating_point(net, conv, enabled)
    return conv, net, x, currents


def test_held_nodes_sit_at_their_reference(grid: Grid) -> None:
    _, net, x, _ = _solve(grid)
    assert x[net.node_labels.index("B1+")] == pytest.approx(750.0)
    assert x[net.node_labels.index("B7-")] == pytest.approx(-190.0)


def test_kirchhoff_holds_at_every_node(grid: Grid) -> None:
    _, net, x, currents = _solve(grid)
    v = x[: net.n_nodes]
    residual = net.dc_conductance() @ v - net.injection @ currents
    assert np.abs(residual).max() < 1e-6


def test_pv_delivers_its_mpp_power(grid: Grid) -> None:
    conv, _, x, currents = _solve(grid)
    s3 = conv.conv == conv.names.index("S3")
    assert x[conv.node[s3]] @ currents[s3] == pytest.approx(400e3, rel=1e-9)


def test_islanded_generator_curtails_instead_of_running_away(grid: Grid) -> None:
    _, net, x, _ = _solve(grid, Switching(open_breakers=frozenset({"R78", "R87"})))
    v8 = x[net.node_labels.index("B8+")] / 190.0
    lo, hi = grid.model.converters["generator_converter"].ov_curtail_pu or (0.0, 0.0)
    assert lo < v8 <= hi


def test_a_slack_too_small_for_the_load_has_no_operating_point() -> None:
    data: dict[str, Any] = yaml.safe_load(GRID_DESCRIPTION.find().read_text())
    data["sources"]["S1"]["current_limit_pu"] = 0.01
    data["model"]["converters"]["pv_boost"]["power_pu"] = 0.1  # S1 must carry the load
    grid = grid_from_mapping(data)
    with pytest.raises(OperatingPointError, match="S1"):
        _solve(grid)
