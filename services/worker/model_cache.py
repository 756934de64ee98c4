"""The models a worker process keeps loaded: an LRU cache of samplers.

A worker (the embedded one, or each Celery worker process) loads a model when a batch first names it
and keeps it for the next batches; past SANDGEN_MODEL_CACHE models the least recently used one is
dropped. The key is the model directory and its card's version (with the backend and the threads), so
a model refitted in place is loaded again, not served from memory. What one loaded model costs a
worker: `sandgen bench model-memory` (services.bench.model_memory).
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from pathlib import Path

from sandgen.model.card import read_card


class ModelCache:
    """Loaded samplers by (model directory, version, backend, threads), at most `size` of them."""

    def __init__(self, size: int = 8, loader=None):
        self.size = max(1, int(size))
        self._loader = loader
        self._items: OrderedDict[tuple, object] = OrderedDict()
        self._lock = threading.Lock()
        self.loads = self.hits = self.evictions = 0

    @staticmethod
    def key(model_dir: str | Path, backend: str, threads: int | None) -> tuple:
        path = Path(model_dir).resolve()
        return str(path), str(read_card(path).get("version")), backend, threads

    def _load(self, model_dir: Path, backend: str, threads: int | None):
        if self._loader is not None:
            return self._loader(model_dir, backend, threads)
        from sandgen.runtime import load_sampler

        return load_sampler(model_dir, backend=backend, threads=threads)

    def get(self, model_dir: str | Path, backend: str = "onnx", threads: int | None = None, size: int | None = None):
        """The loaded sampler of a model (loading it on first use); `size` resizes the cache first."""
        with self._lock:
            if size is not None:
                self.resize(size)
            key = self.key(model_dir, backend, threads)
            if key in self._items:
                self._items.move_to_end(key)
                self.hits += 1
                return self._items[key]
            sampler = self._load(Path(key[0]), backend, threads)
            self._items[key] = sampler
            self.loads += 1
            self._trim()
            return sampler

    def resize(self, size: int) -> None:
        self.size = max(1, int(size))
        self._trim()

    def _trim(self) -> None:
        while len(self._items) > self.size:
            self._items.popitem(last=False)
            self.evictions += 1

    def keys(self) -> list[tuple]:
        """The cached keys, least recently used first."""
        return list(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def clear(self) -> None:
        with self._lock:
            self._items.clear()
