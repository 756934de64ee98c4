"""Job routes: the status and progress of a generation job, and its cancellation.

A job is visible to the key that queued it (an assembly's deficit job: the assembly's key) and to
`admin` keys; to anyone when keys are not required. Others get the same 404 as for a missing job.
"""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse
from sqlalchemy.orm import Session

from sandgen.catalog import jobs
from sandgen.catalog.models import Job
from sandgen.security import policy
from sandgen.security.owners import visible
from services.api.deps import DispatcherDep, JobId, SessionDep, SettingsDep
from services.api.schemas import BatchCounts, JobOut
from services.api.security import ViewerKey

router = APIRouter(tags=["jobs"])


def job_out(session: Session, job: Job, request: Request) -> JobOut:
    """A job row as the API's job (a targeted job's attempts, hits and yield summed over its batches)."""
    url = str(request.url_for("get_job", job_id=job.id))
    grains_url = str(request.url_for("list_grains").include_query_params(job=job.id))
    attempts = hits = rate = None
    if (job.params or {}).get("box"):
        attempts, hits = jobs.targeted_counts(session, job.id)
        rate = hits / attempts if attempts else None
    return JobOut(
        id=job.id, kind=job.kind, status=job.status, model_version=job.model_version, params=job.params,
        n_requested=job.n_requested, n_done=job.n_done, progress=job.progress,
        batches=BatchCounts(total=job.n_batches, done=job.batches_done, failed=job.batches_failed),
        error=job.error, created_at=job.created_at, started_at=job.started_at, finished_at=job.finished_at,
        url=url, grains_url=grains_url, attempts=attempts, hits=hits, yield_=rate,
    )


def _visible_job(session: Session, job_id: str, key, settings) -> Job | None:
    return visible(session, Job, job_id, key, policy.keys_required(settings))


def _no_job() -> JSONResponse:
    return JSONResponse({"detail": "no such job"}, status_code=404)


@router.get("/jobs/{job_id}", response_model=JobOut, name="get_job", operation_id="get_job",
            responses={404: {"description": "No such job (or not this key's)"}})
def get_job(job_id: JobId, request: Request, session: SessionDep, settings: SettingsDep, key: ViewerKey):
    """Status (queued, running, done, failed, cancelled), progress (grains done / requested), counts and error."""
    job = _visible_job(session, job_id, key, settings)
    return job_out(session, job, request) if job is not None else _no_job()


@router.post("/jobs/{job_id}:cancel", response_model=JobOut, operation_id="cancel_job",
             responses={404: {"description": "No such job (or not this key's)"},
                        409: {"description": "The job has already finished"}})
def cancel_job(job_id: JobId, request: Request, session: SessionDep, settings: SettingsDep, key: ViewerKey,
               dispatcher: DispatcherDep):
    """Cancel a queued or running job (its owner's key or an admin key): unstarted batches are dropped,
    a running batch stops at its next sampling round and stores nothing, so the job's grains and counts
    stay as this answer gives them; the running batch counts against the key's queued work until it
    has stopped."""
    if _visible_job(session, job_id, key, settings) is None:
        return _no_job()
    try:
        job = jobs.cancel_job(session, job_id, "cancelled on request")
    except jobs.NotCancellable as exc:
        session.rollback()
        return JSONResponse({"detail": str(exc)}, status_code=409)
    session.commit()
    dispatcher.release_waiting_assemblies(job_id)  # an assembly waiting for it fails with the reason
    return job_out(session, job, request)
