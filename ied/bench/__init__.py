"""`ied bench`: each module measures one figure beside its reference (codec, latency,
fuzz, relay, model, security, fleet); the mutation fuzzer and the figures' shared shape live
here too."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "figures": ("Figure", "Timing", "render_text"),
    "mutation": ("FuzzStats", "mutate"),
    "latency": ("BenchError",),
    "libiec": ("LibiecUnavailable",),
})
