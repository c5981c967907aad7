"""A relay IED: its wiring from SCL, the pure RelayNode, its settings files, and the status
socket beside it."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "wiring": ("RelayWiring", "relay_wiring"),
    "node": ("HEALTH_ALARM", "HEALTH_OK", "NOTHING", "Output", "RelayNode"),
    "settings_files": ("load_groups", "load_protection"),
    "status": ("STATUS_DIR", "StatusServer", "query", "socket_path"),
})
