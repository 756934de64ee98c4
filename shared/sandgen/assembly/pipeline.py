"""One assembly from a grain pool: pour (Blender, child process), strike off, check, measure, bundle."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np

from sandgen.assembly import metrics as am
from sandgen.assembly.deposition import (Container, DepositionError, InterpenetrationError, PourParams, PourResult,
                                         run_pour)
from sandgen.assembly.selection import PoolGrain, expected_count


#: Pours of one assembly: a pour whose settled grains interpenetrate too deeply is poured again at twice
#: the solver substeps (a finer time step resolves the contacts the coarser one let overlap).
POUR_ATTEMPTS = 2


def _grain_metrics(g: PoolGrain) -> dict:
    """D, C, F, E, volume of a pool grain: its stored metrics where complete, else measured."""
    if all(k in g.metrics for k in ("D", "C", "F", "E", "volume")):
        return {k: float(g.metrics[k]) for k in ("D", "C", "F", "E", "volume")}
    from sandgen.geometry.metrics import grain_metrics

    m = grain_metrics(g.vertices, g.faces)
    return {k: float(m[k]) for k in ("D", "C", "F", "E", "volume")}


def measure(world: list[np.ndarray], faces: list[np.ndarray], position: np.ndarray, container: Container,
            median_d: float, contact_tol_d: float) -> tuple[dict, list[tuple[int, int, float]]]:
    """Checks and metrics of a settled assembly: grains in world coordinates (mm), their volume
    centroids position (n, 3) mm.

    Raises DepositionError when a grain is outside the container, InterpenetrationError when neighbours
    interpenetrate by more than MAX_INTERPENETRATION_D x median D.

    Returns
    -------
    (metrics dict, contact edges (i, j, gap_mm) at the chosen tolerance).
    """
    wall_tol = container.radius_mm * (1 / np.cos(np.pi / 48) - 1) + 0.05 * median_d
    bad = am.containment_violations(world, position, container.radius_mm, container.height_mm, wall_tol)
    if bad:
        raise DepositionError(f"{len(bad)} grains outside the container: " + "; ".join(bad[:3]))
    slack = max(am.CONTACT_TOLERANCES_D) * median_d
    pairs, gaps = am.pair_gaps(world, position, slack)
    deepest = float(max(0.0, -gaps.min())) if len(gaps) else 0.0
    if deepest > am.MAX_INTERPENETRATION_D * median_d:
        raise InterpenetrationError(f"interpenetration {deepest:.4g} mm between neighbours exceeds "
                                    f"{am.MAX_INTERPENETRATION_D:.0%} of the median D ({median_d:.4g} mm)")
    # Porosity below the rough top (one median D under the rim), and in a central sub-volume away from
    # the wall by w_r and from the floor and that top by w_z. None where a region is empty.
    top = container.height_mm - median_d
    w_r = min(2.0 * median_d, container.radius_mm / 3.0)
    w_z = min(2.0 * median_d, top / 4.0)
    porosity = central = None
    if top > 0:
        solid, region = am.solid_volume(world, faces, container.radius_mm, 0.0, top)
        c_solid, c_region = am.solid_volume(world, faces, container.radius_mm - w_r, w_z, top - w_z)
        porosity, central = 1.0 - solid / region, 1.0 - c_solid / c_region
    graph = am.contact_graph(len(world), pairs, gaps, contact_tol_d * median_d)
    by_tol = {}
    for t in am.CONTACT_TOLERANCES_D:
        g = am.contact_graph(len(world), pairs, gaps, t * median_d)
        by_tol[f"{t:g}"] = 2.0 * g.number_of_edges() / len(world)
    out = {
        "grains": len(world),
        "porosity": porosity,
        "porosity_region": {"radius_mm": container.radius_mm, "z_mm": [0.0, top]},
        "porosity_central": central,
        "porosity_central_region": {"radius_mm": container.radius_mm - w_r, "z_mm": [w_z, top - w_z]},
        **am.graph_metrics(graph),
        "contact_tolerance_mm": contact_tol_d * median_d,
        "contact_tolerance_median_d": contact_tol_d,
        "CN_by_tolerance_median_d": by_tol,
        "max_interpenetration_mm": deepest,
        "max_interpenetration_median_d": deepest / median_d,
    }
    edges = [(int(i), int(j), float(d)) for (i, j), d in zip(pairs, gaps) if d <= contact_tol_d * median_d]
    return out, edges


def _centred(grains: list[PoolGrain]) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Each pool grain's vertices centred at its volume centroid (mm), and its faces."""
    local, faces = [], []
    for g in grains:
        v, f = np.asarray(g.vertices, dtype=np.float64), np.asarray(g.faces, dtype=np.int64)
        local.append(v - am.centroid(v, f))
        faces.append(f)
    return local, faces


def _struck_off(position: np.ndarray, container: Container) -> list[int]:
    """The poured grains that settled within the container's height (the rest are struck off);
    DepositionError when fewer than two did."""
    keep = [k for k in range(len(position)) if position[k, 2] <= container.height_mm]
    if len(keep) < 2:
        raise DepositionError("fewer than two grains settled in the container")
    return keep


def _grain_rows(grains: list[PoolGrain], gm: list[dict], used_kept, position: np.ndarray,
                rotation: np.ndarray) -> list[dict]:
    """grains.csv's rows: each kept grain's source, measures, position and rotation."""
    rows = []
    for k, i in enumerate(used_kept):
        q, p = rotation[k], position[k]
        rows.append({"id": k, "source_id": grains[i].id, **{x: gm[i][x] for x in ("D", "C", "F", "E", "volume")},
                     "x": p[0], "y": p[1], "z": p[2], "qw": q[0], "qx": q[1], "qy": q[2], "qz": q[3]})
    return rows


def _manifest(source: dict | None, container: Container, thickness: float, params: PourParams) -> dict:
    """The bundle manifest's description of the assembly (the DEM exports add theirs)."""
    return {
        "kind": "sandgen assembly",
        "source": source or {},
        "container": {"diameter_mm": container.diameter_mm, "height_mm": container.height_mm,
                      "wall_thickness_mm": thickness},
        "engine": "Blender rigid body (bpy), convex hull collision" if params.collision == "convex_hull"
        else "Blender rigid body (bpy), mesh collision",
        "positions": "grains.csv x, y, z: world position (mm) of each grain's volume centroid; qw..qz: "
                     "rotation from the source mesh centred at its centroid",
    }


@dataclasses.dataclass
class CheckedPour:
    """A pour that passed its checks: the pour's result, the indices (into result.used) of the grains
    kept after the strike-off and their pool indices, their world meshes and faces, the metrics and
    contact edges of `measure`, and the settings and number of pours it took."""

    result: PourResult
    keep: list[int]
    used_kept: np.ndarray
    world: list[np.ndarray]
    faces: list[np.ndarray]
    metrics: dict
    edges: list[tuple[int, int, float]]
    params: PourParams
    attempts: int


def _checked_pour(local, faces, gm, volumes, container, median_d, expected, params, contact_tol_d, wave,
                  progress) -> CheckedPour:
    """Pour, strike off and check; a pour that fails the interpenetration check alone is poured again
    at twice the substeps, up to POUR_ATTEMPTS pours (the last failure is raised)."""
    attempt = 1
    while True:
        result = run_pour(list(zip(local, faces)), volumes, container, median_d, expected, params, wave)
        world_all = am.world_vertices([local[i] for i in result.used], result.position, result.rotation)
        keep = _struck_off(result.position, container)
        used_kept = result.used[keep]
        world, kfaces = [world_all[k] for k in keep], [faces[i] for i in used_kept]
        if progress:
            progress({"stage": "measure", "grains": len(world)})
        med_used = float(np.median([gm[i]["D"] for i in used_kept]))
        try:
            metrics, edges = measure(world, kfaces, result.position[keep], container, med_used, contact_tol_d)
            return CheckedPour(result, keep, used_kept, world, kfaces, metrics, edges, params, attempt)
        except InterpenetrationError as exc:
            if attempt == POUR_ATTEMPTS:
                raise
            if progress:
                progress({"stage": "repour", "reason": str(exc), "substeps": 2 * params.substeps})
            params = dataclasses.replace(params, substeps=2 * params.substeps)
            attempt += 1


def _pour_figures(pour: CheckedPour, gm: list[dict], expected: int, container: Container, seed: int) -> dict:
    """The metrics of the pour beside `measure`'s: counts, solid volume, container, the kept grains'
    size and shape statistics, the pour's own report and its settings."""
    from sandgen.geometry.stats import summary

    kept = pour.used_kept
    D, C, F, E = (np.array([gm[i][k] for i in kept]) for k in ("D", "C", "F", "E"))
    return {
        "grains_poured": len(pour.result.used),
        "grains_struck_off": int(len(pour.result.used) - len(kept)),
        "expected_grains": int(expected),
        "solid_volume_mm3": float(sum(gm[i]["volume"] for i in kept)),
        "container": {"diameter_mm": container.diameter_mm, "height_mm": container.height_mm},
        "grain_stats": summary(D, C, F, E),
        "pour": {**pour.result.report, "substeps": pour.params.substeps, "attempts": pour.attempts},
        "seed": int(seed),
    }


def _dem_members(grains, local, faces, gm, used_kept, position, rotation, container, accuracy, codes,
                 clumps_for) -> tuple[dict, dict]:
    """The bundle's dem/ members and their summary for the kept grains (sandgen.dem.exports)."""
    from sandgen.dem.exports import dem_members

    return dem_members([grains[i] for i in used_kept], [local[i] for i in used_kept],
                       faces_of=[faces[i] for i in used_kept], position=position, rotation=rotation,
                       d_mm=[gm[i]["D"] for i in used_kept], container=container, accuracy=accuracy, codes=codes,
                       clumps_for=clumps_for)


def build_assembly(grains: list[PoolGrain], container: Container, seed: int, fmt: str, out_zip: str | Path,
                   progress: Callable[[dict], None] | None = None, params: PourParams | None = None,
                   contact_tol_d: float = am.DEFAULT_CONTACT_TOLERANCE_D, source: dict | None = None,
                   exports: tuple[str, ...] | list[str] = (), clump_accuracy: float | None = None,
                   clumps_for: Callable[[list[PoolGrain]], list] | None = None) -> dict:
    """Pour a pool of grains into the container and write the bundle.

    Parameters
    ----------
    grains : the pool, in the order the pour may use them (more than needed; the pour stops at the
        fill height). container : the cylinder (mm). seed : seed of drop positions and orientations.
    fmt : a format of sandgen.geometry.io.MESH_FORMATS for the bundle meshes. out_zip : bundle path (written only on success).
    progress : called with {"stage": ..., ...} dicts (each wave of the pour, then the measuring).
    params : pour settings (PourParams defaults). contact_tol_d : contact tolerance, fraction of median D.
    source : description of where the grains came from (goes into the manifest).
    exports : DEM codes whose decks the bundle carries under dem/ (sandgen.dem.exports.EXPORT_CODES).
    clump_accuracy : accuracy of the grains' clumps (sandgen.dem.clumps; default DEFAULT_ACCURACY).
    clumps_for : gives the clumps of the grains used, in the frames of their pool meshes (e.g. read
        from the catalog); by default each is computed here.

    Returns
    -------
    The metrics dict (as metrics.json). Raises DepositionError(reason) on a failed or exploded pour
    or an assembly that fails its checks; no bundle is written then.
    """
    from sandgen.assembly.bundle import container_mesh, write_bundle
    from sandgen.assembly.sections import all_sections
    from sandgen.geometry.io import mesh_format

    fmt = mesh_format(fmt).name
    if not grains:
        raise ValueError("no grains to pour")
    if exports:
        from sandgen.dem.clumps import DEFAULT_ACCURACY, check_accuracy
        from sandgen.dem.exports import check_codes

        exports = check_codes(exports)
        clump_accuracy = check_accuracy(DEFAULT_ACCURACY if clump_accuracy is None else clump_accuracy)
    params = dataclasses.replace(params or PourParams(), seed=int(seed))
    gm = [_grain_metrics(g) for g in grains]
    local, faces = _centred(grains)
    volumes = np.array([m["volume"] for m in gm])
    median_d = float(np.median([m["D"] for m in gm]))
    expected = expected_count(container.volume_mm3, float(volumes.mean()))

    def wave(report: dict) -> None:
        if progress:
            progress({"stage": "pour", **report})

    pour = _checked_pour(local, faces, gm, volumes, container, median_d, expected, params, contact_tol_d, wave,
                         progress)
    params, used_kept, world, kfaces = pour.params, pour.used_kept, pour.world, pour.faces
    position, rotation = pour.result.position[pour.keep], pour.result.rotation[pour.keep]
    out = {**pour.metrics, **_pour_figures(pour, gm, expected, container, seed)}
    rows = _grain_rows(grains, gm, used_kept, position, rotation)
    if progress:
        progress({"stage": "bundle", "grains": len(world)})
    images = all_sections(world, kfaces, container.radius_mm, container.height_mm)
    thickness = max(2.0 * median_d, 0.05 * container.diameter_mm)
    manifest = _manifest(source, container, thickness, params)
    extra = {}
    if exports:
        if progress:
            progress({"stage": "clumps", "grains": len(world)})
        extra, out["dem"] = _dem_members(grains, local, faces, gm, used_kept, position, rotation, container,
                                         clump_accuracy, exports, clumps_for)
        manifest["dem"] = out["dem"]
    write_bundle(out_zip, fmt, world, kfaces, container_mesh(container.radius_mm, container.height_mm, thickness),
                 rows, out, pour.edges, images, manifest, extra)
    return out
