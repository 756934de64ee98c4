"""Sampling grains from a model directory: one Sampler interface, two backends (onnxruntime, torch).

The sampler (and with it torch) loads on first use, so `sandgen.runtime.seeding` stays light.
"""

__all__ = ["Sampler", "load_sampler"]


def __getattr__(name: str):
    if name in __all__:
        from sandgen.runtime import sampler

        return getattr(sampler, name)
    raise AttributeError(name)
