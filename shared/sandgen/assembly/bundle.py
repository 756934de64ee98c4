"""The assembly bundle: one zip with grain meshes in world coordinates, the combined assembly mesh,
the container mesh, grains.csv, metrics.json, the contact edge list, cross-section PNGs and a manifest.
"""

from __future__ import annotations

import csv
import io
import re
import zipfile
from pathlib import Path

import numpy as np

from sandgen.geometry.io import mesh_bytes, mesh_format

_SAFE = re.compile(r"^[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*$")


def safe_member(name: str) -> str:
    """`name` if it is a safe zip member name (relative, no '..', plain characters); else ValueError."""
    if not _SAFE.match(name) or any(part in ("..", ".") for part in name.split("/")):
        raise ValueError(f"unsafe bundle member name: {name!r}")
    return name


def container_mesh(radius_mm: float, height_mm: float, thickness_mm: float, sections: int = 96):
    """Watertight closed-bottom cylinder (mm): inner radius, inner height from z=0, wall and floor
    thickness. Returns (vertices, faces)."""
    import trimesh

    t = thickness_mm
    profile = np.array([[0.0, -t], [radius_mm + t, -t], [radius_mm + t, height_mm], [radius_mm, height_mm],
                        [radius_mm, 0.0], [0.0, 0.0]])
    mesh = trimesh.creation.revolve(profile, sections=sections)
    if mesh.volume < 0:
        mesh.invert()
    return np.asarray(mesh.vertices), np.asarray(mesh.faces)


def grains_csv(rows: list[dict]) -> str:
    """CSV text of the grain table: id, source_id, D, C, F, E, volume, x, y, z, qw, qx, qy, qz."""
    cols = ["id", "source_id", "D", "C", "F", "E", "volume", "x", "y", "z", "qw", "qx", "qy", "qz"]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (repr(float(r[k])) if isinstance(r[k], (float, np.floating)) else r[k]) for k in cols})
    return buf.getvalue()


def write_bundle(out_zip: str | Path, fmt: str, world: list[np.ndarray], faces: list[np.ndarray],
                 container: tuple[np.ndarray, np.ndarray], rows: list[dict], metrics: dict,
                 edges: list[tuple[int, int, float]], images: dict[str, bytes], manifest: dict,
                 extra: dict[str, bytes | str] | None = None) -> Path:
    """Write the bundle zip (replacing `out_zip` only once it is complete).

    Parameters
    ----------
    fmt : a format of sandgen.geometry.io.MESH_FORMATS, for every mesh. world, faces : grain meshes in world coordinates (mm).
    container : (vertices, faces) of the container mesh (mm). rows : grains.csv rows (grains_csv).
    metrics : metrics.json content. edges : (i, j, gap_mm) contact graph edges (grain ids i, j).
    images : {name.png: bytes}. manifest : extra manifest fields.
    extra : further members by name (the DEM decks under dem/), written as given.
    """
    from sandgen.jsonio import to_json

    fmt = mesh_format(fmt).name
    out = Path(out_zip)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".part")
    members = []
    width = max(4, len(str(len(world))))
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        def put(name: str, data: bytes | str) -> None:
            z.writestr(safe_member(name), data)
            members.append(name)

        for i, (v, f) in enumerate(zip(world, faces)):
            put(f"grains/grain_{i:0{width}d}.{fmt}", mesh_bytes(v, f, fmt))
        offsets = np.cumsum([0] + [len(v) for v in world[:-1]])
        put(f"assembly.{fmt}", mesh_bytes(np.concatenate(world), np.concatenate([f + o for f, o in zip(faces, offsets)]), fmt))
        put(f"container.{fmt}", mesh_bytes(container[0], container[1], fmt))
        put("grains.csv", grains_csv(rows))
        put("metrics.json", to_json(metrics))
        put("contacts.csv", "i,j,gap_mm\n" + "".join(f"{i},{j},{g!r}\n" for i, j, g in edges))
        for name, data in images.items():
            put(f"sections/{name}", data)
        for name, data in (extra or {}).items():
            put(name, data)
        put("manifest.json", to_json({**manifest, "format": fmt, "unit": "mm", "grains": len(world),
                                         "members": members + ["manifest.json"]}))
    tmp.replace(out)
    return out

