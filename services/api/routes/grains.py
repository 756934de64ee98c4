"""Grain routes: generate, list and filter, one grain, its mesh, statistics of a filtered set."""

from __future__ import annotations

import csv
import io
import secrets
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import JSONResponse
from pydantic import BeforeValidator

from sandgen.catalog import queries
from sandgen.catalog.models import is_row_id
from sandgen.catalog.queries import MAX_PAGE, FilterError, GrainFilter
from sandgen.extras import MissingExtra, require
from sandgen.geometry.io import DEFAULT_FORMAT, MESH_FORMATS, mesh_bytes
from sandgen.model.condition import UnreachableBox
from services.api import idempotency
from services.api.deps import (DispatcherDep, FilterDep, GrainId, SessionDep, SettingsDep, filter_from, resolve_model,
                               unprocessable)
from services.api.routes.jobs import job_out
from services.api.schemas import (
    BOX_BOUNDS,
    GenerateRequest,
    GrainOut,
    GrainPage,
    JobOut,
    MeshFormatName,
    StatsOut,
    integer_text,
)
from services.api.security import GenerateKey, claim_grains
from services.worker.job_maker import UnconditionalModel, check_box, create_model_generation_job

router = APIRouter(tags=["grains"])

CSV_COLUMNS = ("id", "model_version", "model_name", "job_id", "batch_index", "sample_index", "seed", "D_mm", "C", "F",
               "E", "volume", "area", "watertight", "n_vertices", "flatness", "elongation", "sphericity",
               "convexity", "created_at")


def mesh_url_template(request: Request) -> str:
    """The mesh URL with `{id}` in place of the grain id (url_for once per request, not per row)."""
    return str(request.url_for("grain_mesh", grain_id="GRAINID")).replace("GRAINID", "{id}")


def grain_out(row, mesh_url: str) -> GrainOut:
    """A catalog row (Grain or listing row) as the API's grain; mesh_url from mesh_url_template."""
    return GrainOut(
        id=row.id, model_version=row.model_version, model_name=row.model_name, job_id=row.job_id,
        batch_index=row.batch_index,
        sample_index=row.sample_index, seed=row.seed, D_mm=row.d, C=row.c, F=row.f, E=row.e,
        volume=row.volume, area=row.area, watertight=row.watertight, n_vertices=row.n_vertices,
        flatness=row.flatness, elongation=row.elongation, sphericity=row.sphericity, convexity=row.convexity,
        created_at=row.created_at, mesh_url=mesh_url.format(id=row.id),
    )


def requested_box(body: GenerateRequest, model_dir) -> GrainFilter | None:
    """The request's box, None when it gives no bound; 422 for an invalid box, one the model cannot aim
    at (unconditional) or one without training grains (the message and `ctx.ranges` give the ranges
    the model knows)."""
    box = filter_from(body.model_dump(include=set(BOX_BOUNDS)), body.cfe, "body")
    if not box.as_params():
        return None
    try:
        check_box(model_dir, box)
    except UnconditionalModel as exc:
        raise unprocessable("model", str(exc), "body") from None
    except UnreachableBox as exc:
        raise unprocessable("box", str(exc), "body", ctx={"ranges": exc.ranges}) from None
    return box


@router.post("/grains:generate", status_code=202, response_model=JobOut, operation_id="generate_grains",
             responses={422: {"description": "Invalid request (n out of range, unknown model, invalid box, a box "
                                             "the model cannot reach or an unconditional model, ...)"}})
def generate(body: GenerateRequest, request: Request, response: Response, session: SessionDep,
             settings: SettingsDep, dispatcher: DispatcherDep, key: GenerateKey,
             idempotency_key: idempotency.IdempotencyHeader = None) -> JobOut:
    """Queue a generation job of `n` grains (202); poll the returned job URL. With a box (any D, C/F/E or
    convexity bound) the job is targeted: every grain it stores lies in the box, and the job reports its
    attempts, hits and yield. With an `Idempotency-Key`, the same request sent again gets the first
    answer and makes no second job."""
    if body.n > settings.sandgen_max_generate:
        raise unprocessable("n", f"n must be at most {settings.sandgen_max_generate}", "body")
    model_dir = resolve_model(settings, body.model)
    if settings.embedded and (body.backend or settings.sandgen_backend) == "torch":  # the worker is this machine
        try:
            require("torch", "the torch backend")
        except MissingExtra as exc:
            raise unprocessable("backend", str(exc), "body") from None
    box = requested_box(body, model_dir)
    claimed = idempotency.begin(session, key, idempotency_key, "generate", body)
    if isinstance(claimed, Response):
        return claimed
    seed = body.seed if body.seed is not None else secrets.randbelow(2**31)
    params = body.model_dump(exclude={*BOX_BOUNDS, "cfe"}) | {"seed": seed}
    if box is not None:
        params["box"] = box.as_params()
    job = create_model_generation_job(session, body.n, params, seed, model_dir, settings.sandgen_batch_size)
    claim_grains(session, key, job.id, body.n, settings, targeted=box is not None)
    out = job_out(session, job, request)
    idempotency.finish(claimed, 202, out)
    session.commit()
    dispatcher.submit_generation(job.id)
    response.headers["Location"] = out.url
    return out


@router.get("/grains", response_model=GrainPage, operation_id="list_grains",
            responses={200: {"content": {"text/csv": {"schema": {"type": "string"}}},
                             "description": "A page of grains (JSON, or CSV with format=csv)."}})
def list_grains(
    request: Request, session: SessionDep, flt: FilterDep,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE, description=f"Page size, 1 to {MAX_PAGE}."),
                     BeforeValidator(integer_text)] = 100,
    cursor: Annotated[str | None, Query(max_length=512, description="next_cursor of the previous page.")] = None,
    order: Annotated[Literal["asc", "desc"], Query(description="Sort by D.")] = "asc",
    format: Annotated[Literal["json", "csv"], Query(description="Response format.")] = "json",
):
    """Grains matching a D range, a C/F/E region and a convexity range, sorted by D, cursor-paginated.

    CSV pages carry the next cursor in the `X-Next-Cursor` header (absent on the last page).
    """
    try:
        rows, next_cursor = queries.list_grains(session, flt, limit, cursor, descending=order == "desc")
    except FilterError as exc:
        raise unprocessable(exc.field, str(exc)) from None
    template = mesh_url_template(request)
    items = [grain_out(r, template) for r in rows]
    if format == "csv":
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(CSV_COLUMNS)
        for g in items:
            d = g.model_dump(mode="json")
            writer.writerow([d[c] for c in CSV_COLUMNS])
        headers = {"X-Next-Cursor": next_cursor} if next_cursor else {}
        return Response(buf.getvalue(), media_type="text/csv", headers=headers)
    return GrainPage(items=items, next_cursor=next_cursor)


@router.get("/grains/{grain_id}", response_model=GrainOut, operation_id="get_grain",
            responses={404: {"description": "No such grain"}})
def get_grain(grain_id: GrainId, request: Request, session: SessionDep):
    """One grain's measures and provenance."""
    grain = queries.get_grain(session, grain_id) if is_row_id(grain_id) else None
    if grain is None:
        return JSONResponse({"detail": "no grain with this id"}, status_code=404)
    return grain_out(grain, mesh_url_template(request))


@router.get("/grains/{grain_id}/mesh", name="grain_mesh", operation_id="get_grain_mesh",
            response_class=Response,
            responses={200: {"content": {f.media_type: {"schema": {"type": "string", "format": "binary"}}
                                         for f in MESH_FORMATS.values()},
                             "description": "The mesh file, mm."},
                       404: {"description": "No such grain"},
                       410: {"description": "The grain's mesh is no longer stored"}})
def grain_mesh(grain_id: GrainId, session: SessionDep,
               format: Annotated[MeshFormatName, Query(description="Mesh file format.")] = DEFAULT_FORMAT):
    """The grain's mesh in mm, in one of the mesh formats (binary STL by default). A grain whose mesh is
    gone is a 410, one whose stored mesh is damaged a 422."""
    from sandgen.catalog.pictures import MeshNotStored, stored_mesh

    grain = queries.get_grain(session, grain_id, with_mesh=True) if is_row_id(grain_id) else None
    if grain is None:
        return JSONResponse({"detail": "no grain with this id"}, status_code=404)
    fmt = MESH_FORMATS[format]
    try:
        body = mesh_bytes(*stored_mesh(session, grain), fmt.name)
    except MeshNotStored as exc:  # e.g. a mesh reference whose grain is gone: the catalog lost that mesh
        return JSONResponse({"detail": str(exc)}, status_code=410)
    except (ValueError, IndexError) as exc:  # bytes that do not decode, faces beyond the vertices
        return JSONResponse({"detail": f"grain {grain_id}: its stored mesh is damaged: {exc}"}, status_code=422)
    return Response(body, media_type=fmt.media_type,
                    headers={"Content-Disposition": f'attachment; filename="{grain_id}{fmt.suffix}"'})


@router.get("/stats", response_model=StatsOut, operation_id="get_stats", tags=["stats"])
def stats(session: SessionDep, flt: FilterDep) -> StatsOut:
    """The paper's size and shape table (D10 D30 D60 Cu Cc ..., C/F/E mean median std) and the Sand Atlas
    descriptor table (flatness, elongation, sphericity, convexity) of the filtered grains."""
    return StatsOut(**queries.filtered_stats(session, flt))
