import pytest

from ied.protection.roles import NeighbourRoles
from tests.protection.protection_paper import R12_ROLES


def test_r12_pairs_match_lines() -> None:
    assert R12_ROLES.pairs == (("R23", "R32"), ("R24", "R42"), ("R25", "R52"))
    assert R12_ROLES.names == {"R21", "R23", "R24", "R25", "R32", "R42", "R52"}


def test_partners_must_pair_up() -> None:
    with pytest.raises(ValueError, match="partner"):
        NeighbourRoles("R21", ("R23", "R24"), ("R32",))


def test_one_role_per_neighbour() -> None:
    with pytest.raises(ValueError, match="only one role"):
        NeighbourRoles("R21", ("R21",), ("R32",))


def test_end_of_radial_feeder_has_no_downstream() -> None:
    assert NeighbourRoles("R21").pairs == ()
