"""A plain CSV of every grain's spheres in the pour's world positions, SI units (the column names
carry them): grain, sphere, x_m, y_m, z_m, r_m, and grains.csv beside it: grain, source_id, mass_kg,
the centroid (m) and the rotation quaternion of each grain."""

from __future__ import annotations

from sandgen.dem.model import MM, DemAssembly


def spheres_files(a: DemAssembly) -> dict[str, str]:
    rows = ["grain,sphere,x_m,y_m,z_m,r_m"]
    grains = ["grain,source_id,mass_kg,x_m,y_m,z_m,qw,qx,qy,qz"]
    for k, g in enumerate(a.grains):
        centres, radii = g.world_spheres_m()
        rows += [f"{k},{j},{c[0]!r},{c[1]!r},{c[2]!r},{r!r}" for j, (c, r) in enumerate(zip(centres.tolist(), radii.tolist()))]
        p = (g.position_mm * MM).tolist()
        q = g.rotation.tolist()
        grains.append(f"{k},{g.source_id},{g.mass_kg!r},{p[0]!r},{p[1]!r},{p[2]!r},{q[0]!r},{q[1]!r},{q[2]!r},{q[3]!r}")
    return {"spheres.csv": "\n".join(rows) + "\n", "grains.csv": "\n".join(grains) + "\n"}
