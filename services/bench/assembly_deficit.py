"""`sandgen bench assembly-deficit`: an assembly on an empty catalog, unconditional against conditional model.

For each model, one after the other, the bench starts `sandgen serve` (embedded worker, a fresh SQLite
catalog, SANDGEN_MODEL_DIR the model), posts one assembly of a paper range (POST /assemblies), polls it
until it is done or failed and records the wall time from the POST to the end, the deficit jobs' grains
(GET /jobs/{id}; the grains inside the box by GET /stats), the assembly's metrics and the time split
between generation and pour. With an unconditional model the deficit job generates untargeted grains
and keeps the few that match; with a conditional one it is targeted at the box. The acceptance: the
conditional run finishes in less than a third of the unconditional run's wall time.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path

from sandgen.catalog.queries import GrainFilter
from sandgen.config import Settings

TARGET_RATIO = 3.0
KINDS = ("unconditional", "conditional")
ORDERS = {"unconditional-first": KINDS, "conditional-first": KINDS[::-1]}
POLL_S = 0.5
READY_WAIT_S = 180.0
STATUS_EVERY_S = 30.0  # seconds between progress lines while nothing changes
FINISHED = ("done", "failed", "cancelled")
METRIC_KEYS = ("grains", "grains_poured", "grains_struck_off", "expected_grains", "porosity", "porosity_central", "CN")

Progress = Callable[[str], None]


class BenchError(RuntimeError):
    """The bench cannot run: a model directory that is not the right model, a server that does not start."""


def _quiet(_: str) -> None:
    pass


def range_box(name: str) -> GrainFilter:
    """The paper's assembly range `name` (A..F) as a box (services.bench.conditional.paper_boxes)."""
    from services.bench.conditional import paper_boxes

    boxes = paper_boxes()
    if name not in boxes:
        raise ValueError(f"unknown range {name!r}; expected one of {', '.join(boxes)}")
    return boxes[name]


def default_container() -> dict:
    """The container of an AssemblyRequest that names none (the paper's cylinder)."""
    from services.api.assembly_schemas import ContainerSpec

    return ContainerSpec().model_dump()


def request_body(box: GrainFilter, container: dict, seed: int) -> dict:
    """The POST /assemblies body of a box: its D range as `size`, its C/F/E ranges as `shape`."""
    from pydantic import ValidationError

    from services.api.assembly_schemas import AssemblyRequest

    if box.convexity_min is not None or box.convexity_max is not None:
        raise ValueError("an assembly request has no convexity range")
    body: dict = {"container": container, "seed": seed}
    if box.d_min is not None or box.d_max is not None:
        body["size"] = {"d_min": box.d_min, "d_max": box.d_max}
    shape = {axis.upper(): [_or(getattr(box, f"{axis}_min"), 0.0), _or(getattr(box, f"{axis}_max"), 1.0)]
             for axis in "cfe" if getattr(box, f"{axis}_min") is not None or getattr(box, f"{axis}_max") is not None}
    if shape:
        body["shape"] = shape
    try:
        request = AssemblyRequest.model_validate(body)
    except ValidationError as exc:
        raise ValueError("invalid assembly request: " + "; ".join(
            f"{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in exc.errors())) from None
    return request.model_dump(mode="json", exclude_none=True)


def _or(value, default):
    return default if value is None else value


def check_model(model_dir: Path, conditional: bool) -> str:
    """The version of a model directory the onnx backend can sample, of the expected kind.

    Raises
    ------
    BenchError naming the directory when it is not such a model.
    """
    from sandgen.model.condition import load_space
    from sandgen.runtime.sampler import ModelError, read_model_card

    kind = "conditional" if conditional else "unconditional"
    try:
        card = read_model_card(Path(model_dir), "onnx")
        space = load_space(model_dir, card)
    except (FileNotFoundError, ModelError) as exc:
        raise BenchError(f"--{kind} {model_dir}: {exc}") from None
    if (space is not None) != conditional:
        actual = "conditional" if space is not None else "unconditional"
        raise BenchError(f"--{kind} {model_dir}: the model is {actual} (its card "
                         f"{'has' if space is not None else 'has no'} condition)")
    return str(card.get("version", Path(model_dir).name))


def server_settings(model_dir: Path, data_dir: Path, threads: int | None) -> Settings:
    """Embedded-mode settings: a fresh SQLite catalog in data_dir, the in-process worker, the model."""
    overrides = {"sandgen_threads": threads} if threads else {}
    return Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=data_dir,
                    sandgen_model_dir=Path(model_dir).resolve(), sandgen_models_dir=Path(model_dir).resolve().parent,
                    sandgen_embedded_worker=True, sandgen_require_keys=False, sandgen_reference_dir=None, **overrides)


def _wait_ready(server, wait_s: float) -> None:
    """Block until GET /readyz answers 200 (catalog migrated, worker child up, model readable)."""
    import httpx

    deadline, last = time.monotonic() + wait_s, "no answer"
    while time.monotonic() < deadline:
        if not server.alive():
            raise BenchError(f"sandgen serve exited ({server.proc.returncode}):\n{server.log_tail()}")
        try:
            r = httpx.get(server.url + "/readyz", timeout=5)
            if r.status_code == 200:
                return
            last = r.text
        except httpx.HTTPError as exc:
            last = str(exc)
        time.sleep(0.3)
    raise BenchError(f"sandgen serve not ready after {wait_s:.0f} s: {last}\n{server.log_tail()}")


@contextmanager
def running_server(settings: Settings, log_path: Path):
    """`sandgen serve` with these settings, ready; stopped on exit."""
    from services.api.server import ApiServer

    settings.sandgen_data_dir.mkdir(parents=True, exist_ok=True)
    try:
        server = ApiServer(settings, log_path, wait_s=READY_WAIT_S)
    except RuntimeError as exc:
        raise BenchError(f"sandgen serve did not start: {exc}") from None
    try:
        _wait_ready(server, READY_WAIT_S)
        yield server
    finally:
        server.stop(timeout=30)


def _parse_time(value: str | None) -> datetime | None:
    if value is None:
        return None
    when = datetime.fromisoformat(value)
    return when if when.tzinfo else when.replace(tzinfo=UTC)


def _describe(assembly: dict, client) -> str:
    """One line: the assembly's status and progress, and its generation job's."""
    line = f"{assembly['status']} {assembly['progress']:.2f}"
    if assembly.get("generation_job_id") and assembly["status"] == "waiting_for_grains":
        job = client.get(f"/jobs/{assembly['generation_job_id']}").json()
        line += f", job {job['status']} {job['n_done']}/{job['n_requested']} grains"
    return line


def poll_assembly(client, assembly_id: str, timeout_s: float, started: float, label: str,
                  progress: Progress) -> tuple[dict, float | None, bool]:
    """Poll GET /assemblies/{id} until it finishes or timeout_s has passed since `started` (perf_counter).

    Returns (the last assembly seen, seconds from `started` to the first poll that saw it running or
    None, True when it timed out).
    """
    running_at, last_status, last_line = None, None, 0.0
    while True:
        assembly = client.get(f"/assemblies/{assembly_id}").raise_for_status().json()
        now = time.perf_counter()
        if assembly["status"] == "running" and running_at is None:
            running_at = now - started
        if assembly["status"] in FINISHED:
            return assembly, running_at, False
        if now - started > timeout_s:
            return assembly, running_at, True
        if assembly["status"] != last_status or now - last_line > STATUS_EVERY_S:
            progress(f"[{label}] {now - started:.0f} s: {_describe(assembly, client)}")
            last_status, last_line = assembly["status"], now
        time.sleep(POLL_S)


def assembly_job_ids(settings: Settings, assembly_id: str) -> list[str]:
    """Ids of the generation jobs made for an assembly's deficit, oldest first (read from the catalog)."""
    from sqlalchemy import select

    from sandgen.catalog.db import engine_for, session_scope
    from sandgen.catalog.models import Job

    with session_scope(settings) as s:
        rows = s.execute(select(Job.id, Job.params).order_by(Job.created_at)).all()
    engine_for(settings.catalog_url).dispose()  # the catalog is a scratch file, removed after the run
    return [job_id for job_id, params in rows if (params or {}).get("for_assembly") == assembly_id]


def job_figures(client, job_id: str, box: GrainFilter) -> dict:
    """A deficit job as GET /jobs/{id} reports it, and its stored grains inside the box (GET /stats)."""
    job = client.get(f"/jobs/{job_id}").raise_for_status().json()
    query = {**box.as_params(), "job": job_id}
    in_box = client.get("/stats", params=query).raise_for_status().json()["count"]
    created, started, finished = (_parse_time(job[k]) for k in ("created_at", "started_at", "finished_at"))
    return {
        "id": job_id, "status": job["status"], "error": job["error"], "targeted": bool(job["params"].get("box")),
        "requested": job["n_requested"], "stored": job["n_done"], "in_box": int(in_box),
        "attempts": job["attempts"], "hits": job["hits"], "yield": job["yield"],
        "batches": job["batches"], "created_at": job["created_at"], "finished_at": job["finished_at"],
        "run_s": (finished - started).total_seconds() if started and finished else None,
        "wait_s": (started - created).total_seconds() if started and created else None,
    }


def grain_totals(jobs: list[dict]) -> dict:
    """Grains requested, sampled, stored and stored inside the box, summed over the deficit jobs (an
    untargeted job samples the grains it stores)."""
    return {
        "requested": sum(j["requested"] for j in jobs),
        "sampled": sum(j["attempts"] if j["targeted"] and j["attempts"] is not None else j["stored"] for j in jobs),
        "stored": sum(j["stored"] for j in jobs),
        "in_box": sum(j["in_box"] for j in jobs),
    }


def time_split(assembly: dict, jobs: list[dict], posted_at: datetime, wall_s: float,
               running_at: float | None) -> dict:
    """Where the wall time went, from the catalog's timestamps: generation (first deficit job created to
    last one finished), pour (last job finished, or the POST, to the assembly's end: selection, pour,
    checks, metrics, bundle), and the rest (queueing, polling); `running_seen_s`: from the first poll that
    saw the assembly running to the end."""
    ended = _parse_time(assembly["updated_at"])
    first = _parse_time(jobs[0]["created_at"]) if jobs else None
    last = _parse_time(jobs[-1]["finished_at"]) if jobs else None
    generation = (last - first).total_seconds() if first and last else 0.0
    pour = (ended - (last or posted_at)).total_seconds() if assembly["status"] == "done" else None
    return {
        "generation_s": generation,
        "generation_run_s": sum(j["run_s"] or 0.0 for j in jobs),
        "pour_s": pour,
        "other_s": wall_s - generation - pour if pour is not None else None,
        "running_seen_s": wall_s - running_at if running_at is not None and assembly["status"] == "done" else None,
    }


def measure_model(kind: str, model_dir: Path, body: dict, timeout_s: float, threads: int | None, workdir: Path,
                  progress: Progress = _quiet) -> dict:
    """One assembly of `body` on an empty catalog with `model_dir` as the default model.

    Returns
    -------
    {"kind", "model_dir", "model_version", "status" (done, failed, cancelled, refused, timeout),
     "error", "assembly_id", "wall_s", "jobs" (per deficit job), "grains" (grain_totals), "time_split",
     "metrics" (METRIC_KEYS of a done assembly)}.
    """
    import httpx

    from sandgen.assembly.catalog_source import filters_from_params, grain_filter

    version = check_model(model_dir, kind == "conditional")
    settings = server_settings(model_dir, workdir / "data", threads)
    box = grain_filter(filters_from_params(body))
    out = {"kind": kind, "model_dir": str(model_dir), "model_version": version, "status": None, "error": None,
           "assembly_id": None, "wall_s": None, "jobs": [], "grains": grain_totals([]), "time_split": None,
           "metrics": None}
    progress(f"[{kind}] starting sandgen serve with {model_dir}")
    with running_server(settings, workdir / "api.log") as server, \
            httpx.Client(base_url=server.url, timeout=60) as client:
        posted_at, t0 = datetime.now(UTC), time.perf_counter()
        r = client.post("/assemblies", json=body)
        if r.status_code != 202:
            out |= {"status": "refused", "error": f"POST /assemblies answered {r.status_code}: {r.text}"}
            return out
        out["assembly_id"] = r.json()["id"]
        progress(f"[{kind}] assembly {out['assembly_id']} queued")
        try:
            assembly, running_at, timed_out = poll_assembly(client, out["assembly_id"], timeout_s, t0, kind, progress)
        except httpx.HTTPError as exc:
            out |= {"status": "error", "error": f"lost the server while polling: {exc}\n{server.log_tail()}"}
            return out
        wall = time.perf_counter() - t0
        jobs = [job_figures(client, j, box) for j in assembly_job_ids(settings, out["assembly_id"])]
    out |= {"wall_s": wall, "jobs": jobs, "grains": grain_totals(jobs)}
    if timed_out:
        return out | {"status": "timeout", "error": f"not finished after {timeout_s:.0f} s (status "
                                                    f"{assembly['status']}, progress {assembly['progress']:.2f})"}
    metrics = assembly["metrics"] or {}
    progress(f"[{kind}] {assembly['status']} after {wall:.1f} s")
    return out | {"status": assembly["status"], "error": assembly["error"],
                  "time_split": time_split(assembly, jobs, posted_at, wall, running_at),
                  "metrics": {k: metrics.get(k) for k in METRIC_KEYS} if assembly["status"] == "done" else None}


def verdict(runs: dict[str, dict]) -> tuple[float | None, bool, list[str]]:
    """(unconditional wall / conditional wall when both are done, passed, the reasons it did not pass)."""
    reasons = [f"the {kind} assembly ended {run['status']}: {run['error']}"
               for kind, run in runs.items() if run["status"] != "done"]
    if reasons:
        return None, False, reasons
    ratio = runs["unconditional"]["wall_s"] / runs["conditional"]["wall_s"]
    if ratio < TARGET_RATIO:
        reasons.append(f"the conditional run took {1 / ratio:.2f} of the unconditional run's wall time "
                       f"(ratio {ratio:.2f}, at least {TARGET_RATIO:g} wanted)")
    return ratio, not reasons, reasons


def run_assembly_deficit_bench(unconditional: Path, conditional: Path, range_name: str = "C",
                               box: GrainFilter | None = None, container: dict | None = None, seed: int = 0,
                               timeout_s: float = 7200.0, order: str = "unconditional-first",
                               threads: int | None = None, progress: Progress = _quiet) -> dict:
    """Time POST /assemblies of one range on an empty catalog with each model, in one run.

    Parameters
    ----------
    unconditional, conditional : model directories (checked first: onnx files, and the model's kind);
    range_name : the paper's range (A..F); box : a GrainFilter in its place (range reported `custom`);
    container : {"diameter_mm", "height_mm"} (default: AssemblyRequest's); seed : the request's seed;
    timeout_s : per assembly; order : a key of ORDERS; threads : SANDGEN_THREADS of the servers.

    Returns
    -------
    {"range", "box", "request", "order", "runs": {kind: measure_model(...)}, "ratio", "target_ratio",
     "passed", "reasons", "cpu_count", "load_average"}.

    Raises
    ------
    BenchError (a model that is not one, a server that does not start), ValueError (a bad range or order).
    """
    if order not in ORDERS:
        raise ValueError(f"unknown order {order!r}; expected one of {', '.join(ORDERS)}")
    label = "custom" if box is not None else range_name
    models = {"unconditional": Path(unconditional), "conditional": Path(conditional)}
    for kind, model_dir in models.items():
        check_model(model_dir, kind == "conditional")
    box = (box or range_box(range_name)).validate()
    body = request_body(box, container or default_container(), seed)
    runs = {}
    with tempfile.TemporaryDirectory(prefix="sandgen-assembly-deficit-") as tmp:
        for kind in ORDERS[order]:
            runs[kind] = measure_model(kind, models[kind], body, timeout_s, threads, Path(tmp) / kind, progress)
    ratio, passed, reasons = verdict(runs)
    return {"range": label, "box": box.as_params(),
            "request": body, "order": list(ORDERS[order]), "runs": {k: runs[k] for k in KINDS}, "ratio": ratio,
            "target_ratio": TARGET_RATIO, "passed": passed, "reasons": reasons, "cpu_count": os.cpu_count(),
            "load_average": list(os.getloadavg())}


def _cell(value, fmt: str = "{:.1f}") -> str:
    return "-" if value is None else fmt.format(value)


def summary_table(report: dict) -> str:
    """A short text table of the report: one row per model, then the ratio and the verdict."""
    head = ("| model | status | wall s | generation s | pour s | requested | stored | in box | in assembly | porosity "
            "| CN |\n|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for kind, run in report["runs"].items():
        split, metrics, grains = run["time_split"] or {}, run["metrics"] or {}, run["grains"]
        rows.append(f"| {kind} | {run['status']} | {_cell(run['wall_s'])} | {_cell(split.get('generation_s'))} "
                    f"| {_cell(split.get('pour_s'))} | {grains['requested']} | {grains['stored']} | {grains['in_box']} "
                    f"| {_cell(metrics.get('grains'), '{}')} | {_cell(metrics.get('porosity'), '{:.3f}')} "
                    f"| {_cell(metrics.get('CN'), '{:.2f}')} |")
    box = ", ".join(f"{k} {v:g}" for k, v in report["box"].items())
    verdict_line = (f"ratio unconditional / conditional wall: {_cell(report['ratio'], '{:.2f}')} "
                    f"(target >= {report['target_ratio']:g}): {'passed' if report['passed'] else 'FAILED'}")
    lines = [f"range {report['range']} ({box}), container {report['request']['container']}", head, *rows,
             verdict_line, *(f"  {r}" for r in report["reasons"])]
    return "\n".join(lines)
