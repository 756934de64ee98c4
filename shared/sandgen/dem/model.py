"""A poured assembly as a DEM code sees it: clumps placed where the Blender pour left the grains, in SI
units (m, kg, s), with the grains' own mass and inertia, the container, and contact parameters.

Contact parameters are chosen from the assembly, not the mineral: a linear spring-dashpot whose
normal stiffness lets the weight of a full column of grains press a contact by OVERLAP_UNDER_WEIGHT of
D50 (quartz stiffness would need a time step hundreds of times smaller for the same settling), a
damping that gives a normal restitution RESTITUTION, tangential stiffness 2/7 of the normal, and a
time step of 1/30 of the contact time of the lightest grain.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sandgen.assembly.metrics import quat_to_matrix
from sandgen.dem.clumps import Clump

DENSITY = 2650.0  # kg/m^3, quartz
GRAVITY = 9.81  # m/s^2
FRICTION = 0.5
RESTITUTION = 0.2
OVERLAP_UNDER_WEIGHT = 0.001  # of D50
MM = 1e-3  # m per mm


@dataclass
class DemGrain:
    """One grain: its clump in its local frame (centres (k, 3) mm about the volume centroid, radii (k,)
    mm), its mesh volume (mm^3) and inertia tensor about the centroid at unit density in the local
    frame (mm^5), its world position (mm) and rotation (w, x, y, z), D (mm), and its source id."""

    centres: np.ndarray
    radii: np.ndarray
    volume_mm3: float
    inertia_mm5: np.ndarray
    position_mm: np.ndarray
    rotation: np.ndarray
    d_mm: float
    source_id: str = ""

    @property
    def matrix(self) -> np.ndarray:
        return quat_to_matrix(self.rotation)[0]

    @property
    def mass_kg(self) -> float:
        return DENSITY * self.volume_mm3 * MM ** 3

    def world_spheres_m(self) -> tuple[np.ndarray, np.ndarray]:
        """Sphere centres (k, 3) and radii (k,) in world coordinates, m."""
        return (self.centres @ self.matrix.T + self.position_mm) * MM, self.radii * MM

    def world_inertia_si(self) -> np.ndarray:
        """Inertia tensor (3, 3) about the centroid in world axes, kg m^2."""
        r = self.matrix
        return DENSITY * (r @ self.inertia_mm5 @ r.T) * MM ** 5

    def local_inertia_si(self) -> np.ndarray:
        return DENSITY * self.inertia_mm5 * MM ** 5

    def sphere_density(self) -> float:
        """Density (kg/m^3) that makes the spheres' masses, overlaps counted twice as a code counts
        them, add up to the grain's mass (so that gravity on the spheres is gravity on the grain)."""
        return self.mass_kg / float(np.sum(4.0 / 3.0 * np.pi * (self.radii * MM) ** 3))


@dataclass
class DemAssembly:
    """The grains and the container (closed-bottom cylinder: inner radius, fill height, mm) of a pour."""

    grains: list[DemGrain]
    radius_mm: float
    height_mm: float
    accuracy: float
    source: str = ""

    @property
    def d50_mm(self) -> float:
        return float(np.median([g.d_mm for g in self.grains]))

    @property
    def n_spheres(self) -> int:
        return int(sum(len(g.radii) for g in self.grains))

    def wall_height_mm(self) -> float:
        """Height of the simulated wall: the container plus room for grains bounced up."""
        return self.height_mm + 3.0 * self.d50_mm

    def contact(self) -> dict:
        """Contact parameters (SI) of the module docstring: kn, kt (N/m), gamma_n, gamma_t (1/s), mu,
        restitution, dt (s)."""
        masses = np.array([g.mass_kg for g in self.grains])
        m50 = float(np.median(masses))
        d50 = self.d50_mm * MM
        column = self.height_mm / self.d50_mm + 1.0
        kn = m50 * GRAVITY * column / (OVERLAP_UNDER_WEIGHT * d50)
        ln_e = math.log(RESTITUTION)
        zeta = -ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
        gamma_n = 2.0 * zeta * math.sqrt(kn / (0.5 * m50))
        t_contact = math.pi * math.sqrt(0.5 * float(masses.min()) / kn)
        return {"kn": kn, "kt": 2.0 / 7.0 * kn, "gamma_n": gamma_n, "gamma_t": 0.5 * gamma_n, "mu": FRICTION,
                "restitution": RESTITUTION, "dt": t_contact / 30.0, "t_contact": t_contact}


def dem_assembly(clumps: list[Clump], local_meshes: list[tuple[np.ndarray, np.ndarray]], position_mm: np.ndarray,
                 rotation: np.ndarray, d_mm: list[float], radius_mm: float, height_mm: float, accuracy: float,
                 source_ids: list[str] | None = None, source: str = "") -> DemAssembly:
    """The DemAssembly of a pour: `clumps` in the frames of `local_meshes` (each centred at its volume
    centroid, as the pour placed them), positions (n, 3) mm and rotations (n, 4) from the pour."""
    from sandgen.dem.clumps import mesh_mass_properties

    grains = []
    for k, (clump, (v, f)) in enumerate(zip(clumps, local_meshes)):
        volume, com, inertia = mesh_mass_properties(v, f)
        grains.append(DemGrain(centres=clump.centres - com, radii=clump.radii, volume_mm3=volume, inertia_mm5=inertia,
                               position_mm=np.asarray(position_mm[k], dtype=np.float64) + quat_to_matrix(rotation[k])[0] @ com,
                               rotation=np.asarray(rotation[k], dtype=np.float64), d_mm=float(d_mm[k]),
                               source_id=(source_ids[k] if source_ids else str(k))))
    return DemAssembly(grains, float(radius_mm), float(height_mm), float(accuracy), source)
