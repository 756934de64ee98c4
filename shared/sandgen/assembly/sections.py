"""Cross-sections of an assembly along x, y and z as PNG images (matplotlib, trimesh mesh slices)."""

from __future__ import annotations

import io

import numpy as np

AXES = {"x": 0, "y": 1, "z": 2}


def section_polygons(world: list[np.ndarray], faces: list[np.ndarray], axis: str, offset: float) -> list:
    """Shapely polygons (in the plane's 2D coordinates, mm) where the plane `axis` = offset cuts the grains.

    The plane coordinates are (y, z) for x, (x, z) for y and (x, y) for z.
    """
    import trimesh
    from shapely.geometry import Polygon

    k = AXES[axis]
    keep = [i for i in range(3) if i != k]
    normal = np.zeros(3)
    normal[k] = 1.0
    origin = normal * offset
    polys = []
    for v, f in zip(world, faces):
        if not (v[:, k].min() < offset < v[:, k].max()):
            continue
        lines = trimesh.intersections.mesh_plane(trimesh.Trimesh(v, f, process=False), normal, origin)
        if len(lines) < 3:
            continue
        path = trimesh.load_path(lines[:, :, keep])
        polys.extend(path.polygons_full)
        if not path.polygons_full:  # an open loop from a non-watertight grain: its outline
            pts = lines[:, 0, :][:, keep]
            if len(pts) >= 3:
                polys.append(Polygon(pts).convex_hull)
    return polys


def section_png(world: list[np.ndarray], faces: list[np.ndarray], axis: str, offset: float,
                radius_mm: float, height_mm: float) -> bytes:
    """PNG bytes of one cross-section: grain cuts filled, the container outline drawn."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle
    from matplotlib.patches import Polygon as Patch

    aspect = 1.0 if axis == "z" else min(3.0, max(0.4, 1.2 * height_mm / (2.1 * radius_mm)))
    fig, ax = plt.subplots(figsize=(5, 1.0 + 4 * aspect), dpi=120)
    for p in section_polygons(world, faces, axis, offset):
        ax.add_patch(Patch(np.asarray(p.exterior.coords), closed=True, facecolor="#c8a165", edgecolor="#5a4326",
                           linewidth=0.3))
        for hole in p.interiors:
            ax.add_patch(Patch(np.asarray(hole.coords), closed=True, facecolor="white", edgecolor="none"))
    if axis == "z":
        ax.add_patch(Circle((0, 0), radius_mm, fill=False, edgecolor="k", linewidth=1))
        ax.set_xlim(-1.05 * radius_mm, 1.05 * radius_mm)
        ax.set_ylim(-1.05 * radius_mm, 1.05 * radius_mm)
    else:
        ax.add_patch(Rectangle((-radius_mm, 0), 2 * radius_mm, height_mm, fill=False, edgecolor="k", linewidth=1))
        ax.set_xlim(-1.05 * radius_mm, 1.05 * radius_mm)
        ax.set_ylim(-0.05 * height_mm, 1.15 * height_mm)
    ax.set_aspect("equal")
    names = {"x": ("y (mm)", "z (mm)"), "y": ("x (mm)", "z (mm)"), "z": ("x (mm)", "y (mm)")}[axis]
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_title(f"section {axis} = {offset:.3f} mm")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()


def all_sections(world: list[np.ndarray], faces: list[np.ndarray], radius_mm: float,
                 height_mm: float) -> dict[str, bytes]:
    """{"section_x.png": ..., "section_y.png": ..., "section_z.png": ...}: planes through the axis
    (x = 0, y = 0) and at half the container height."""
    offsets = {"x": 0.0, "y": 0.0, "z": 0.5 * height_mm}
    return {f"section_{a}.png": section_png(world, faces, a, o, radius_mm, height_mm) for a, o in offsets.items()}
