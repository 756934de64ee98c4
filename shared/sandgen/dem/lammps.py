"""LAMMPS input of an assembly (units si: m, kg, s; GRANULAR and RIGID packages):

- data.clumps: every sphere placed where the pour left its grain (atom_style hybrid sphere bond:
  id type x y z diameter density molecule; one molecule per grain). Each grain's spheres get the
  density that makes their masses add up to the grain's, so that gravity on them is the grain's weight.
- bodies.rigid: the grains' own mass, centroid and inertia tensor (world axes) from their meshes, read
  by fix rigid/small's infile keyword instead of summing the overlapping spheres.
- molecules/grain_NNNN.mol: each clump as a molecule template in its own frame (mass, com and
  inertia given), for inserting more of the same grains (create_atoms, fix pour).
- in.settle: granular pair style (Hooke with history, friction), gravity, the container's floor and
  cylindrical wall as granular walls; a short damped relaxation of the pour's overlaps, then
  undamped settling; thermo every 100 steps (translational and rotational kinetic energy, largest
  sphere speed); the final spheres in final.dump.

Run: lmp -in in.settle [-var relax N] [-var steps N]
"""

from __future__ import annotations

import math

import numpy as np

from sandgen.dem.model import MM, DemAssembly

UNIT = "SI (m, kg, s)"
RELAX_STEPS = 1500
SETTLE_STEPS = 2500


def _f(x: float) -> str:
    return f"{float(x):.9g}"


MASS_CLASS = 4.0  # grains within this mass ratio share an atom type (and a relaxation drag)


def mass_classes(a: DemAssembly) -> np.ndarray:
    """Atom type (1, 2, ...) of each grain: its mass class, classes MASS_CLASS apart from the lightest."""
    masses = np.array([g.mass_kg for g in a.grains])
    return 1 + np.floor(np.log(masses / masses.min()) / math.log(MASS_CLASS) + 1e-9).astype(int)


def relaxation_drag(a: DemAssembly) -> tuple[float, dict[int, float]]:
    """fix viscous gamma (kg/s per sphere) and its scale per atom type: each mass class critically
    damped on its contacts, 2 sqrt(kn m) over its spheres (median grain of the class). One drag for
    all would be unstable for light grains (gamma n dt / m > 1) or far too weak for heavy ones."""
    kn = a.contact()["kn"]
    types = mass_classes(a)
    gammas = {}
    for t in np.unique(types):
        sel = [g for g, k in zip(a.grains, types) if k == t]
        m = float(np.median([g.mass_kg for g in sel]))
        n = float(np.median([len(g.radii) for g in sel]))
        gammas[int(t)] = 2.0 * math.sqrt(kn * m) / n
    base = gammas[min(gammas)]
    return base, {t: g / base for t, g in gammas.items()}


def _data_file(a: DemAssembly) -> str:
    r = a.radius_mm * MM
    margin = 3.0 * a.d50_mm * MM
    top = a.wall_height_mm() * MM + margin
    lines = [f"sandgen assembly: {len(a.grains)} clumps, {a.n_spheres} spheres; units {UNIT}", "",
             f"{a.n_spheres} atoms", f"{int(mass_classes(a).max())} atom types", "",
             f"{_f(-r - margin)} {_f(r + margin)} xlo xhi", f"{_f(-r - margin)} {_f(r + margin)} ylo yhi",
             f"{_f(-margin)} {_f(top)} zlo zhi", "", "Atoms # hybrid sphere bond", ""]
    atom = 0
    types = mass_classes(a)
    for mol, g in enumerate(a.grains, start=1):
        centres, radii = g.world_spheres_m()
        rho = g.sphere_density()
        for c, rad in zip(centres, radii):
            atom += 1
            lines.append(f"{atom} {types[mol - 1]} {_f(c[0])} {_f(c[1])} {_f(c[2])} {_f(2 * rad)} {_f(rho)} {mol}")
    return "\n".join(lines) + "\n"


def _bodies_file(a: DemAssembly) -> str:
    lines = [f"# sandgen assembly: grain mass, centroid and inertia from the meshes; units {UNIT}",
             "# id mass xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz ixcm iycm izcm",
             str(len(a.grains))]
    for mol, g in enumerate(a.grains, start=1):
        p = g.position_mm * MM
        i = g.world_inertia_si()
        lines.append(" ".join([str(mol), _f(g.mass_kg), *map(_f, p), _f(i[0, 0]), _f(i[1, 1]), _f(i[2, 2]),
                               _f(i[0, 1]), _f(i[0, 2]), _f(i[1, 2])] + ["0"] * 9))
    return "\n".join(lines) + "\n"


def _molecule_file(g, index: int) -> str:
    c = g.centres * MM
    r = g.radii * MM
    i = g.local_inertia_si()
    rho = g.sphere_density()
    lines = [f"sandgen grain {index} ({g.source_id}): clump of {len(r)} spheres in its own frame; units {UNIT}", "",
             f"{len(r)} atoms", f"{_f(g.mass_kg)} mass", "0 0 0 com",
             f"{_f(i[0, 0])} {_f(i[1, 1])} {_f(i[2, 2])} {_f(i[0, 1])} {_f(i[0, 2])} {_f(i[1, 2])} inertia", "",
             "Coords", ""]
    lines += [f"{k + 1} {_f(x)} {_f(y)} {_f(z)}" for k, (x, y, z) in enumerate(c)]
    lines += ["", "Types", ""] + [f"{k + 1} 1" for k in range(len(r))]
    lines += ["", "Diameters", ""] + [f"{k + 1} {_f(2 * x)}" for k, x in enumerate(r)]
    lines += ["", "Masses", ""] + [f"{k + 1} {_f(rho * 4.0 / 3.0 * np.pi * x ** 3)}" for k, x in enumerate(r)]
    return "\n".join(lines) + "\n"


def _input_script(a: DemAssembly) -> str:
    p = a.contact()
    # Relaxation drag: every mass class critically damped on its contacts, so the pour's small
    # overlaps come apart without throwing grains up.
    drag, scales = relaxation_drag(a)
    scale = "".join(f" scale {t} {_f(r)}" for t, r in sorted(scales.items()) if t != 1)
    gran = f"{_f(p['kn'])} {_f(p['kt'])} {_f(p['gamma_n'])} {_f(p['gamma_t'])} {_f(p['mu'])} 1"
    r = a.radius_mm * MM
    return f"""# sandgen assembly: {len(a.grains)} grains as rigid clumps of {a.n_spheres} spheres (accuracy {a.accuracy:g})
# units {UNIT}; container: closed-bottom cylinder, inner radius {_f(r)} m, fill height {_f(a.height_mm * MM)} m
# contact: linear spring-dashpot, kn {_f(p['kn'])} N/m, restitution {p['restitution']:g}, friction {p['mu']:g}
# run: lmp -in in.settle [-var relax N] [-var steps N]
units           si
atom_style      hybrid sphere bond
atom_modify     map array
boundary        f f f
newton          off
comm_modify     vel yes
variable        relax index {RELAX_STEPS}
variable        steps index {SETTLE_STEPS}
read_data       data.clumps
neighbor        {_f(0.2 * a.d50_mm * MM)} bin
neigh_modify    delay 0 every 1 check yes exclude molecule/intra all
pair_style      gran/hooke/history {gran}
pair_coeff      * *
fix             clumps all rigid/small molecule infile bodies.rigid
fix             gravity all gravity {_f(9.81)} vector 0 0 -1
fix             floor all wall/gran hooke/history {gran} zplane 0.0 NULL
fix             wall all wall/gran hooke/history {gran} zcylinder {_f(r)}
compute         ke all ke/rigid clumps
compute         rke all erotate/rigid clumps
variable        speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute         vmax all reduce max v_speed
thermo_style    custom step atoms c_ke c_rke c_vmax
thermo_modify   norm no lost error
thermo          100
timestep        {_f(p['dt'])}
# relaxation of the pour's small overlaps, overdamped
fix             drag all viscous {_f(drag)}{scale}
run             ${{relax}}
unfix           drag
# settling under gravity
run             ${{steps}}
write_dump      all custom final.dump id mol x y z radius
"""


def lammps_files(a: DemAssembly) -> dict[str, str]:
    """The LAMMPS files of the module docstring, by relative path."""
    width = max(4, len(str(len(a.grains))))
    files = {"in.settle": _input_script(a), "data.clumps": _data_file(a), "bodies.rigid": _bodies_file(a)}
    for k, g in enumerate(a.grains):
        files[f"molecules/grain_{k:0{width}d}.mol"] = _molecule_file(g, k)
    return files
