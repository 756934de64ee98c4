"""Storage of grain meshes in the catalog row.

Two encodings, told apart by their first bytes:
- template (magic `SGT1`): the mesh has the faces of `sphere_template(n)` (every stand-in and imported
  grain), so only its vertices are kept, quantised to 24 bits per axis relative to the grain's
  bounding box, split into byte planes and zlib-compressed; the faces are rebuilt from the template
  when read. The largest vertex error is half a quantisation step, extent / (2 (2^24 - 1)) per axis.
  16 bits were tried: E, which can be as small as 0.01, then moved by up to 6.6e-4 relative on a
  re-measured mesh (docs/experiments.md); 24 bits keep D, C, F and E within 1e-5.
- any other mesh (generated grains, meshed by ball pivoting or repair): zlib-compressed binary PLY,
  vertices as float32.
A third kind of stored bytes, a mesh reference (magic `SGR1` + a grain id), stands for the mesh of
another grain; synthetic bench catalogs use it to share meshes (sandgen.catalog.bulk), and
sandgen.catalog.queries.mesh_blob follows it.
"""

from __future__ import annotations

import io
import struct
import zlib

import numpy as np

from sandgen.geometry.io import mesh_bytes
from sandgen.geometry.template import sphere_template

ZLIB_LEVEL = 6
TEMPLATE_MAGIC = b"SGT1"
REFERENCE_MAGIC = b"SGR1"
TEMPLATE_SIZES = (600,)  # template vertex counts recognised when encoding
_BYTES = 3  # bytes per quantised coordinate
_LEVELS = 2 ** (8 * _BYTES) - 1
_HEADER = struct.Struct("<4sH6d")  # magic, n vertices, bounding-box minimum (3), step (3)


def template_faces(n_vertices: int, faces: np.ndarray) -> bool:
    """True when `faces` are exactly the faces of the n-vertex template."""
    if n_vertices not in TEMPLATE_SIZES:
        return False
    ref = sphere_template(n_vertices).faces
    return faces.shape == ref.shape and bool(np.array_equal(faces, ref))


def quantisation_error(vertices: np.ndarray) -> float:
    """Largest per-axis vertex error (mm) of the template encoding of these vertices."""
    v = np.asarray(vertices, dtype=np.float64)
    return float((v.max(axis=0) - v.min(axis=0)).max() / (2 * _LEVELS))


def _encode_template(vertices: np.ndarray) -> bytes:
    v = np.asarray(vertices, dtype=np.float64)
    lo = v.min(axis=0)
    step = (v.max(axis=0) - lo) / _LEVELS
    step[step == 0] = 1.0  # a flat axis: every value is lo
    q = np.rint((v - lo) / step).astype("<u4").T  # (3, n)
    planes = [((q >> (8 * k)) & 0xFF).astype(np.uint8) for k in reversed(range(_BYTES))]  # high byte first
    body = np.concatenate(planes).tobytes()
    return _HEADER.pack(TEMPLATE_MAGIC, len(v), *lo, *step) + zlib.compress(body, ZLIB_LEVEL)


def _decode_template(blob: bytes) -> tuple[np.ndarray, np.ndarray]:
    _, n, *nums = _HEADER.unpack_from(blob)
    lo, step = np.array(nums[:3]), np.array(nums[3:])
    planes = np.frombuffer(zlib.decompress(blob[_HEADER.size:]), dtype=np.uint8).reshape(_BYTES, 3, n)
    q = np.zeros((3, n), dtype=np.uint32)
    for plane in planes:
        q = (q << 8) | plane
    return lo + q.T.astype(np.float64) * step, np.array(sphere_template(n).faces, dtype=np.int64)


def encode_mesh(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """Mesh -> stored bytes (vertices (n, 3) float, mm; faces (m, 3) int): template encoding when the
    faces are a template's, else zlib-compressed binary PLY (float32)."""
    faces = np.asarray(faces)
    if template_faces(len(vertices), faces):
        return _encode_template(vertices)
    return zlib.compress(mesh_bytes(vertices, faces, "ply"), ZLIB_LEVEL)


def decode_mesh(blob: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Stored bytes -> (vertices (n, 3) float64 mm, faces (m, 3) int64), vertex order kept; ValueError
    for faces that name vertices the mesh lacks."""
    if blob[:4] == TEMPLATE_MAGIC:
        return _decode_template(blob)
    import trimesh

    mesh = trimesh.load(io.BytesIO(zlib.decompress(blob)), file_type="ply", process=False, force="mesh")
    vertices, faces = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
    if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise ValueError(f"faces name vertices {faces.min()}..{faces.max()} of {len(vertices)}")
    return vertices, faces


def mesh_reference(grain_id: str) -> bytes:
    """Stored bytes that stand for the mesh of grain `grain_id`."""
    return REFERENCE_MAGIC + grain_id.encode("ascii")


def referenced_grain(blob: bytes) -> str | None:
    """The grain id a mesh reference names, or None when the bytes are a mesh."""
    return blob[4:].decode("ascii") if blob[:4] == REFERENCE_MAGIC else None
