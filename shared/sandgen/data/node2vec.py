"""node2vec features of a mesh graph (uniform walks, gensim skip-gram), computed once per connectivity and cached.

All grains share one template connectivity (vertex i along template direction i), so the features
depend on the template's faces alone: compute them once, save them with the model (node2vec.npy)
and always encode with the saved array (a recomputation gives other axes).
"""

from __future__ import annotations

import zlib
from pathlib import Path

import numpy as np

N2V_DIMS = 8
N2V_WALKS = 10
N2V_WALK_LENGTH = 80
N2V_WINDOW = 10


def mesh_edges(faces: np.ndarray) -> np.ndarray:
    """Unique undirected edges of a triangle mesh.

    Parameters
    ----------
    faces : (m, 3) int array of vertex indices.

    Returns
    -------
    (e, 2) int64 array, each edge once with the smaller index first.
    """
    faces = np.asarray(faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise ValueError(f"faces must be (m, 3), got {faces.shape}")
    pairs = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    pairs.sort(axis=1)
    return np.unique(pairs, axis=0)


def node2vec_features(
    faces: np.ndarray,
    n_vertices: int,
    dims: int = N2V_DIMS,
    num_walks: int = N2V_WALKS,
    walk_length: int = N2V_WALK_LENGTH,
    window: int = N2V_WINDOW,
    seed: int = 0,
    workers: int = 1,
) -> np.ndarray:
    """node2vec embedding (p = q = 1) of the mesh graph given by `faces`.

    Parameters
    ----------
    faces : (m, 3) int array; n_vertices : number of graph nodes (every vertex must be in a face).
    dims, num_walks, walk_length, window : node2vec settings (the paper's: 8, 10, 80, 10).
    seed : random state of the walks and of the skip-gram training; workers : threads.

    Returns
    -------
    (n_vertices, dims) float32 array, row i the features of vertex i.
    """
    from gensim.models import Word2Vec

    edges = mesh_edges(faces)
    if edges.size == 0 or edges.max() >= n_vertices:
        raise ValueError("faces index vertices outside 0..n_vertices-1")
    walks = uniform_walks(edges, n_vertices, num_walks, walk_length, np.random.default_rng(seed))
    sentences = [[str(v) for v in walk] for walk in walks]
    # One worker and a fixed hash: the same features in every process (Python's str hash is salted).
    model = Word2Vec(sentences, vector_size=dims, window=window, sg=1, min_count=0, workers=workers, epochs=1,
                     seed=seed, hashfxn=_stable_hash)
    return np.asarray(model.wv[[str(i) for i in range(n_vertices)]], dtype=np.float32)


def _stable_hash(text: str) -> int:
    return zlib.crc32(text.encode())


def uniform_walks(edges: np.ndarray, n_vertices: int, num_walks: int, walk_length: int,
                  rng: np.random.Generator) -> np.ndarray:
    """node2vec walks with p = q = 1 (each step to a uniformly drawn neighbour).

    Returns
    -------
    (num_walks * n_vertices, walk_length) int array: num_walks rounds, each starting once from every
    vertex in a shuffled order.
    """
    both = np.concatenate([edges, edges[:, ::-1]])
    both = both[np.lexsort((both[:, 1], both[:, 0]))]
    degree = np.bincount(both[:, 0], minlength=n_vertices)
    if (degree == 0).any():
        raise ValueError("some vertices belong to no face")
    start = np.concatenate([[0], np.cumsum(degree)[:-1]])
    walks = np.empty((num_walks * n_vertices, walk_length), dtype=np.int64)
    walks[:, 0] = np.concatenate([rng.permutation(n_vertices) for _ in range(num_walks)])
    for step in range(1, walk_length):
        here = walks[:, step - 1]
        pick = (rng.random(len(here)) * degree[here]).astype(np.int64)
        walks[:, step] = both[start[here] + pick, 1]
    return walks


#: node2vec_features already computed in this process, by (faces digest, n_vertices, seed): the
#: computation is deterministic, so a second model of the same template reuses the first's array.
_COMPUTED: dict[tuple, np.ndarray] = {}


def _computed(faces: np.ndarray, n_vertices: int, seed: int) -> np.ndarray:
    key = (faces.shape, zlib.crc32(faces.tobytes()), n_vertices, seed)
    if key not in _COMPUTED:
        _COMPUTED[key] = node2vec_features(faces, n_vertices, seed=seed)
    return _COMPUTED[key]


def load_or_compute(path: Path, faces: np.ndarray, n_vertices: int, seed: int = 0) -> np.ndarray:
    """The features saved at `path` (n_vertices, 8), computing and saving them when absent."""
    path = Path(path)
    if path.exists():
        feats = np.load(path)
        if feats.shape != (n_vertices, N2V_DIMS):
            raise ValueError(f"{path} holds features of shape {feats.shape}, expected ({n_vertices}, {N2V_DIMS})")
        return feats.astype(np.float32)
    feats = _computed(np.asarray(faces, dtype=np.int64), n_vertices, seed).copy()
    path.parent.mkdir(parents=True, exist_ok=True)
    np.save(path, feats)
    return feats
