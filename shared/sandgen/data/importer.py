"""Import real grain meshes (STL/OBJ/PLY, any resolution) into the 600-vertex template form.

Resampling is star-shaped: from the grain's volume centroid the template's 600 directions are cast
as rays and the outermost hit of each becomes the vertex ``r_i * u_i``, so every imported grain
shares the template's faces (one connectivity, one node2vec) like the synthetic ones. The 600 rays
miss the extreme points between them, so the resampled form is then scaled about the centroid until
its D equals the original mesh's (column ``resample_scale``), as synth sizes its grains. Concavities
hidden behind an outer surface along a ray are filled and fine detail between rays is lost; the
manifest's *_before columns show what the resampling still changes (convexity, C/F/E).

Holes are closed first (column ``holes_closed``). A file of several parts (separate bodies, as a
segmentation can leave) keeps its largest closed part; column ``parts`` counts them and the report
notes each such file. Each file is checked on its own; a broken one (empty, unreadable, NaN, no
triangles, no closed part after repair, zero volume, rays from the centroid that miss, as for a
ring) is reported with its reason and skipped; the rest go through. The Sand Atlas mesh download
(a zip of STL files in µm, one grain per file) imports as it is, with ``unit="um"``.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from sandgen.geometry.io import FORMATS, MeshReadError, read_mesh
from sandgen.geometry.metrics import grain_metrics, is_watertight
from sandgen.geometry.sphere import min_sphere_diameter
from sandgen.geometry.stats import DESCRIPTOR_KEYS
from sandgen.geometry.template import sphere_template

UNITS = {"mm": 1.0, "um": 1e-3}  # "voxel" takes its size in mm from the caller
BEFORE_KEYS = ("D", "C", "F", "E", "volume", "area", "watertight", "n_vertices", *DESCRIPTOR_KEYS)


class MeshImportError(ValueError):
    """A mesh that cannot be imported; the message says why."""


@dataclass
class ImportReport:
    """Outcome of an import: names written, per-file errors, per-file notes (parts dropped), count
    of ignored (non-mesh) files."""

    imported: list[str] = field(default_factory=list)
    errors: list[dict] = field(default_factory=list)
    notes: list[dict] = field(default_factory=list)
    ignored: int = 0

    def summary(self) -> dict:
        return {"imported": len(self.imported), "skipped": len(self.errors), "ignored_files": self.ignored,
                "errors": self.errors, "notes": self.notes}


class ImportedMesh(NamedTuple):
    """One file in the template form: vertices (n, 3) mm about the volume centroid, the original's
    metrics (mm, after closing), whether holes were closed, the number of parts of the file and the
    factor that restored the original's D."""

    vertices: np.ndarray
    before: dict
    holes_closed: bool
    parts: int
    scale: float


def close_mesh(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, int]:
    """Weld duplicate vertices, drop degenerate faces, fix winding and close holes; keep the largest
    closed part of a mesh of several.

    Holes are filled by trimesh (single triangles and quads), then by PyMeshLab's hole closing (any
    size); edges shared by more than two faces are not repaired. Each separate part is closed on its
    own and the closed one of largest volume is kept.

    Returns
    -------
    vertices, faces of a watertight mesh with outward faces; whether holes had to be closed (in the
    kept part); the number of parts of the mesh.

    Raises
    ------
    MeshImportError when no part can be closed or the kept part has zero volume.
    """
    import trimesh

    with np.errstate(all="ignore"):  # trimesh divides by zero volumes of flat meshes
        mesh = trimesh.Trimesh(vertices, faces, process=True, validate=True)
        parts = mesh.split(only_watertight=False) if mesh.body_count > 1 else [mesh]
        closed, reasons = [], []
        for part in parts:
            try:
                closed.append(_close_part(part))
            except MeshImportError as exc:
                reasons.append(str(exc))
        if not closed:
            raise MeshImportError(reasons[0] if len(parts) == 1 else f"none of the {len(parts)} parts is closed ({reasons[0]})")
        mesh, repaired = max(closed, key=lambda c: c[0].volume)
        if not mesh.volume > 0:
            raise MeshImportError("mesh encloses no volume")
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64), repaired, len(parts)


def _close_part(mesh):
    """(watertight outward mesh, whether holes were closed) of one connected part, or MeshImportError."""
    import trimesh

    from sandgen.geometry.meshing import close_holes

    repaired = not mesh.is_watertight
    if repaired:
        trimesh.repair.fix_winding(mesh)
        trimesh.repair.fill_holes(mesh)
    if not mesh.is_watertight:
        mesh = trimesh.Trimesh(*close_holes(mesh.vertices, mesh.faces), process=True, validate=True)
        trimesh.repair.fix_winding(mesh)
    if not mesh.is_watertight or not is_watertight(np.asarray(mesh.faces), len(mesh.vertices)):
        per_edge = np.unique(trimesh.grouping.hashable_rows(mesh.edges_sorted), return_counts=True)[1]
        raise MeshImportError(
            f"mesh is not a closed manifold ({int(np.sum(per_edge == 1))} open edges, "
            f"{int(np.sum(per_edge > 2))} edges shared by more than two faces) and could not be repaired"
        )
    if mesh.volume < 0:
        mesh.invert()
    return mesh, repaired


def volume_centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(3,) centroid of the solid bounded by a closed outward mesh (tetrahedra from the origin)."""
    tri = vertices[faces]
    vol = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])) / 6.0
    return (vol[:, None] * tri.sum(axis=1) / 4.0).sum(axis=0) / vol.sum()


def outermost_hits(vertices: np.ndarray, faces: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """Distance of the farthest intersection of rays from the origin with a triangle mesh.

    Candidate (triangle, ray) pairs come from a k-d tree of the ray directions: a ray can hit a
    triangle only if its direction lies in the spherical cap around the triangle's mean direction
    that holds the triangle's corner directions. Pairs are then tested exactly (Moller-Trumbore),
    vectorised.

    Parameters
    ----------
    vertices : (V, 3) float (origin = ray source); faces : (M, 3) int; directions : (n, 3) unit.

    Returns
    -------
    (n,) distances, 0 where a ray hits nothing.
    """
    from scipy.spatial import cKDTree

    tri = vertices[faces]  # (M, 3, 3)
    corner = tri / np.linalg.norm(tri, axis=-1, keepdims=True).clip(1e-300)
    mean = corner.sum(axis=1)
    mean_norm = np.linalg.norm(mean, axis=1)
    mean = mean / mean_norm.clip(1e-300)[:, None]
    chord = np.linalg.norm(corner - mean[:, None, :], axis=-1).max(axis=1)
    # Caps wider than a hemisphere (or undefined) are not convex: test those triangles on every ray.
    chord = np.where((chord < np.sqrt(2.0)) & (mean_norm > 1e-9), chord * (1 + 1e-9) + 1e-12, 2.0 + 1e-9)
    lists = cKDTree(directions).query_ball_point(mean, chord)
    counts = np.fromiter((len(x) for x in lists), dtype=np.int64, count=len(lists))
    t_idx = np.repeat(np.arange(len(faces)), counts)
    r_idx = np.fromiter((i for x in lists for i in x), dtype=np.int64, count=int(counts.sum()))
    out = np.zeros(len(directions))
    if len(t_idx) == 0:
        return out
    v0, e1, e2 = tri[t_idx, 0], tri[t_idx, 1] - tri[t_idx, 0], tri[t_idx, 2] - tri[t_idx, 0]
    d = directions[r_idx]
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-300
    inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
    s = -v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = np.einsum("ij,ij->i", d, q) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    eps = 1e-10
    hit = ok & (u >= -eps) & (v >= -eps) & (u + v <= 1 + eps) & (t > 0)
    np.maximum.at(out, r_idx[hit], t[hit])
    return out


def resample_star(vertices: np.ndarray, faces: np.ndarray, n: int = 600) -> np.ndarray:
    """Template-form vertices of a closed mesh: outermost ray hit along each template direction.

    Parameters
    ----------
    vertices : (V, 3) float, mm; faces : (M, 3) int, closed, outward.
    n : template size.

    Returns
    -------
    (n, 3) float64 vertices ``r_i * u_i`` relative to the volume centroid (mm).
    """
    u = sphere_template(n).directions
    centre = volume_centroid(vertices, faces)
    radius = outermost_hits(vertices - centre, faces, u)
    if np.any(radius <= 0):
        raise MeshImportError(f"{int(np.sum(radius <= 0))} template rays from the centroid missed the surface")
    return radius[:, None] * u


def import_mesh(path: Path, scale_mm: float, n: int = 600) -> ImportedMesh:
    """One file to the template form, scaled so that its D equals the original's.

    Parameters
    ----------
    path : mesh file; scale_mm : mm per file unit.

    Returns
    -------
    ImportedMesh (vertices in mm).

    Raises
    ------
    MeshReadError or MeshImportError with the reason.
    """
    v, f = read_mesh(path)
    v = v * scale_mm
    v, f, repaired, parts = close_mesh(v, f)
    before = grain_metrics(v, f)
    star = resample_star(v, f, n)
    scale = before["D"] / min_sphere_diameter(star)
    return ImportedMesh(star * scale, before, repaired, parts, float(scale))


def _safe_name(stem: str, taken: set[str]) -> str:
    base = re.sub(r"[^A-Za-z0-9._-]", "_", stem).lstrip("._-") or "grain"
    name, k = base, 1
    while name in taken:
        k += 1
        name = f"{base}_{k}"
    taken.add(name)
    return name


def import_folder(src: Path, out: Path, unit: str = "mm", voxel_size: float | None = None, progress: bool = False) -> ImportReport:
    """Import every STL/OBJ/PLY file under ``src`` (recursively) into the grain folder ``out``.

    Parameters
    ----------
    src : folder of mesh files, a .zip archive of them (e.g. a Sand Atlas download) or one mesh
    file; out : output grain folder.
    unit : 'mm', 'um' or 'voxel' (then ``voxel_size`` is the voxel edge in mm).

    Returns
    -------
    ImportReport; the folder is written when at least one file imported.
    """
    from tqdm import tqdm

    from sandgen.data.folder import write_grain_folder

    if unit == "voxel":
        if not voxel_size or voxel_size <= 0:
            raise ValueError("--unit voxel needs a positive --voxel-size (mm per voxel)")
        scale = float(voxel_size)
    elif unit in UNITS:
        scale = UNITS[unit]
    else:
        raise ValueError(f"unknown unit '{unit}' (mm, um or voxel)")
    src = Path(src)
    if not src.exists():
        raise FileNotFoundError(f"{src} does not exist")
    if src.is_file() and src.suffix.lower() == ".zip":
        import tempfile
        import zipfile

        with tempfile.TemporaryDirectory(prefix="sandgen-import-") as tmp:
            try:
                with zipfile.ZipFile(src) as archive:
                    archive.extractall(tmp)  # member names are sanitised (no absolute or '..' paths)
            except zipfile.BadZipFile as exc:
                raise ValueError(f"{src} is not a readable zip archive ({exc})") from None
            report = import_folder(Path(tmp), out, unit=unit, voxel_size=voxel_size, progress=progress)
            for entry in report.errors + report.notes:
                entry["file"] = f"{src}:{Path(entry['file']).relative_to(tmp)}"
            if report.imported:
                meta_path = Path(out) / "meta.json"
                meta = json.loads(meta_path.read_text())
                meta["source"] = str(src)
                meta_path.write_text(json.dumps(meta, indent=2) + "\n")
            return report
    files = [src] if src.is_file() else sorted(p for p in src.rglob("*") if p.is_file())
    meshes_in = [p for p in files if p.suffix.lower().lstrip(".") in FORMATS]
    report = ImportReport(ignored=len(files) - len(meshes_in))
    faces = np.array(sphere_template(600).faces)  # one array shared by all imported grains
    names, meshes, done, sources, taken = [], [], [], [], set()
    for path in tqdm(meshes_in, desc="import", unit="mesh", disable=not progress):
        try:
            got = import_mesh(path, scale)
        except (MeshReadError, MeshImportError) as exc:
            report.errors.append({"file": str(path), "reason": str(exc)})
            continue
        except Exception as exc:  # anything else a malformed file provokes in the parsers
            report.errors.append({"file": str(path), "reason": f"{type(exc).__name__}: {exc}"})
            continue
        names.append(_safe_name(path.stem, taken))
        meshes.append((got.vertices, faces))
        done.append(got)
        sources.append(str(path.relative_to(src)) if src.is_dir() else path.name)
        if got.parts > 1:
            report.notes.append({"file": str(path), "note": f"kept the largest closed of {got.parts} parts"})
    if names:
        extra = {f"{k}_before": [g.before[k] for g in done] for k in BEFORE_KEYS}
        extra["holes_closed"] = [g.holes_closed for g in done]
        extra["parts"] = [g.parts for g in done]
        extra["resample_scale"] = [g.scale for g in done]
        extra["source"] = sources
        meta = {"kind": "imported", "source": str(src), "source_unit": unit, "scale_mm_per_unit": scale,
                "resampling": "star-shaped ray casting of the 600-direction template from the volume centroid, "
                                  "scaled to the original's D"}
        write_grain_folder(out, names, meshes, meta, extra_columns=extra)
    report.imported = names
    return report
