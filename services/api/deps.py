"""FastAPI dependencies: settings, catalog sessions, the work dispatcher, the grain filter."""

from __future__ import annotations

from typing import Annotated, Iterator

from fastapi import Depends, HTTPException, Path, Query, Request
from pydantic import AfterValidator, BeforeValidator
from sqlalchemy.orm import Session

from sandgen.catalog.queries import FilterError, GrainFilter, parse_cfe
from sandgen.config import Settings
from services.api.schemas import number_text, printable

#: A query number in JSON notation (services.api.schemas.number_text).
Number = BeforeValidator(number_text)


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


def get_session(request: Request) -> Iterator[Session]:
    """A catalog session for one request (the route commits what it writes)."""
    with request.app.state.sessionmaker() as session:
        yield session


def get_dispatcher(request: Request):
    """services.worker.dispatch.Dispatcher of the app's mode."""
    return request.app.state.dispatcher


def unprocessable(field: str, message: str, where: str = "query", ctx: dict | None = None) -> HTTPException:
    """A 422 shaped like FastAPI's own validation errors (`ctx`: details a client may read)."""
    error = {"loc": [where, field], "msg": message, "type": "value_error"} | ({"ctx": ctx} if ctx else {})
    return HTTPException(status_code=422, detail=[error])


#: The C/F/E bounds that the compact `cfe` gives instead.
CFE_BOUNDS = ("c_min", "c_max", "f_min", "f_max", "e_min", "e_max")


def filter_from(bounds: dict, cfe: str | None, where: str = "query") -> GrainFilter:
    """A validated GrainFilter of bounds (GrainFilter fields) and the compact cfe; 422 for cfe given with
    c_/f_/e_ bounds, a malformed cfe, inverted ranges or values out of range (`where`: query or body)."""
    if cfe is not None:
        given = [k for k in CFE_BOUNDS if bounds.get(k) is not None]
        if given:
            raise unprocessable("cfe", f"give either cfe or {', '.join(given)}, not both", where)
        try:
            bounds = bounds | parse_cfe(cfe)
        except FilterError as exc:
            raise unprocessable(exc.field, str(exc), where) from None
    try:
        return GrainFilter(**bounds).validate()
    except FilterError as exc:
        field = "cfe" if cfe is not None and exc.field in CFE_BOUNDS else exc.field
        raise unprocessable(field, str(exc), where) from None


CFE_HELP = (
    "Compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI`; an empty side is open, e.g. "
    "`0.3:0.6,:0.4,0.1:` = C in [0.3, 0.6], F <= 0.4, E >= 0.1. Use either cfe or c_/f_/e_ bounds."
)


MODEL_HELP = (
    "Model name (e.g. `f50-cpu`): the grains that model made, also after it was removed from the service. "
    "Grains stored before names were kept match `model_version` only."
)


def grain_filter(
    d_min: Annotated[float | None, Query(ge=0, description="Smallest D, mm (inclusive)."), Number] = None,
    d_max: Annotated[float | None, Query(ge=0, description="Largest D, mm (inclusive)."), Number] = None,
    c_min: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    c_max: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    f_min: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    f_max: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    e_min: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    e_max: Annotated[float | None, Query(ge=0, le=1), Number] = None,
    cfe: Annotated[str | None, Query(max_length=200, description=CFE_HELP), AfterValidator(printable)] = None,
    convexity_min: Annotated[float | None, Query(ge=0, le=1, description="Smallest convexity V / V(hull) (inclusive); grains without it are left out."), Number] = None,
    convexity_max: Annotated[float | None, Query(ge=0, le=1, description="Largest convexity (inclusive)."), Number] = None,
    model: Annotated[str | None, Query(max_length=128, description=MODEL_HELP), AfterValidator(printable)] = None,
    job: Annotated[str | None, Query(max_length=36, description="Generation job id."), AfterValidator(printable)] = None,
    model_version: Annotated[str | None, Query(max_length=128, description="Model version (a model card's `version`)."),
                             AfterValidator(printable)] = None,
) -> GrainFilter:
    """The grain filter of a query string; 422 for inverted ranges or a malformed cfe."""
    return filter_from(dict(d_min=d_min, d_max=d_max, c_min=c_min, c_max=c_max, f_min=f_min, f_max=f_max,
                            e_min=e_min, e_max=e_max, convexity_min=convexity_min, convexity_max=convexity_max,
                            model=model, job=job, model_version=model_version), cfe)


def _path_id(what: str):
    return Annotated[str, Path(max_length=64, description=f"The {what}'s id (a UUID)."), AfterValidator(printable)]


#: Path ids: control characters are a 422; an id that is no UUID is looked up nowhere (a 404).
GrainId, JobId, AssemblyId = _path_id("grain"), _path_id("job"), _path_id("assembly")

SettingsDep = Annotated[Settings, Depends(get_settings)]
SessionDep = Annotated[Session, Depends(get_session)]
FilterDep = Annotated[GrainFilter, Depends(grain_filter)]
DispatcherDep = Annotated[object, Depends(get_dispatcher)]


def unknown_model(exc: ValueError, where: str = "body", field: str = "model") -> HTTPException:
    """The 422 of a model name the service does not serve: the message and `ctx.known` name those it serves."""
    return unprocessable(field, str(exc), where, ctx={"known": list(getattr(exc, "known", []))})


def resolve_model(settings: Settings, name: str | None, where: str = "body", field: str = "model"):
    """The directory of model `name` (None: the default model), or the 422 of unknown_model."""
    try:
        return settings.resolve_model(name)
    except ValueError as exc:
        raise unknown_model(exc, where, field) from None
