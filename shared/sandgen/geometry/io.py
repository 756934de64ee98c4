"""Mesh files: read STL/OBJ/PLY, write them, and serialise meshes to bytes.

Vertex order is preserved on read (template grains rely on vertex i being direction i). Files whose
triangles do not share vertices (STL) are welded on exact coordinate equality, first occurrence first.
"""

from __future__ import annotations

import io as _io
from pathlib import Path

import numpy as np

FORMATS = ("ply", "stl", "obj")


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


def mesh_bytes(vertices: np.ndarray, faces: np.ndarray, fmt: str) -> bytes:
    """Serialise a mesh.

    Parameters
    ----------
    vertices : (n, 3) float; faces : (m, 3) int; fmt : 'ply' (binary, float32), 'stl' (binary) or 'obj'.

    Returns
    -------
    The file content.
    """
    fmt = fmt.lower().lstrip(".")
    if fmt == "ply":
        return _ply_bytes(vertices, faces)
    if fmt == "stl":
        import trimesh

        return trimesh.Trimesh(vertices, faces, process=False).export(file_type="stl")
    if fmt == "obj":
        buf = _io.StringIO()
        np.savetxt(buf, np.asarray(vertices, dtype=np.float64), fmt="v %.9g %.9g %.9g")
        np.savetxt(buf, np.asarray(faces, dtype=np.int64) + 1, fmt="f %d %d %d")
        return buf.getvalue().encode("ascii")
    raise ValueError(f"unsupported format '{fmt}' (expected one of {', '.join(FORMATS)})")


def write_mesh(path: str | Path, vertices: np.ndarray, faces: np.ndarray) -> None:
    """Write a mesh; the format comes from the suffix (.ply, .stl, .obj)."""
    path = Path(path)
    path.write_bytes(mesh_bytes(vertices, faces, path.suffix))
