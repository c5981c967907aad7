"""The fleet as a whole: the namespace lab, the fleet runner and its report and figures,
a programme's run cut into its cells, the paper's table cells, containers, and the fleet in
one process on a model clock."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "lab": ("Capture", "Host", "Lab", "LabError", "remove_stale_labs"),
    "run": ("FleetRun", "read_log", "run_fleet", "run_scenario", "wait_for_event"),
    "report": ("WrittenReport", "write_report"),
    "cut": ("cut_run",),
    "wire_clock": ("SampleClock",),
    "decisions": ("outcome",),
    "figure": ("Panel", "draw"),
    "paper_tables": ("Cell", "cells"),
    "memory": ("MemoryFleet",),
    "containers": ("ContainerError", "Engine", "Unavailable", "engine"),
    "usage": ("Usage",),
})
