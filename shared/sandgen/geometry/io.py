"""Mesh files: read STL/OBJ/PLY, write them, and serialise meshes to bytes.

Vertex order is preserved on read (template grains rely on vertex i being direction i). Files whose
triangles do not share vertices (STL) are welded on exact coordinate equality, first occurrence first.
"""

from __future__ import annotations

import io as _io
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np


class MeshReadError(ValueError):
    """A file that is not a readable triangle mesh; the message says why."""


def _weld(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge exactly coincident vertices, keeping first-occurrence order."""
    _, first, inverse = np.unique(vertices, axis=0, return_index=True, return_inverse=True)
    if len(first) == len(vertices):
        return vertices, faces
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return vertices[first[order]], rank[inverse.ravel()][faces]


_PLY_TYPES = {"float": "<f4", "float32": "<f4", "double": "<f8", "float64": "<f8",
              "int": "<i4", "int32": "<i4", "uint": "<u4", "uint32": "<u4", "uchar": "u1", "uint8": "u1"}


def _read_simple_ply(data: bytes) -> tuple[np.ndarray, np.ndarray] | None:
    """Fast path for binary little-endian triangle PLY files with x, y, z vertices only (as written
    here); returns None for any other layout, which then goes to the general reader."""
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        return None
    lines = data[:end].decode("ascii", "replace").split("\n")[1:]
    if not lines or lines[0].strip() != "format binary_little_endian 1.0":
        return None
    elements: list[list] = []
    for line in lines[1:]:
        tok = line.split()
        if not tok or tok[0] in ("comment", "obj_info"):
            continue
        if tok[0] == "element" and len(tok) == 3:
            elements.append([tok[1], int(tok[2]), []])
        elif tok[0] == "property" and elements:
            elements[-1][2].append(tok[1:])
        else:
            return None
    if [e[0] for e in elements] != ["vertex", "face"]:
        return None
    (_, nv, vprops), (_, nf, fprops) = elements
    if [p[-1] for p in vprops] != ["x", "y", "z"] or len({p[0] for p in vprops}) != 1 or vprops[0][0] not in ("float", "float32", "double", "float64"):
        return None
    if len(fprops) != 1 or fprops[0][0] != "list" or fprops[0][1] not in ("uchar", "uint8") or fprops[0][2] not in ("int", "int32", "uint", "uint32"):
        return None
    vdt = np.dtype(_PLY_TYPES[vprops[0][0]])
    fdt = np.dtype([("n", "u1"), ("i", _PLY_TYPES[fprops[0][2]], (3,))])
    start = end + len(b"end_header\n")
    if len(data) != start + nv * 3 * vdt.itemsize + nf * fdt.itemsize:
        return None  # not all triangles, or truncated: let the general reader decide
    vertices = np.frombuffer(data, dtype=vdt, count=nv * 3, offset=start).reshape(nv, 3).astype(np.float64)
    rec = np.frombuffer(data, dtype=fdt, count=nf, offset=start + nv * 3 * vdt.itemsize)
    if np.any(rec["n"] != 3):
        return None
    return vertices, rec["i"].astype(np.int64)


def read_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a triangle mesh.

    Parameters
    ----------
    path : .ply, .stl or .obj file.

    Returns
    -------
    vertices (n, 3) float64 (file units), faces (m, 3) int64.

    Raises
    ------
    MeshReadError with the reason (missing, empty, unreadable, no triangles, NaN, bad indices).
    """
    import trimesh

    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise MeshReadError(f"unsupported format '.{fmt}' (expected one of {', '.join(FORMATS)})")
    if not path.is_file():
        raise MeshReadError("file not found")
    if path.stat().st_size == 0:
        raise MeshReadError("empty file")
    simple = _read_simple_ply(path.read_bytes()) if fmt == "ply" else None
    if simple is not None:
        vertices, faces = simple
    else:
        try:
            loaded = trimesh.load(str(path), file_type=fmt, process=False, force="mesh")
        except Exception as exc:  # trimesh raises many types on junk input
            raise MeshReadError(f"not a readable {fmt.upper()} mesh ({type(exc).__name__}: {exc})") from None
        if not isinstance(loaded, trimesh.Trimesh):
            raise MeshReadError(f"no triangle mesh in the file (got {type(loaded).__name__})")
        vertices = np.asarray(loaded.vertices, dtype=np.float64)
        faces = np.asarray(loaded.faces, dtype=np.int64)
    if len(vertices) == 0 or len(faces) == 0:
        raise MeshReadError("no triangles in the file")
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise MeshReadError("faces are not triangles")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise MeshReadError("face indices out of range")
    if not np.all(np.isfinite(vertices)):
        raise MeshReadError("NaN or infinite vertex coordinates")
    if fmt == "stl":
        vertices, faces = _weld(vertices, faces)
    return vertices, faces


def _ply_bytes(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    v = np.ascontiguousarray(vertices, dtype="<f4")
    f = np.asarray(faces, dtype=np.int64)
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode("ascii")
    rec = np.empty(len(f), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    rec["n"] = 3
    rec["i"] = f
    return header + v.tobytes() + rec.tobytes()


def _stl_bytes(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    import trimesh

    return trimesh.Trimesh(vertices, faces, process=False).export(file_type="stl")


def _obj_bytes(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    buf = _io.StringIO()
    np.savetxt(buf, np.asarray(vertices, dtype=np.float64), fmt="v %.9g %.9g %.9g")
    np.savetxt(buf, np.asarray(faces, dtype=np.int64) + 1, fmt="f %d %d %d")
    return buf.getvalue().encode("ascii")


@dataclass(frozen=True)
class MeshFormat:
    """One mesh file format: its name (as requests and options spell it), suffix, media type, writer."""

    name: str
    suffix: str
    media_type: str
    description: str
    writer: Callable[[np.ndarray, np.ndarray], bytes]


#: Every mesh format sandgen reads and writes; adding a format is one entry (schemas, routes, the
#: bundle writer and the commands take their choices from here). The first is the default.
MESH_FORMATS: dict[str, MeshFormat] = {f.name: f for f in (
    MeshFormat("stl", ".stl", "model/stl", "binary STL", _stl_bytes),
    MeshFormat("ply", ".ply", "application/octet-stream", "binary PLY, float32 vertices", _ply_bytes),
    MeshFormat("obj", ".obj", "model/obj", "Wavefront OBJ", _obj_bytes),
)}
FORMATS = tuple(MESH_FORMATS)
DEFAULT_FORMAT = FORMATS[0]


def mesh_format(name: str) -> MeshFormat:
    """The format of a name or suffix ('stl', '.STL'); ValueError naming the choices otherwise."""
    key = str(name).lower().lstrip(".")
    if key not in MESH_FORMATS:
        raise ValueError(f"unsupported format '{name}' (expected one of {', '.join(FORMATS)})")
    return MESH_FORMATS[key]


def mesh_bytes(vertices: np.ndarray, faces: np.ndarray, fmt: str) -> bytes:
    """Serialise a mesh.

    Parameters
    ----------
    vertices : (n, 3) float; faces : (m, 3) int; fmt : a name or suffix of MESH_FORMATS.

    Returns
    -------
    The file content.
    """
    return mesh_format(fmt).writer(vertices, faces)


def write_mesh(path: str | Path, vertices: np.ndarray, faces: np.ndarray) -> None:
    """Write a mesh; the format comes from the suffix (.ply, .stl, .obj)."""
    path = Path(path)
    path.write_bytes(mesh_bytes(vertices, faces, path.suffix))
