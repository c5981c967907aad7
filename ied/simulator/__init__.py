"""The grid IED, standing in for the paper's OPAL-RT simulator: its wiring from SCL and
the pure GridNode that samples the grid model and answers trips."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "wiring": ("GridWiring", "grid_wiring"),
    "node": ("FIRST_SAMPLE", "GridNode"),
})
