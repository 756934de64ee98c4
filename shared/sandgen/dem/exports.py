"""The DEM exports of an assembly bundle: which codes there are, the clumps of the grains used, and
the files of each code under dem/<code>/ in the bundle."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

EXPORT_CODES = ("lammps", "liggghts", "yade", "spheres")


def check_codes(codes) -> tuple[str, ...]:
    """The asked codes, deduplicated in EXPORT_CODES order; ValueError naming an unknown one."""
    asked = [codes] if isinstance(codes, str) else list(codes)
    unknown = [c for c in asked if c not in EXPORT_CODES]
    if unknown:
        raise ValueError(f"unknown export {unknown[0]!r}: the exports are {', '.join(EXPORT_CODES)}")
    return tuple(c for c in EXPORT_CODES if c in asked)


def parse_codes(text: str) -> tuple[str, ...]:
    """A comma-separated list of codes (`lammps,yade`) as check_codes gives it."""
    return check_codes([c.strip() for c in text.split(",") if c.strip()])


def code_files(assembly, code: str) -> dict[str, str]:
    """Files of one code, by path relative to its folder."""
    if code == "lammps":
        from sandgen.dem.lammps import lammps_files

        return lammps_files(assembly)
    if code == "liggghts":
        from sandgen.dem.liggghts import liggghts_files

        return liggghts_files(assembly)
    if code == "yade":
        from sandgen.dem.yade import yade_files

        return yade_files(assembly)
    if code == "spheres":
        from sandgen.dem.spheres import spheres_files

        return spheres_files(assembly)
    raise ValueError(f"unknown export {code!r}")


def clump_summary(clumps) -> dict:
    """Sphere counts and errors of a set of clumps (medians, 95th percentiles of the magnitudes, max)."""
    out = {}
    for key in ("n_spheres", "volume_error", "inertia_error", "surface_mean_d", "surface_max_d"):
        x = np.array([c.errors[key] if key != "n_spheres" else c.n_spheres for c in clumps], dtype=np.float64)
        mag = np.abs(x)
        out[key] = {"median": float(np.median(x)), "p95_abs": float(np.percentile(mag, 95)), "max_abs": float(mag.max())}
    return out


def dem_members(grains, local_meshes, faces_of, position, rotation, d_mm, container, accuracy: float,
                codes: tuple[str, ...], clumps_for: Callable | None = None) -> tuple[dict[str, str], dict]:
    """The bundle members (dem/<code>/<file>) and the summary (manifest and metrics) of the exports.

    grains : the PoolGrains used (meshes in their own frames); local_meshes : their vertices centred at
    the volume centroid as the pour placed them; faces_of : their faces; position (n, 3) mm, rotation
    (n, 4) from the pour; d_mm : their D; container : the Container; clumps_for(grains) -> their
    clumps in the pool meshes' frames (None: computed here).
    """
    from sandgen.assembly.metrics import centroid
    from sandgen.dem.clumps import make_clump
    from sandgen.dem.model import dem_assembly

    if clumps_for is not None:
        clumps = clumps_for(grains)
    else:
        clumps = [make_clump(g.vertices, g.faces, accuracy, d_mm=d) for g, d in zip(grains, d_mm)]
    local_clumps = [c.shifted(-centroid(np.asarray(g.vertices, dtype=np.float64), np.asarray(g.faces)))
                    for c, g in zip(clumps, grains)]
    asm = dem_assembly(local_clumps, [(v, f) for v, f in zip(local_meshes, faces_of)], position, rotation, d_mm,
                       container.radius_mm, container.height_mm, accuracy, [g.id for g in grains])
    members = {}
    for code in codes:
        for name, text in code_files(asm, code).items():
            members[f"dem/{code}/{name}"] = text
    contact = asm.contact()
    summary = {"codes": list(codes), "accuracy": accuracy, "grains": len(asm.grains), "spheres": asm.n_spheres,
               "units": "SI (m, kg, s)", "density_kg_m3": asm.grains[0].mass_kg / (asm.grains[0].volume_mm3 * 1e-9),
               "contact": contact, "clumps": clump_summary(clumps)}
    return members, summary
