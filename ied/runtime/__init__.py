"""The edges of a daemon: the event loop, the runner and node protocol both daemons
share, structlog set-up, the log events other programs read, pacing on the fleet clock, and
waiting for a child process's line."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "loop": ("Loop",),
    "daemon": ("Daemon",),
    "node": ("Node", "NodeOutput"),
    "logging": ("DeferredRecords", "configure", "get_logger"),
    "log_events": ("BREAKER_OPEN", "DECISION", "FAULT_INCEPTION", "GRID_RUNNING", "GRID_STOPPED",
                   "RELAY_RUNNING", "RELAY_STOPPED", "SUPERVISION", "TRIP_RECEIVED", "BreakerOpen",
                   "FaultInception", "GridEvent", "LogRecord", "TripReceived"),
    "pacing": ("FleetClock", "ProgressMark", "RelayMarks", "SimulatorBoard"),
    "child_output": ("LineReader", "LogFollower", "ProcessLineError"),
})
