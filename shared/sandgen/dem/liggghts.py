"""LIGGGHTS input of an assembly (LIGGGHTS 3.8, units si: m, kg, s):

- templates/grain_NNNN.txt: each grain's clump in its own frame, one sphere a line (x y z r, m), read
  by `fix particletemplate/multisphere ... spheres file`;
- insertion.in: one multisphere template per grain with the grain's own mass and inertia tensor
  (from its mesh; use_density: the grain's volume is mass / density), a discrete distribution taking each once, and `fix insert/pack` filling the
  container with them;
- in.settle: granular Hertz contacts with friction, gravity, the container's floor and cylinder as
  primitive walls, fix multisphere, thermo, and the run.

LIGGGHTS 3.8 places multisphere particles only through its insertion fixes: the grains are the
pour's, their positions are drawn again by insert/pack inside the container (not the pour's).

Run: liggghts -in in.settle [-var steps N]
"""

from __future__ import annotations

import numpy as np

from sandgen.dem.model import DENSITY, MM, DemAssembly

SETTLE_STEPS = 20000
YOUNG = 5.0e6  # Pa: soft, for a time step a settling run affords
POISSON = 0.3
INSERT_HEIGHTS = 4.0  # insertion region, container heights
NTRY = 20000  # Monte Carlo tries LIGGGHTS spends on each template's own checks


def primes_above(start: int, n: int) -> list[int]:
    """The n primes after `start` (LIGGGHTS takes prime seeds above 10,000 only)."""
    out, k = [], start + 1
    while len(out) < n:
        if k % 2 and all(k % d for d in range(3, int(k ** 0.5) + 1, 2)):
            out.append(k)
        k += 1
    return out


def liggghts_files(a: DemAssembly) -> dict[str, str]:
    p = a.contact()
    width = max(4, len(str(len(a.grains))))
    files: dict[str, str] = {}
    templates, parts = [], []
    seeds = primes_above(15485863, len(a.grains) + 3)
    for k, g in enumerate(a.grains):
        name = f"templates/grain_{k:0{width}d}.txt"
        c, r = g.centres * MM, g.radii * MM
        files[name] = (f"# sandgen grain {k} ({g.source_id}): {len(r)} spheres x y z r, units SI (m)\n"
                       + "".join(f"{x!r} {y!r} {z!r} {rad!r}\n" for (x, y, z), rad in zip(c.tolist(), r.tolist())))
        i = g.local_inertia_si()
        templates.append(f"fix tpl{k} all particletemplate/multisphere {seeds[k]} atom_type 1 "
                         f"density constant {DENSITY!r} volume_limit 1e-24 nspheres {len(r)} ntry {NTRY} spheres file {name} "
                         f"scale 1.0 type {k + 1} mass {g.mass_kg!r} inertia_tensor {i[0, 0]!r} {i[0, 1]!r} "
                         f"{i[0, 2]!r} {i[1, 1]!r} {i[1, 2]!r} {i[2, 2]!r} use_density")
        parts.append(f"tpl{k} {1.0 / len(a.grains)!r}")
    r = a.radius_mm * MM
    top = max(a.wall_height_mm(), INSERT_HEIGHTS * a.height_mm) * MM  # loose insertion needs room
    files["insertion.in"] = "\n".join([
        f"# sandgen assembly: {len(a.grains)} multisphere templates (one per grain), units SI (m, kg, s)",
        *templates,
        f"fix pdd all particledistribution/discrete {seeds[-2]} {len(a.grains)} " + " ".join(parts),
        f"region fill cylinder z 0 0 {r * 0.98!r} {0.0!r} {top!r} units box",
        f"fix ins all insert/pack seed {seeds[-1]} distributiontemplate pdd insert_every once overlapcheck yes "
        f"orientation random all_in yes particles_in_region {len(a.grains)} region fill",
    ]) + "\n"
    margin = 3.0 * a.d50_mm * MM
    files["in.settle"] = f"""# sandgen assembly for LIGGGHTS: {len(a.grains)} grains as multisphere clumps of {a.n_spheres} spheres (accuracy {a.accuracy:g})
# units SI (m, kg, s); container: closed-bottom cylinder, inner radius {r!r} m, fill height {a.height_mm * MM!r} m
# run: liggghts -in in.settle [-var steps N]
variable        steps index {SETTLE_STEPS}
atom_style      sphere
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
region          box block {-r - margin!r} {r + margin!r} {-r - margin!r} {r + margin!r} {-margin!r} {top + margin!r} units box
create_box      1 box
neighbor        {0.2 * a.d50_mm * MM!r} bin
neigh_modify    delay 0
fix             m1 all property/global youngsModulus peratomtype {YOUNG!r}
fix             m2 all property/global poissonsRatio peratomtype {POISSON!r}
fix             m3 all property/global coefficientRestitution peratomtypepair 1 {p["restitution"]!r}
fix             m4 all property/global coefficientFriction peratomtypepair 1 {p["mu"]!r}
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        {_hertz_dt(a)!r}
fix             gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix             floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix             wall all wall/gran model hertz tangential history primitive type 1 zcylinder {r!r} 0.0 0.0
include         insertion.in
fix             ms all multisphere
compute         rke all erotate/multisphere
thermo_style    custom step atoms ke c_rke
thermo          1000
thermo_modify   lost ignore norm no
run             ${{steps}}
write_dump      all custom final.dump id x y z radius
"""
    return files


def _hertz_dt(a: DemAssembly) -> float:
    """A fifth of the Rayleigh time step of the smallest sphere (quartz density, the soft modulus)."""
    rmin = min(float(g.radii.min()) for g in a.grains) * MM
    shear = YOUNG / (2.0 * (1.0 + POISSON))
    rayleigh = np.pi * rmin * np.sqrt(2650.0 / shear) / (0.1631 * POISSON + 0.8766)
    return float(0.2 * rayleigh)
