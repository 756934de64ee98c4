"""The optional parts of sandgen (pip extras), and a clear error when a feature's part is missing.

The base install generates with onnxruntime, measures, serves (embedded default) and queries.
"""

from __future__ import annotations

from importlib.util import find_spec

#: extra -> (the modules it installs that sandgen imports, what it enables)
EXTRAS = {
    "torch": (("torch", "onnx", "gensim", "matplotlib"),
              "the torch reference backend, training, ONNX export, compare, bench sampling"),
    "service": (("psycopg", "celery", "redis"), "service mode: PostgreSQL catalog, Celery workers, Redis"),
    "deposition": (("bpy", "networkx", "shapely", "mapbox_earcut", "rtree", "matplotlib"),
                   "granular assemblies poured with Blender"),
}


class MissingExtra(ImportError):
    """A feature needs an extra that is not installed; the message says which one to install."""


def missing_modules(extra: str) -> list[str]:
    """The modules of `extra` that cannot be imported here."""
    return [m for m in EXTRAS[extra][0] if find_spec(m) is None]


def require(extra: str, feature: str) -> None:
    """Raise MissingExtra naming `extra` when any of its modules is not installed."""
    absent = missing_modules(extra)
    if absent:
        raise MissingExtra(f"{feature} needs the '{extra}' extra ({', '.join(absent)} not installed): "
                           f"pip install 'sandgen[{extra}]'")
