"""Sampling grains from a model directory: one Sampler interface, two backends (onnxruntime, torch)."""

from sandgen.runtime.sampler import Sampler, load_sampler

__all__ = ["Sampler", "load_sampler"]
