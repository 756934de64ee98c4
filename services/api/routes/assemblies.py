"""HTTP routes of granular assemblies: POST /assemblies, GET /assemblies/{id}, GET /assemblies/{id}/bundle."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, Request, Response
from fastapi.responses import FileResponse, JSONResponse
from sandgen.catalog.models import Assembly

from services.api.assembly_schemas import AssemblyOut, AssemblyRequest
from services.api.deps import DispatcherDep, SessionDep
from services.api.security import AssembleKey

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


@router.post("/assemblies", status_code=202, response_model=AssemblyOut, operation_id="create_assembly",
             responses={422: {"description": "Invalid request"}})
def create_assembly(body: AssemblyRequest, request: Request, response: Response, session: SessionDep,
                    dispatcher: DispatcherDep, key: AssembleKey) -> AssemblyOut:
    """Queue an assembly (202): grains matching the size and shape ranges are poured into the
    container; grains the catalog lacks are generated first. Poll the returned URL."""
    a = Assembly(status="queued", progress=0.0, params=body.model_dump(mode="json"))
    session.add(a)
    session.commit()
    dispatcher.submit_assembly(a.id)
    out = assembly_out(a, request)
    response.headers["Location"] = out.url
    return out


@router.get("/assemblies/{assembly_id}", response_model=AssemblyOut, name="get_assembly",
            operation_id="get_assembly", responses={404: {"description": "No such assembly"}})
def get_assembly(assembly_id: str, request: Request, session: SessionDep):
    """Status, progress, metrics (when done) and error (when failed) of an assembly."""
    a = session.get(Assembly, assembly_id)
    if a is None:
        return JSONResponse({"detail": f"no assembly {assembly_id}"}, status_code=404)
    return assembly_out(a, request)


@router.get("/assemblies/{assembly_id}/bundle", name="get_assembly_bundle", operation_id="get_assembly_bundle",
            response_class=FileResponse,
            responses={200: {"content": {"application/zip": {}}, "description": "The bundle zip"},
                       404: {"description": "No such assembly"},
                       409: {"description": "The assembly is not done (yet)"}})
def get_assembly_bundle(assembly_id: str, session: SessionDep):
    """The bundle zip of a done assembly (409 while it is not done, or when it failed)."""
    a = session.get(Assembly, assembly_id)
    if a is None:
        return JSONResponse({"detail": f"no assembly {assembly_id}"}, status_code=404)
    if a.status != "done" or not a.bundle_path or not Path(a.bundle_path).is_file():
        detail = f"assembly {assembly_id} is {a.status}" + (f": {a.error}" if a.error else "")
        return JSONResponse({"detail": detail}, status_code=409)
    return FileResponse(a.bundle_path, media_type="application/zip", filename=f"assembly-{assembly_id}.zip")
