import math
import re

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from ied.protection.groups import (
    GridCondition,
    SettingGroups,
    derive_setting_groups,
    group_width,
    min_fault_table,
    to_step,
)
from tests.protection.protection_paper import PAPER, R12_TABLE, REPO, r12_groups

RULES = PAPER["relay_rules"]
HIGHEST = max(R12_TABLE.values())


def cell(line: str, source: str) -> GridCondition:
    return GridCondition.of((line,), () if source == "none" else (source,))


def test_table_iii_is_read_without_nd_cells() -> None:
    rows = PAPER["R12_min_fault_current_a"]["rows"]
    assert len(R12_TABLE) == sum(v is not None for r in rows.values() for v in r) == 114
    assert R12_TABLE[cell("L23", "S3")] == 881.5
    assert not any("L12" in c.lines_out for c in R12_TABLE)


def test_r12_width_is_85_a_from_10_percent_of_881_a() -> None:
    assert math.floor(HIGHEST) == RULES["R12_setting_groups"]["highest_min_fault_current_a"]
    assert group_width(HIGHEST, 0.10) == RULES["R12_setting_groups"]["width_a"] == 85


def test_r12_seven_groups_of_85_a_down_from_881_5_a() -> None:
    g = r12_groups()
    assert len(g.groups) == RULES["R12_setting_groups"]["count"] == 7
    for n, group in enumerate(g.groups, start=1):
        assert group.number == n
        assert group.upper_a == pytest.approx(HIGHEST - 85 * (n - 1))
        assert group.lower_a == pytest.approx(HIGHEST - 85 * n)


def test_every_table_iii_cell_is_in_exactly_one_group() -> None:
    g = r12_groups()
    placed = [e.condition for n in range(1, 8) for e in g.members(n)]
    assert sorted(placed, key=str) == sorted(R12_TABLE, key=str)
    for condition, value in R12_TABLE.items():
        holding = [x for x in g.groups if x.lower_a < value <= x.upper_a]
        assert [x.number for x in holding] == [g.select(condition).number]


def test_papers_group_1_conditions() -> None:
    g = r12_groups()
    examples = RULES["R12_group1_examples"]
    assert len(examples) == 5
    for ex in examples:
        assert g.select(cell(ex["line_out"], ex["source_out"])).number == 1, ex


def test_pickup_below_every_minimum_fault_current_of_its_group() -> None:
    g = r12_groups()
    for group in g.groups:
        assert group.pickup_a == pytest.approx(0.5 * group.lower_a)
        assert all(group.pickup_a < e.min_fault_a for e in g.members(group.number))
    pickups = [x.pickup_a for x in g.groups]
    assert pickups == sorted(pickups, reverse=True)


@pytest.mark.parametrize(
    "condition",
    [
        GridCondition(),
        GridCondition.of(("L12",)),
        GridCondition.of((), ("S1",)),
        GridCondition.of(("L15", "L23")),
        GridCondition.of(("L23",), ("S1", "S8")),
    ],
    ids=str,
)
def test_conditions_outside_the_table_fall_back_to_most_sensitive(
    condition: GridCondition,
) -> None:
    g = r12_groups()
    assert g.select(condition) == g.fallback == g.groups[-1]
    assert g.fallback.pickup_a == min(x.pickup_a for x in g.groups)


def test_explicit_width_overrides_the_rule() -> None:
    g = derive_setting_groups("R12", R12_TABLE, width=100.0)
    assert g.width_a == 100.0 and len(g.groups) == 6


def test_empty_bins_are_dropped_and_numbering_closes_up() -> None:
    table = {GridCondition.of(("La",)): 1000.0, GridCondition.of(("Lb",)): 600.0}
    g = derive_setting_groups("Rx", table)
    assert [x.number for x in g.groups] == [1, 2]
    assert g.groups[1].lower_a == pytest.approx(1000.0 - 5 * 100.0)
    assert g.select(GridCondition.of(("Lb",))).number == 2


@pytest.mark.parametrize(
    ("kwargs", "table", "match"),
    [
        ({}, {}, "no minimum fault currents"),
        ({"margin": 1.5}, R12_TABLE, "margin"),
        ({"width": -1.0}, R12_TABLE, "width"),
        ({}, {GridCondition(): 30.0}, "give the group width"),
        ({}, {GridCondition(): -3.0}, "positive"),
        ({"time_multiplier": 2.0}, R12_TABLE, "time multiplier"),
        ({"curve": "bogus/X"}, R12_TABLE, "unknown IDMT curve"),
    ],
)
def test_bad_derivation_input_is_refused(kwargs: dict, table: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        derive_setting_groups("Rx", table, **kwargs)


def test_round_trip_through_yaml() -> None:
    g = r12_groups()
    text = yaml.safe_dump(g.to_dict(), sort_keys=False)
    back = SettingGroups.from_dict(yaml.safe_load(text))
    assert back == g
    assert back.select(cell("L15", "none")).number == 1
    first = yaml.safe_load(text)["groups"][0]
    assert set(first) == {"sGroup", "lower_a", "upper_a", "StrVal", "TmMult", "curve"}


def _mutated(change: str) -> dict:
    d = r12_groups().to_dict()
    if change == "numbering":
        d["groups"][0]["sGroup"] = 9
    elif change == "missing":
        del d["groups"][0]["StrVal"]
    elif change == "outside":
        d["selection"][0]["sGroup"] = 7
    elif change == "no such group":
        d["selection"][0]["sGroup"] = 8
    elif change == "twice":
        d["selection"].append(d["selection"][0])
    elif change == "pickup":
        d["groups"][0]["StrVal"] = 900.0
    return d


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ("numbering", "numbered 1..N"),
        ("missing", "missing key 'StrVal'"),
        ("outside", "outside group 7"),
        ("no such group", "selects no group 8"),
        ("twice", "listed twice"),
        ("pickup", "at most the group's lower bound"),
    ],
)
def test_from_dict_rejects_inconsistent_data(change: str, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        SettingGroups.from_dict(_mutated(change))


def test_table_rows_must_match_columns() -> None:
    with pytest.raises(ValueError, match="row L1: 1 values for 2 columns"):
        min_fault_table({"columns": ["none", "S1"], "rows": {"L1": [5.0]}})
    with pytest.raises(ValueError, match="columns"):
        min_fault_table({"rows": {}})


def test_condition_text() -> None:
    assert str(GridCondition.of(("L25",), ("S8",))) == "L25 out + S8 out"
    assert str(GridCondition()) == "all in service"


tables = st.dictionaries(
    st.builds(
        GridCondition.of,
        st.frozensets(st.sampled_from(["L1", "L2", "L3", "L4"]), max_size=2),
        st.frozensets(st.sampled_from(["S1", "S2", "S3"]), max_size=2),
    ),
    st.floats(100.0, 5000.0, allow_nan=False),
    min_size=1,
    max_size=30,
)


@given(tables, st.floats(0.05, 0.3))
def test_groups_partition_any_table(table: dict, tolerance: float) -> None:
    table = {c: to_step(v) for c, v in table.items()}  # what the groups hold: 0.01 A steps
    top = max(table.values())
    g = derive_setting_groups("Rx", table, tolerance=tolerance)
    assert g.width_a <= tolerance * top * (1 + 1e-9) and g.width_a % 5 == 0
    assert sum(len(g.members(x.number)) for x in g.groups) == len(table)
    for x in g.groups:
        values = [e.min_fault_a for e in g.members(x.number)]
        assert values, "no empty group"
        assert max(values) - min(values) < g.width_a
        assert x.pickup_a < min(values)
    for condition, value in table.items():
        chosen = g.select(condition)
        assert chosen.lower_a < value <= chosen.upper_a + 1e-9
    assert SettingGroups.from_dict(g.to_dict()) == g
    assert math.isclose(g.groups[0].upper_a, top)


floors = st.floats(0.0, 6000.0, allow_nan=False)


@given(tables, st.data())
def test_load_floors_are_never_undercut(table: dict, data: st.DataObject) -> None:
    floor = {c: data.draw(floors) for c in table}
    g = derive_setting_groups("Rx", table, floors=floor)
    for entry in g.selection:
        chosen = g.group(entry.group)
        assert chosen.pickup_a >= floor[entry.condition] - 1e-9
        if not entry.blind:
            assert chosen.pickup_a < entry.min_fault_a
            assert chosen.lower_a < entry.min_fault_a <= chosen.upper_a + 1e-9
    assert {e.condition for e in g.selection} == set(table)
    assert SettingGroups.from_dict(g.to_dict()) == g


def test_a_condition_whose_fault_is_below_its_floor_is_blind_and_kept_quiet() -> None:
    quiet, loud = GridCondition.of(("L1",)), GridCondition()
    g = derive_setting_groups("Rx", {loud: 1000.0, quiet: 600.0},
                              floors={loud: 100.0, quiet: 700.0})
    assert [e.condition for e in g.blind] == [quiet]
    assert g.select(quiet).pickup_a >= 700.0
    assert g.select(loud).pickup_a == 450.0  # half its bin's lower bound, above its floor


def test_settings_are_in_setting_steps() -> None:
    g = derive_setting_groups("Rx", {GridCondition(): 1000.123456789},
                              floors={GridCondition(): 333.333333}, time_multiplier=0.0261)
    assert g.selection[0].min_fault_a == 1000.12
    assert g.selection[0].floor_a == 333.34
    assert g.groups[0].time_multiplier == 0.025


def test_a_bin_reaching_0_a_ends_below_its_smallest_member() -> None:
    g = derive_setting_groups("R12", R12_TABLE, width=500.0)
    last = g.groups[-1]
    smallest = min(e.min_fault_a for e in g.members(last.number))
    assert 0 < last.lower_a < smallest and last.pickup_a < smallest


def test_docs_table_matches_the_derived_groups() -> None:
    text = (REPO / "docs" / "protection.md").read_text(encoding="utf-8")
    g = r12_groups()
    rows = re.findall(r"^\| (\d) \| ([\d.]+) - ([\d.]+) \| ([\d.]+) \| (\d+) \|$", text, re.M)
    assert [(int(n), float(lo), float(hi), float(p), int(c)) for n, lo, hi, p, c in rows] == [
        (x.number, round(x.lower_a, 1), round(x.upper_a, 1), round(x.pickup_a, 2),
         len(g.members(x.number)))
        for x in g.groups
    ]
