"""HTTP routes of granular assemblies: POST /assemblies, GET /assemblies/{id}, its bundle, and cancel.

An assembly is visible to the key that queued it and to `admin` keys (to anyone when keys are not
required); others get the same 404 as for a missing assembly.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, HTTPException, Request, Response
from fastapi.responses import FileResponse, JSONResponse
from sqlalchemy.orm import Session

from sandgen.assembly.catalog_source import container_from_params, filters_from_params
from sandgen.catalog import jobs
from sandgen.catalog.models import Assembly
from sandgen.config import Settings
from sandgen.model.condition import UnreachableBox
from sandgen.security import policy
from sandgen.security.owners import record_assembly_owner, visible
from sandgen.security.quota import room_left, work_units
from services.api import idempotency
from services.api.assembly_schemas import AssemblyOut, AssemblyRequest
from services.api.deps import AssemblyId, DispatcherDep, SessionDep, SettingsDep, resolve_model, unprocessable
from services.api.security import AssembleKey, ViewerKey
from services.worker.assembly_job import MAX_GENERATION_ROUNDS, plan_deficit

router = APIRouter(tags=["assemblies"])


def assembly_out(a: Assembly, request: Request) -> AssemblyOut:
    """An assembly row as the API's assembly."""
    done = a.status == "done"
    return AssemblyOut(
        id=a.id, status=a.status, progress=a.progress, params=a.params or {}, metrics=a.metrics if done else None,
        error=a.error, generation_job_id=a.generation_job_id, created_at=a.created_at, updated_at=a.updated_at,
        url=str(request.url_for("get_assembly", assembly_id=a.id)),
        bundle_url=str(request.url_for("get_assembly_bundle", assembly_id=a.id)) if done else None,
    )


def _check_feasible(session: Session, settings: Settings, body: AssemblyRequest, key) -> None:
    """Refuse up front what the job would fail on or what would overrun the key's queued-grain cap:
    422 for a model the service does not serve, a reference source the server lacks, a range the model
    (practically) never makes or, for a conditional model, a box without training grains; 429 when the
    expected deficit exceeds the grains the key may still queue."""
    if body.model is not None:
        resolve_model(settings, body.model)  # 422 naming the served models
    if body.source == "reference":
        ref = settings.sandgen_reference_dir
        if ref is None or not Path(ref).is_dir():
            raise unprocessable("source", "source 'reference' needs SANDGEN_REFERENCE_DIR (a grain folder) on "
                                "this server, which has none", "body")
        return
    params = body.model_dump(mode="json")
    try:
        plan = plan_deficit(session, settings, filters_from_params(params), container_from_params(params),
                            model=body.model)
    except UnreachableBox as exc:
        raise unprocessable("size", f"the catalog lacks grains of these ranges and the model cannot generate "
                            f"them: {exc}", "body", ctx={"ranges": exc.ranges}) from None
    if not plan.n_generate:
        return
    if plan.impossible:
        raise unprocessable("size", f"about {plan.deficit} more grains are needed, but the model makes grains of "
                            f"this size and shape too rarely (expected fraction {plan.fraction:.2g}, "
                            f"judged from {plan.basis})", "body")
    if plan.fraction * plan.n_generate * MAX_GENERATION_ROUNDS < plan.deficit:
        raise unprocessable("size", f"about {plan.deficit} more grains are needed; at an expected match fraction "
                            f"of {plan.fraction:.2g} that is more than {MAX_GENERATION_ROUNDS} generation jobs "
                            f"of {settings.sandgen_max_generate} grains would make: generate grains first "
                            "(POST /grains:generate) or widen the ranges", "body")
    if key is not None:
        queued, cap = room_left(session, key, settings.sandgen_max_queued_grains)
        units = work_units(plan.n_generate, bool(plan.box))
        if queued + units > cap:
            raise HTTPException(status_code=429, detail=(
                f"this assembly lacks about {plan.deficit} grains, so {plan.n_generate} would be generated, "
                f"reserving up to {units} work units; this API key's queued work may cost {queued} units, with a "
                f"cap of {cap}: wait for its jobs to finish or ask for a smaller assembly"))


@router.post("/assemblies", status_code=202, response_model=AssemblyOut, operation_id="create_assembly",
             responses={422: {"description": "Invalid request, or grains the model cannot make"}})
def create_assembly(body: AssemblyRequest, request: Request, response: Response, session: SessionDep,
                    settings: SettingsDep, dispatcher: DispatcherDep, key: AssembleKey,
                    idempotency_key: idempotency.IdempotencyHeader = None) -> AssemblyOut:
    """Queue an assembly (202): grains matching the size and shape ranges are poured into the
    container; grains the catalog lacks are generated first (counted against the key's queued-grain
    cap). Poll the returned URL. With an `Idempotency-Key`, the same request sent again gets the
    first answer and makes no second assembly."""
    claimed = idempotency.begin(session, key, idempotency_key, "assemblies", body)
    if isinstance(claimed, Response):
        return claimed
    _check_feasible(session, settings, body, key)
    a = Assembly(status="queued", progress=0.0, params=body.model_dump(mode="json"))
    session.add(a)
    session.flush()
    record_assembly_owner(session, a.id, key)
    out = assembly_out(a, request)
    idempotency.finish(claimed, 202, out)
    session.commit()
    dispatcher.submit_assembly(a.id)
    response.headers["Location"] = out.url
    return out


def _visible(session: Session, assembly_id: str, key, settings: Settings) -> Assembly | None:
    return visible(session, Assembly, assembly_id, key, policy.keys_required(settings))


def _none() -> JSONResponse:
    return JSONResponse({"detail": "no such assembly"}, status_code=404)


@router.get("/assemblies/{assembly_id}", response_model=AssemblyOut, name="get_assembly",
            operation_id="get_assembly", responses={404: {"description": "No such assembly (or not this key's)"}})
def get_assembly(assembly_id: AssemblyId, request: Request, session: SessionDep, settings: SettingsDep,
                 key: ViewerKey):
    """Status, progress, metrics (when done) and error (when failed) of an assembly."""
    a = _visible(session, assembly_id, key, settings)
    return assembly_out(a, request) if a is not None else _none()


@router.get("/assemblies/{assembly_id}/bundle", name="get_assembly_bundle", operation_id="get_assembly_bundle",
            response_class=FileResponse,
            responses={200: {"content": {"application/zip": {}}, "description": "The bundle zip"},
                       404: {"description": "No such assembly (or not this key's)"},
                       409: {"description": "The assembly is not done (yet)"}})
def get_assembly_bundle(assembly_id: AssemblyId, session: SessionDep, settings: SettingsDep, key: ViewerKey):
    """The bundle zip of a done assembly (409 while it is not done, or when it failed)."""
    a = _visible(session, assembly_id, key, settings)
    if a is None:
        return _none()
    if a.status != "done" or not a.bundle_path or not Path(a.bundle_path).is_file():
        detail = f"assembly {assembly_id} is {a.status}" + (f": {a.error}" if a.error else "")
        return JSONResponse({"detail": detail}, status_code=409)
    return FileResponse(a.bundle_path, media_type="application/zip", filename=f"assembly-{assembly_id}.zip")


@router.post("/assemblies/{assembly_id}:cancel", response_model=AssemblyOut, operation_id="cancel_assembly",
             responses={404: {"description": "No such assembly (or not this key's)"},
                        409: {"description": "The assembly has already finished"}})
def cancel_assembly(assembly_id: AssemblyId, request: Request, session: SessionDep, settings: SettingsDep,
                    key: ViewerKey):
    """Cancel an unfinished assembly (its owner's key or an admin key) and the generation job it waits
    for; grains already stored stay, and the job's grains no longer count as queued."""
    if _visible(session, assembly_id, key, settings) is None:
        return _none()
    try:
        a = jobs.cancel_assembly(session, assembly_id, "cancelled on request")
    except jobs.NotCancellable as exc:
        session.rollback()
        return JSONResponse({"detail": str(exc)}, status_code=409)
    session.commit()
    return assembly_out(a, request)
