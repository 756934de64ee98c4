"""Compact storage of grain meshes in the catalog row: zlib-compressed binary PLY (float32, mm)."""

from __future__ import annotations

import io
import zlib

import numpy as np

from sandgen.geometry.io import mesh_bytes

ZLIB_LEVEL = 6


def encode_mesh(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """Mesh -> stored bytes.

    Parameters
    ----------
    vertices : (n, 3) float, mm; faces : (m, 3) int.

    Returns
    -------
    zlib-compressed binary little-endian PLY (vertices stored as float32).
    """
    return zlib.compress(mesh_bytes(vertices, faces, "ply"), ZLIB_LEVEL)


def decode_mesh(blob: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Stored bytes -> (vertices (n, 3) float64 mm, faces (m, 3) int64), vertex order kept."""
    import trimesh

    mesh = trimesh.load(io.BytesIO(zlib.decompress(blob)), file_type="ply", process=False, force="mesh")
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
