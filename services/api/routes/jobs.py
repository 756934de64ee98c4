"""Job routes: the status and progress of a generation job."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse
from sqlalchemy.orm import Session

from sandgen.catalog.models import Job
from services.api.deps import SessionDep
from services.api.schemas import BatchCounts, JobOut

router = APIRouter(tags=["jobs"])


def job_out(session: Session, job: Job, request: Request) -> JobOut:
    """A job row as the API's job."""
    url = str(request.url_for("get_job", job_id=job.id))
    grains_url = str(request.url_for("list_grains").include_query_params(job=job.id))
    return JobOut(
        id=job.id, kind=job.kind, status=job.status, model_version=job.model_version, params=job.params,
        n_requested=job.n_requested, n_done=job.n_done, progress=job.progress,
        batches=BatchCounts(total=job.n_batches, done=job.batches_done, failed=job.batches_failed),
        error=job.error, created_at=job.created_at, started_at=job.started_at, finished_at=job.finished_at,
        url=url, grains_url=grains_url,
    )


@router.get("/jobs/{job_id}", response_model=JobOut, name="get_job", operation_id="get_job",
            responses={404: {"description": "No such job"}})
def get_job(job_id: str, request: Request, session: SessionDep):
    """Status (queued, running, done, failed), progress (grains done / requested), counts and error."""
    job = session.get(Job, job_id)
    if job is None:
        return JSONResponse({"detail": f"no job {job_id}"}, status_code=404)
    return job_out(session, job, request)
