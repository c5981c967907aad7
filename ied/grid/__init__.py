"""The DC microgrid as a numpy model: topology from configs/microgrid.yaml, converters,
faults, scenarios (one, or back to back) and the contingency sweep the setting groups come from."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "topology": ("Grid", "GridConfigError", "load_grid", "relay_name"),
    "model": ("GridModel", "GridModelError", "GridSample"),
    "faults": ("Fault", "FaultError", "FaultKind"),
    "scenario": ("Scenario", "ScenarioError", "load_scenario"),
    "programme": ("Programme",),
    "steady": ("OperatingPointError", "operating_point"),
})
