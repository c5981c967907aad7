"""IEC 61850 GOOSE/SV protection-relay emulator for an adaptive DC-microgrid overcurrent scheme."""

__version__ = "0.1.0"
