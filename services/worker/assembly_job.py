"""An assembly job of the catalog: select grains (or ask for more), pour, record the result.

`run_assembly(assembly_id, settings)` is what the Celery task `sandgen.deposit_assembly` and the
embedded worker call. It is idempotent: a done or failed assembly is left as it is.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from pathlib import Path

from sandgen.assembly.catalog_source import (
    catalog_candidates,
    catalog_pool,
    container_from_params,
    estimated_volume,
    filters_from_params,
    grain_filter,
)
from sandgen.assembly import deficit
from sandgen.assembly.deposition import DepositionError
from sandgen.assembly.selection import Filters, choose, expected_count
from sandgen.jsonio import to_json
from sandgen.model.condition import UnreachableBox
from services.worker.dispatch import dispatcher_for
from services.worker.job_maker import UnconditionalModel, check_box, create_model_generation_job

log = logging.getLogger(__name__)

MAX_GENERATION_ROUNDS = 3  # generation jobs one assembly may ask for before it gives up
MAX_ATTEMPTS = 3  # runs of one assembly (a worker killed mid-pour leaves it running)
STALE_RUNNING_S = 1800.0  # a running assembly not updated for this long was lost with its worker


@dataclass(frozen=True)
class DeficitPlan:
    """What an assembly lacks and what it would generate: grains matching now, about needed, the
    expected match fraction of new grains (and its basis), the grains one job would make, and the
    box that job is aimed at (a conditional model: every grain it stores matches), else None."""

    have: int
    needed: int
    fraction: float
    basis: str
    n_generate: int
    box: dict | None = None

    @property
    def deficit(self) -> int:
        return max(0, self.needed - self.have)

    @property
    def impossible(self) -> bool:
        """True when the model practically never makes grains of the range (judged from its statistics)."""
        return self.n_generate > 0 and self.basis != "unknown" and self.fraction < deficit.MIN_MATCH_FRACTION


def model_version(settings, model: str | None) -> str | None:
    """The version of model `model` (the grains an assembly naming it pours), None when it names none.

    Raises
    ------
    sandgen.model.registry.UnknownModel (a ValueError) for a model the service does not serve.
    """
    from sandgen.model.card import read_card

    if model is None:
        return None
    path = settings.resolve_model(model)
    return str(read_card(path).get("version", path.name))


def match_estimate(session, settings, filters: Filters, model: str | None = None) -> deficit.MatchEstimate:
    """Expected fraction of the new grains of `model` (None: the default model) that match the filters
    (sandgen.assembly.deficit)."""
    from sqlalchemy import func, select

    from sandgen.catalog import queries
    from sandgen.catalog.models import Grain
    from sandgen.model.card import read_card

    flt = grain_filter(filters)
    try:
        card = read_card(settings.resolve_model(model))
    except ValueError:
        card = {}
    version = card.get("version")
    if version:
        own = session.execute(select(func.count()).select_from(Grain).where(Grain.model_version == version)).scalar_one()
        if own >= deficit.CATALOG_SAMPLE_MIN:
            matching = queries.count_grains(session, replace(flt, model_version=version))
            # half a grain for none seen: a rare range is not taken for an impossible one too early
            return deficit.MatchEstimate((matching + 0.5) / (own + 1), "catalog")
    stats = deficit.card_statistics(card)
    if stats is not None:
        return deficit.MatchEstimate(deficit.fraction_from_statistics(stats[0], filters), stats[1])
    total = session.query(Grain).count()
    matching = queries.count_grains(session, flt) if total else 0
    if matching:
        return deficit.MatchEstimate(matching / total, "catalog:all")
    return deficit.MatchEstimate(1.0, "unknown")


def targeted_box(settings, filters: Filters, model: str | None = None) -> dict | None:
    """The box of a deficit's generation job: the filters' bounds when the model (None: the default
    one) is conditional, None for an unconditional model, no model, or no bounds.

    Raises
    ------
    sandgen.model.condition.UnreachableBox when no training grain of the model lies in the box.
    """
    box = grain_filter(filters)
    if not box.as_params():
        return None
    try:
        model_dir = settings.resolve_model(model)
    except ValueError:  # no model: request_grains says so
        return None
    try:
        check_box(model_dir, box)
    except UnconditionalModel:
        return None
    return box.as_params()


def plan_deficit(session, settings, filters: Filters, container, have: int | None = None,
                 mean_volume: float | None = None, model: str | None = None) -> DeficitPlan:
    """The grains an assembly lacks and the size of the generation job that would cover them.

    `model` names the assembly's model (None: any catalog grain counts, the default model generates);
    when it is given only that model's grains count.

    With a conditional model the job is targeted at the filters' box, so its expected match fraction is
    1 (basis `targeted`); otherwise it is estimated (match_estimate). `have` and `mean_volume` (mm^3)
    of the matching catalog grains are counted when not given.

    Raises
    ------
    sandgen.model.condition.UnreachableBox when grains must be generated, the model is conditional and
    none of its training grains lies in the box.
    """
    from sqlalchemy import func, select

    from sandgen.catalog.models import Grain
    from sandgen.catalog.queries import where

    if have is None:
        flt = replace(grain_filter(filters), model_version=model_version(settings, model))
        have, mean_volume = session.execute(where(select(func.count(), func.avg(Grain.volume)), flt)).one()
    if not have or not mean_volume:
        mean_volume = estimated_volume(session, filters)
    needed = expected_count(container.volume_mm3, float(mean_volume))
    if have >= needed:
        return DeficitPlan(have, needed, 1.0, "catalog", 0)
    box = targeted_box(settings, filters, model)
    est = (deficit.MatchEstimate(1.0, "targeted") if box is not None
           else match_estimate(session, settings, filters, model))
    n = deficit.generation_size(needed - have, est.fraction, settings.sandgen_max_generate)
    return DeficitPlan(have, needed, est.fraction, est.basis, n, box)


def assembly_owner(session, assembly_id: str):
    """The ApiKey row that queued an assembly, or None (made without a key)."""
    from sandgen.catalog.models import ApiKey, AssemblyOwner

    owner = session.get(AssemblyOwner, assembly_id)
    return session.get(ApiKey, owner.api_key_id) if owner is not None else None


def request_grains(session, settings, assembly, plan: DeficitPlan) -> tuple[str, int]:
    """Create the generation job of a deficit plan, owned by the assembly's key and counted against
    its queued-grain cap (flushed, not committed, not yet submitted). Returns (job id, grains asked for).

    Raises
    ------
    QuotaError when the owner's cap cannot take the job; ValueError when there is no model.
    """
    from sandgen.catalog.models import JobOwner
    from sandgen.security.quota import check_room, work_units

    n = plan.n_generate
    owner = assembly_owner(session, assembly.id)
    if owner is not None:  # checked before the job exists, so a refusal leaves nothing to roll back
        check_room(session, owner, work_units(n, bool(plan.box)), settings.sandgen_max_queued_grains,
                   settings.sandgen_max_sampled_per_hour)
    seed = int(assembly.params.get("seed", 0)) * 1000 + assembly.attempts + 17
    model = (assembly.params or {}).get("model")
    params = {"n": n, "seed": seed, "steps": None, "sampler": None, "backend": None, "model": model,
              "for_assembly": assembly.id} | ({"box": plan.box} if plan.box else {})
    job = create_model_generation_job(session, n, params, seed, settings.resolve_model(model),
                                      settings.sandgen_batch_size)
    if owner is not None:
        session.add(JobOwner(job_id=job.id, api_key_id=owner.id))
        session.flush()
    return job.id, n


def bundle_path(settings, assembly_id: str) -> Path:
    return Path(settings.bundles_dir) / f"{assembly_id}.zip"


def _age_s(when) -> float:
    """Seconds since a catalog timestamp (SQLite returns naive UTC, PostgreSQL aware)."""
    if when is None:
        return float("inf")
    if when.tzinfo is None:
        when = when.replace(tzinfo=UTC)
    return (datetime.now(UTC) - when).total_seconds()


def _prepare(s, settings, assembly_id: str) -> dict:
    """First step of a run, in one transaction: validate, check the grains, mark running or waiting.

    Returns {"status": ..., and for a pour: "params", "filters", "container", "ids"/"volumes"}.
    """
    from sandgen.catalog.models import FINAL_STATUSES, Assembly, Job, utcnow
    from sandgen.security.quota import QuotaError

    a = s.get(Assembly, assembly_id)
    if a is None:
        raise LookupError(f"no assembly {assembly_id}")
    if a.status in FINAL_STATUSES:
        return {"status": a.status}

    def fail(reason: str) -> dict:
        a.status, a.error, a.updated_at = "failed", reason[:4000], utcnow()
        return {"status": "failed"}

    if a.status == "running" and _age_s(a.updated_at) < STALE_RUNNING_S:
        return {"status": "running", "busy": True}  # another worker pours it (e.g. a redelivered task)
    params = dict(a.params or {})
    if a.attempts >= MAX_ATTEMPTS:
        return fail(f"gave up after {a.attempts} attempts (worker lost mid-pour?)")
    try:
        filters = filters_from_params(params)
        container = container_from_params(params)
    except (ValueError, TypeError) as exc:
        return fail(f"invalid request: {exc}")
    job_failed = None  # a failed generation job's grains are in the catalog: pour if they are enough
    if a.status == "waiting_for_grains" and a.generation_job_id is not None:
        job = s.get(Job, a.generation_job_id)
        if job is not None and job.status == "cancelled":
            return fail(f"generation job {job.id} cancelled: {job.error}")
        if job is not None and job.status == "failed":
            job_failed = f"generation job {job.id} failed: {job.error}"
        elif job is not None and job.status != "done":
            return {"status": a.status}
    out = {"params": params, "filters": filters, "container": container}
    if params.get("source", "catalog") == "reference":
        if not getattr(settings, "sandgen_reference_dir", None):
            return fail("source 'reference' needs SANDGEN_REFERENCE_DIR on the server")
    else:
        try:
            version = model_version(settings, params.get("model"))
        except ValueError as exc:  # its model was removed since it was queued
            return fail(str(exc))
        ids, volumes = catalog_candidates(s, filters, version)
        # As many as the container is expected to take (the pool draws up to pool_size of them).
        try:
            plan = plan_deficit(s, settings, filters, container, len(ids), float(volumes.mean()) if len(ids) else None,
                                model=params.get("model"))
        except UnreachableBox as exc:
            return fail(f"only {len(ids)} catalog grains match the filters and the model cannot generate "
                        f"more: {exc}")
        needed = plan.needed
        if plan.deficit:
            if job_failed:
                return fail(f"{job_failed}; {len(ids)} catalog grains match the filters, about {needed} are needed")
            rounds = int(params.get("generation_rounds", 0))
            if rounds >= MAX_GENERATION_ROUNDS:
                return fail(f"only {len(ids)} catalog grains match the filters after {rounds} generation "
                            f"rounds; about {needed} are needed")
            if plan.impossible:
                return fail(f"only {len(ids)} catalog grains match the filters (about {needed} needed) and the "
                            f"model makes such grains too rarely (expected fraction {plan.fraction:.2g})")
            try:
                job_id, n = request_grains(s, settings, a, plan)
            except QuotaError as exc:
                return fail(f"the {plan.n_generate} grains this assembly lacks cannot be queued: {exc}")
            except ValueError as exc:  # no model to generate with
                return fail(f"only {len(ids)} catalog grains match the filters (about {needed} needed) "
                            f"and no grains can be generated: {exc}")
            a.generation_job_id = job_id
            a.params = {**params, "generation_rounds": rounds + 1}
            a.status, a.progress, a.updated_at = "waiting_for_grains", 0.0, utcnow()
            log.info("assembly %s waits for %d grains (job %s)", assembly_id, n, job_id)
            return {"status": "waiting_for_grains", "job_id": job_id}
        out.update(ids=ids, volumes=volumes)
    a.status, a.attempts, a.progress, a.error, a.updated_at = "running", a.attempts + 1, 0.0, None, utcnow()
    return {**out, "status": "running"}


def catalog_clumps_for(settings, accuracy: float | None):
    """The clumps of catalog pool grains at `accuracy` (default DEFAULT_ACCURACY): read from the
    catalog's grain_clumps where stored, else computed there and stored for the next assembly."""
    from sandgen.catalog.db import session_scope
    from sandgen.dem.clumps import DEFAULT_ACCURACY
    from sandgen.dem.store import catalog_clumps

    acc = DEFAULT_ACCURACY if accuracy is None else float(accuracy)

    def clumps_for(grains) -> list:
        with session_scope(settings) as s:
            got = catalog_clumps(s, [(g.id, g.vertices, g.faces, g.metrics.get("D")) for g in grains], acc)
        return [got[g.id] for g in grains]

    return clumps_for


def run_assembly(assembly_id: str, settings) -> str:
    """Advance one assembly: pour it, or ask for the grains it lacks.

    Returns
    -------
    The assembly's status afterwards (done, failed, waiting_for_grains; unchanged when it was
    already finished or still waits). A failed pour is recorded as failed with its reason, not raised.
    """
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import reference_pool
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly, utcnow

    with session_scope(settings) as s:
        step = _prepare(s, settings, assembly_id)
    if step["status"] == "waiting_for_grains" and "job_id" in step:
        dispatcher_for(settings).submit_generation(step["job_id"])
    if step["status"] != "running" or step.get("busy"):
        return step["status"]
    params, filters, container = step["params"], step["filters"], step["container"]
    seed = int(params.get("seed", 0))
    source = params.get("source", "catalog")

    def record(status: str, error: str | None = None, metrics: dict | None = None, path: Path | None = None):
        with session_scope(settings) as s:
            a = s.get(Assembly, assembly_id)
            if a.status == "cancelled":  # cancelled while it poured: the result is dropped
                if path is not None:
                    path.unlink(missing_ok=True)
                return a.status
            a.status, a.error, a.metrics, a.updated_at = status, error, metrics, utcnow()
            if status == "done":
                a.progress, a.bundle_path = 1.0, str(path)
        return status

    try:
        if source == "reference":
            pool, _, _ = reference_pool(settings.sandgen_reference_dir, filters, container.volume_mm3, seed)
        else:
            order, _ = choose(len(step["ids"]), step["volumes"], container.volume_mm3, seed)
            with session_scope(settings) as s:
                pool = catalog_pool(s, [step["ids"][i] for i in order])
    except (ValueError, OSError) as exc:
        return record("failed", f"grain selection failed: {exc}")

    def progress(event: dict) -> None:
        if event.get("stage") == "pour" and "level_mm" in event:
            with session_scope(settings) as s:
                row = s.get(Assembly, assembly_id)
                row.progress = float(min(0.9, 0.9 * event["level_mm"] / container.height_mm))
                row.updated_at = utcnow()

    out = bundle_path(settings, assembly_id)
    exports = tuple(params.get("exports") or ())
    accuracy = params.get("clump_accuracy")
    try:
        metrics = build_assembly(pool, container, seed, params.get("format", "stl"), out, progress=progress,
                                 source={"source": source, "filters": filters.as_dict()}, exports=exports,
                                 clump_accuracy=accuracy,
                                 clumps_for=catalog_clumps_for(settings, accuracy) if source == "catalog" else None)
    except (DepositionError, ValueError) as exc:
        return record("failed", str(exc))
    return record("done", metrics=json.loads(to_json(metrics)), path=out)
