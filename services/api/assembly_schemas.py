"""Request and response schemas of the assembly routes."""

from __future__ import annotations

from datetime import datetime
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from sandgen.dem.clumps import ACCURACY_RANGE, DEFAULT_ACCURACY
from sandgen.geometry.io import DEFAULT_FORMAT
from services.api.schemas import MeshFormatName, Text, _utc


class SizeRange(BaseModel):
    model_config = ConfigDict(extra="forbid")

    d_min: float | None = Field(default=None, gt=0, le=100, description="Smallest D, mm (inclusive).")
    d_max: float | None = Field(default=None, gt=0, le=100, description="Largest D, mm (inclusive).")

    @model_validator(mode="after")
    def ordered(self):
        if self.d_min is not None and self.d_max is not None and self.d_min > self.d_max:
            raise ValueError("d_min must not exceed d_max")
        return self


Range01 = tuple[float, float]


class ShapeRange(BaseModel):
    """C, F, E ranges [lo, hi] within [0, 1]; an omitted one is open."""

    model_config = ConfigDict(extra="forbid")

    C: Range01 | None = None
    F: Range01 | None = None
    E: Range01 | None = None

    @model_validator(mode="after")
    def ordered(self):
        for name in ("C", "F", "E"):
            r = getattr(self, name)
            if r is not None and not (0.0 <= r[0] <= r[1] <= 1.0):
                raise ValueError(f"{name} must be [lo, hi] with 0 <= lo <= hi <= 1")
        return self


class ContainerSpec(BaseModel):
    """Closed-bottom cylinder, mm (the paper's defaults)."""

    model_config = ConfigDict(extra="forbid")

    diameter_mm: float = Field(default=1.4, gt=0.05, le=20.0)
    height_mm: float = Field(default=2.5, gt=0.05, le=20.0)


ExportCode = Literal["lammps", "liggghts", "yade", "spheres"]


class AssemblyRequest(BaseModel):
    """Pour grains of a targeted size and shape into a container and return the settled assembly."""

    model_config = ConfigDict(extra="forbid")

    size: SizeRange | None = None
    shape: ShapeRange | None = None
    container: ContainerSpec = Field(default_factory=ContainerSpec)
    source: Literal["catalog", "reference"] = "catalog"
    model: Text | None = Field(default=None, max_length=128, description=(
        "Model name (GET /models): the grains the catalog lacks are generated with it, and only its grains are "
        "poured. Omitted: any catalog grains, and the default model for the grains they lack."))
    seed: int = Field(default=0, ge=0, le=2**31 - 1, strict=True)
    format: MeshFormatName = Field(default=DEFAULT_FORMAT, description="Mesh format of the bundle.")
    exports: list[ExportCode] = Field(default_factory=list, max_length=4, description=(
        "DEM decks the bundle carries under dem/<code>/ (SI units): lammps (data file, molecule files, "
        "input script), liggghts (multisphere templates, insertion file, input script), yade (a Python "
        "script), spheres (a CSV of every grain's spheres). Each grain becomes a clump of spheres."))
    clump_accuracy: float = Field(default=DEFAULT_ACCURACY, ge=ACCURACY_RANGE[0], le=ACCURACY_RANGE[1], description=(
        "Fraction of each grain's volume its inscribed spheres fill before the clump is matched to the "
        "grain's volume: higher gives more spheres per grain and a closer surface."))


class AssemblyOut(BaseModel):
    """An assembly: status (queued, waiting_for_grains, running, done, failed, cancelled), progress 0..1, metrics."""

    id: str
    status: Literal["queued", "waiting_for_grains", "running", "done", "failed", "cancelled"]
    progress: float
    params: dict
    metrics: dict | None = None
    error: str | None = None
    generation_job_id: str | None = None
    created_at: datetime
    updated_at: datetime
    url: str
    bundle_url: str | None = None

    _utc = field_validator("created_at", "updated_at")(lambda cls, v: _utc(v))
