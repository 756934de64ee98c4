"""Request and response schemas of the HTTP API (lengths in mm)."""

from __future__ import annotations

import re
from datetime import datetime, timezone
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, field_validator
from pydantic.fields import FieldInfo

from sandgen.catalog.queries import NUMBER
from sandgen.config import MAX_GENERATE_N
from sandgen.geometry.io import FORMATS

#: A mesh format name, as routes and requests take it (sandgen.geometry.io.MESH_FORMATS).
MeshFormatName = Literal[FORMATS]

MAX_STEPS = 1000
#: The samplers of sandgen.model.samplers.SAMPLERS (a test keeps the two equal).
SamplerName = Literal["ancestral", "respaced", "ddim"]


def printable(value: str | None) -> str | None:
    """A text value without control characters (NUL included) or lone surrogates (ValueError)."""
    if value is not None:
        for ch in value:
            code = ord(ch)
            if code < 0x20 or 0x7F <= code < 0xA0 or 0xD800 <= code < 0xE000:
                raise ValueError("must not contain control characters or lone surrogates")
    return value


#: A request's free text: printable characters only (a NUL reaching PostgreSQL is a 500).
Text = Annotated[str, AfterValidator(printable)]

_INTEGER = re.compile(r"[+-]?[0-9]+")


def integer_text(value):
    """A query integer as plain decimal digits (Python's int() also takes `1_0`, ` 10 `)."""
    if isinstance(value, str) and not _INTEGER.fullmatch(value):
        raise ValueError("must be a decimal integer")
    return value


def number_text(value):
    """A query number in JSON's notation (no `1_0`, `nan`, `inf`, `0x10`, spaces)."""
    if isinstance(value, str) and not NUMBER.fullmatch(value):
        raise ValueError("must be a decimal number")
    return value


def _utc(value: datetime | None) -> datetime | None:
    """SQLite hands back naive datetimes: they are UTC."""
    if value is not None and value.tzinfo is None:
        return value.replace(tzinfo=timezone.utc)
    return value


def _bound(description: str, unit_interval: bool = True) -> FieldInfo:
    """An optional bound of a box: a finite JSON number (not `true`, not `"0.5"`), >= 0, and <= 1 for
    C/F/E and convexity."""
    return Field(default=None, ge=0, le=1 if unit_interval else None, strict=True, allow_inf_nan=False,
                 description=description)


#: The box fields of a generation request (the filter of GET /grains less model and job), besides `cfe`.
BOX_BOUNDS = ("d_min", "d_max", "c_min", "c_max", "f_min", "f_max", "e_min", "e_max", "convexity_min", "convexity_max")


class GenerateRequest(BaseModel):
    """Ask for n new grains of a model; they are generated, meshed, measured and catalogued.

    With any bound of the box (D, C/F/E, convexity: the filter of `GET /grains`, the C/F/E region as
    c_/f_/e_ bounds or the compact `cfe`), the job is targeted: a conditional model aims every batch at
    the box and keeps only the grains inside it, up to 20 attempts per grain wanted.
    """

    model_config = ConfigDict(extra="forbid")

    # strict: a JSON integer, not `true` or `1.0` (lax parsing took `true` as 1)
    n: int = Field(ge=1, le=MAX_GENERATE_N, strict=True, description=f"Number of grains, 1 to {MAX_GENERATE_N}.")
    seed: int | None = Field(default=None, ge=0, le=2**31 - 1, strict=True, description="Job seed (random when omitted).")
    steps: int | None = Field(default=None, ge=1, le=MAX_STEPS, strict=True,
                              description="Denoising steps (model default when omitted).")
    sampler: SamplerName | None = Field(default=None, description="Sampler (model default when omitted).")
    backend: Literal["onnx", "torch"] | None = Field(default=None, description="Inference backend (default onnx).")
    model: Text | None = Field(default=None, max_length=128, description="Model name (default: the served model).")
    d_min: float | None = _bound("Box: smallest D, mm (inclusive).", unit_interval=False)
    d_max: float | None = _bound("Box: largest D, mm (inclusive).", unit_interval=False)
    c_min: float | None = _bound("Box: smallest C.")
    c_max: float | None = _bound("Box: largest C.")
    f_min: float | None = _bound("Box: smallest F.")
    f_max: float | None = _bound("Box: largest F.")
    e_min: float | None = _bound("Box: smallest E.")
    e_max: float | None = _bound("Box: largest E.")
    cfe: Text | None = Field(default=None, max_length=200, description=(
        "Box: the C/F/E region as `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI` (an empty side is open), instead of c_/f_/e_ bounds."))
    convexity_min: float | None = _bound("Box: smallest convexity V / V(hull).")
    convexity_max: float | None = _bound("Box: largest convexity.")


class BatchCounts(BaseModel):
    total: int
    done: int
    failed: int


class JobOut(BaseModel):
    """A generation job: status, progress (grains done / requested), counts, error; for a targeted job
    (a box) also the grains sampled, the hits inside the box and the yield."""

    model_config = ConfigDict(validate_by_name=True)

    id: str
    kind: str
    status: Literal["queued", "running", "done", "failed", "cancelled"]
    model_version: str
    params: dict = Field(description="The request as stored: n, seed, steps, sampler, backend, model, and for a "
                                     "targeted job `box`, its bounds (d_min ... convexity_max, cfe expanded).")
    n_requested: int
    n_done: int
    progress: float = Field(description="Grains done / grains requested, 0 to 1.")
    batches: BatchCounts
    error: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    url: str = Field(description="This job's URL.")
    grains_url: str = Field(description="URL of the job's grains.")
    attempts: int | None = Field(description=(
        "Targeted job: grains sampled by its finished batches (null: untargeted job)."))
    hits: int | None = Field(description=(
        "Targeted job: sampled grains that fell inside the box; n_done counts those stored, at most n per "
        "batch (null: untargeted job)."))
    yield_: float | None = Field(alias="yield", description=(
        "Targeted job: hits / attempts (null: untargeted job, or nothing sampled yet)."))

    _utc = field_validator("created_at", "started_at", "finished_at")(lambda cls, v: _utc(v))


class GrainOut(BaseModel):
    """One catalogued grain: size D (mm, minimum bounding sphere diameter), shape C/F/E, provenance."""

    id: str
    model_version: str
    model_name: str | None = Field(default=None, description="The model that made it, by name (e.g. `f50-cpu`; "
                                                              "null for grains stored before names were kept).")
    job_id: str | None
    batch_index: int
    sample_index: int
    seed: int
    D_mm: float = Field(description="Grain size D, mm (the key carries the unit; `D` would collide in generated clients).")
    C: float = Field(description="Compactness f3/f1.")
    F: float = Field(description="Flatness (f1-f2)/f1.")
    E: float = Field(description="Elongation (f2-f3)/f1.")
    volume: float = Field(description="mm^3")
    area: float = Field(description="mm^2")
    watertight: bool
    n_vertices: int
    flatness: float | None = Field(description="Sand Atlas flatness: minor / middle axis of the inertia ellipsoid (null: not measured).")
    elongation: float | None = Field(description="Sand Atlas elongation: middle / major axis of the inertia ellipsoid.")
    sphericity: float | None = Field(description="True sphericity pi^(1/3) (6 V)^(2/3) / A (depends on mesh resolution).")
    convexity: float | None = Field(description="Convexity V / V(convex hull) (depends on mesh resolution).")
    created_at: datetime
    mesh_url: str

    _utc = field_validator("created_at")(lambda cls, v: _utc(v))


class GrainPage(BaseModel):
    """One page of grains in D order; pass next_cursor as `cursor` for the next page (null: last page)."""

    items: list[GrainOut]
    next_cursor: str | None


class SizeStats(BaseModel):
    """Gradation of the set (mm; Cu, Cc dimensionless), keys as the paper's table."""

    D10: float
    D30: float
    D60: float
    Cu: float
    Cc: float
    mean: float
    median: float
    std: float
    min: float
    max: float


class ShapeStats(BaseModel):
    C_mean: float
    F_mean: float
    E_mean: float
    C_median: float
    F_median: float
    E_median: float
    C_std: float
    F_std: float
    E_std: float


class DescriptorStats(BaseModel):
    """Median, mean and std of the Sand Atlas descriptors over the grains that have them measured."""

    flatness_median: float
    flatness_mean: float
    flatness_std: float
    elongation_median: float
    elongation_mean: float
    elongation_std: float
    sphericity_median: float
    sphericity_mean: float
    sphericity_std: float
    convexity_median: float
    convexity_mean: float
    convexity_std: float
    undefined: int = Field(description="Descriptor values left out as undefined (degenerate meshes).")


class StatsBounds(BaseModel):
    """Interval [lo, hi] of each figure that holds its exact value at the stated confidence."""

    count: list[int]
    size: dict[str, list[float]]
    shape: dict[str, list[float]]


class StatsOut(BaseModel):
    """The paper's size and shape table and the Sand Atlas descriptor table for the filtered grains
    (size and shape null when count is 0; descriptors null when no matching grain has them measured).

    `method` is `exact` up to 10,000 matching grains; above, `sampled`: the figures are estimated from
    a uniform random sample (`sample_fraction` of the matching grains, `sample_size` of them) and
    `bounds` gives each size and shape figure's interval at `confidence`; min and max are exact; the
    descriptor table is then the sample's.
    """

    count: int
    size: SizeStats | None
    shape: ShapeStats | None
    descriptors: DescriptorStats | None = None
    method: Literal["exact", "sampled"] = "exact"
    sample_fraction: float | None = None
    sample_size: int | None = None
    confidence: float | None = None
    bounds: StatsBounds | None = None


class Health(BaseModel):
    status: Literal["ok"]


class Ready(BaseModel):
    """Readiness: every check is 'ok' or the reason it failed."""

    status: Literal["ready", "not_ready"]
    mode: Literal["embedded", "service"]
    checks: dict[str, str]
