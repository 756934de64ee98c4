"""Model routes: the models this service serves (sandgen.model.registry), one model's report card, its plots."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Request
from fastapi.responses import FileResponse, JSONResponse
from pydantic import AfterValidator, BaseModel, Field

from sandgen.model.registry import ModelRegistry, UnknownModel
from sandgen.security import policy
from services.api.deps import SettingsDep, unknown_model
from services.api.schemas import printable

router = APIRouter(tags=["models"])


class KsFigure(BaseModel):
    descriptor: str
    statistic: float
    bound: float | None = None
    seed: int | None = None


class C2stFigure(BaseModel):
    accuracy: float = Field(description="The highest held-out accuracy over the seeds (0.5 is chance).")
    bound: float | None = Field(default=None, description="Its seed's 99.9 % bound of chance.")
    passed: bool = Field(description="Every seed's accuracy within its bound.")
    seed: int | None = None


class SeedResult(BaseModel):
    seed: int | None = None
    passed: bool | None = None
    failing: list[str] = Field(default_factory=list)
    c2st_accuracy: float | None = None


class Headline(BaseModel):
    """The report card's headline figures (report.json, written by `sandgen fit`)."""

    passed: bool | None = Field(default=None, description="The acceptance on every seed.")
    seeds_passed: int
    seeds: int
    per_seed: list[SeedResult]
    worst_ks: KsFigure | None = Field(default=None, description="The largest KS distance over descriptors and seeds.")
    c2st: C2stFigure | None = None
    decoder_passed: bool | None = None
    n_generated: int | None = Field(default=None, description="Grains generated per seed.")
    n_reference: int | None = Field(default=None, description="Training grains they were compared with.")
    sampler: str | None = None
    steps: int | None = None


class ModelSummary(BaseModel):
    name: str = Field(description="The model's name: what `model` says in a request.")
    version: str | None = Field(description="The card's version: what its grains' model_version say.")
    sand: str | None = Field(description="The sand it was fitted on (the card's, else its source folder's name).")
    source: str | None = Field(description="The grains it was fitted from, as recorded.")
    grains: int | None = Field(description="Training grains.")
    conditional: bool = Field(description="Aims at a requested box (D, C/F/E, convexity).")
    default_sampler: str
    default: bool = Field(description="The model a request without `model` gets.")
    headline: Headline | None = Field(description="The report card's figures; null without a report card.")
    has_report: bool


class ModelList(BaseModel):
    default: str | None = Field(description="Name of the default model (null when none is served).")
    models: list[ModelSummary]


class ModelDetail(ModelSummary):
    card: dict = Field(description="The model card (model.json).")
    report: dict | None = Field(description="The whole report card (report.json); null without one.")
    report_md: str | None = Field(description="The report card as Markdown (report.md); its images are plots/FILE.")
    plots: dict[str, str] = Field(description="Plot name -> URL of its PNG.")


ModelName = Annotated[str, Path(max_length=128, description="A model's name (GET /models)."), AfterValidator(printable)]
PlotFile = Annotated[str, Path(max_length=128, description="A PNG file of the model's plots/ folder."),
                     AfterValidator(printable)]
_UNKNOWN = {422: {"description": "Unknown model (the message and ctx.known name the served models)"}}


def registry(settings) -> ModelRegistry:
    return ModelRegistry.of(settings)


@router.get("/models", response_model=ModelList, operation_id="list_models")
def list_models(settings: SettingsDep) -> ModelList:
    """Every model this service serves (the models folder, SANDGEN_MODELS_DIR), and the default one."""
    return ModelList(**registry(settings).listing())


@router.get("/models/{name}", response_model=ModelDetail, operation_id="get_model", responses=_UNKNOWN)
def get_model(name: ModelName, request: Request, settings: SettingsDep) -> ModelDetail:
    """One model: its summary, card, whole report card (JSON and Markdown) and the URLs of its plots."""
    def plot_url(model: str, file: str) -> str:
        return request.app.url_path_for("get_model_plot", name=model, file=file)

    try:
        return ModelDetail(**registry(settings).detail(name, plot_url))
    except UnknownModel as exc:
        raise unknown_model(exc, "path", "name") from None


@router.get("/models/{name}/plots/{file}", name="get_model_plot", operation_id="get_model_plot",
            response_class=FileResponse,
            responses={200: {"content": {"image/png": {"schema": {"type": "string", "format": "binary"}}},
                             "description": "The plot (PNG)."},
                       404: {"description": "The model has no such plot"}, **_UNKNOWN})
def get_model_plot(name: ModelName, file: PlotFile, settings: SettingsDep):
    """One plot of a model's report card (a PNG of its plots/ folder)."""
    try:
        path = registry(settings).plot(name, file)
    except UnknownModel as exc:
        raise unknown_model(exc, "path", "name") from None
    if path is None:
        return JSONResponse({"detail": "this model has no such plot"}, status_code=404)
    scope = "private" if policy.reads_keyed(settings) else "public"  # no shared cache keeps a keyed read
    return FileResponse(path, media_type="image/png", headers={"Cache-Control": f"{scope}, max-age=300"})
