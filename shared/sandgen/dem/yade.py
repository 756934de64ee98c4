"""A YADE script (yade 2023) that builds the assembly: every grain a clump of its spheres where the pour
left it, with the grain's own mass and principal moments (from its mesh), the container's floor as
a wall and its cylinder as facets; gravity; it settles for a number of steps and writes the clumps'
final positions. Units SI (m, kg, s).

Run: yade -n -x settle.py [STEPS]
"""

from __future__ import annotations

import numpy as np

from sandgen.dem.model import MM, DemAssembly

SETTLE_STEPS = 3000


def _clumps_table(a: DemAssembly) -> str:
    lines = []
    for g in a.grains:
        centres, radii = g.world_spheres_m()
        spheres = ", ".join(f"({c[0]!r}, {c[1]!r}, {c[2]!r}, {r!r})" for c, r in zip(centres.tolist(), radii.tolist()))
        moments = np.sort(np.linalg.eigvalsh(g.local_inertia_si())).tolist()
        lines.append(f"    ({g.mass_kg!r}, {moments!r}, [{spheres}]),")
    return "\n".join(lines)


def yade_files(a: DemAssembly) -> dict[str, str]:
    p = a.contact()
    r = a.radius_mm * MM
    wall = a.wall_height_mm() * MM
    script = f'''# sandgen assembly for YADE: {len(a.grains)} grains as clumps of {a.n_spheres} spheres (accuracy {a.accuracy:g})
# units SI (m, kg, s); container: closed-bottom cylinder, inner radius {r!r} m, fill height {a.height_mm * MM!r} m
# run: yade -n -x settle.py [STEPS]; writes final.csv (grain, x, y, z of each clump, m) and the kinetic energy
import sys
from yade import geom, utils

STEPS = int(sys.argv[1]) if len(sys.argv) > 1 else {SETTLE_STEPS}
# (mass kg, principal moments kg m^2, spheres (x, y, z, r) m) per grain
GRAINS = [
{_clumps_table(a)}
]
mat = O.materials.append(FrictMat(young={p["kn"] / (a.d50_mm * MM)!r}, poisson=0.3, frictionAngle={np.arctan(p["mu"])!r}, density=2650.0))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=mat))
O.bodies.append(geom.facetCylinder(center=(0, 0, {wall / 2!r}), radius={r!r}, height={wall!r}, segmentsNumber=48, wallMask=4, material=mat))
clumps = []
for mass, moments, spheres in GRAINS:
    cid, _ = O.bodies.appendClumped([utils.sphere((x, y, z), rad, material=mat) for x, y, z, rad in spheres])
    b = O.bodies[cid]
    # the grain's own mass; the spheres' inertia scaled to it (YADE keeps the clump's principal axes)
    scale = mass / b.state.mass
    b.state.mass = mass
    b.state.inertia = b.state.inertia * scale
    clumps.append(cid)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.3),
]
O.dt = 0.5 * utils.PWaveTimeStep()
ke0 = utils.kineticEnergy()
O.run(STEPS, True)
with open("final.csv", "w") as out:
    out.write("grain,x_m,y_m,z_m\\n")
    for k, cid in enumerate(clumps):
        pos = O.bodies[cid].state.pos
        out.write(f"{{k}},{{pos[0]!r}},{{pos[1]!r}},{{pos[2]!r}}\\n")
print("SANDGEN_YADE steps", O.iter, "dt", O.dt, "kinetic_energy", utils.kineticEnergy(), "clumps", len(clumps))
'''
    return {"settle.py": script}
