"""The Fig. 7 relay machine and what it needs: IDMT curves, the operate timer, setting
groups chosen from the grid condition, neighbour roles; pure, time passed in."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "curves": ("CURVES", "IdmtCurve", "curve", "validate_time_multiplier"),
    "timer": ("OperateTimer", "first_operate_time"),
    "groups": ("GridCondition", "SettingGroup", "SettingGroups", "derive_setting_groups",
               "min_fault_table"),
    "roles": ("NeighbourRoles",),
    "settings": ("CoordinationTimes", "ProtectionSettings"),
    "events": ("Decision", "Drop", "GroupChange", "Pickup", "Rule", "Trip", "TripDelayed"),
    "machine": ("INITIAL_STATE", "TRANSITIONS", "RelayMachine", "State", "Transition"),
    "conventional": ("ConventionalSetting",),
    "diagram": ("dot", "mermaid"),
})
