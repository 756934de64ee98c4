"""Liveness and readiness."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse

from sandgen.catalog.db import ping
from sandgen.model.card import read_card
from services.api.deps import SettingsDep
from services.api.schemas import Health, Ready

router = APIRouter(tags=["health"])


@router.get("/healthz", response_model=Health, operation_id="healthz")
def healthz() -> Health:
    """The process is up."""
    return Health(status="ok")


def _check(fn) -> str:
    try:
        fn()
        return "ok"
    except Exception as exc:  # the reason is the answer
        return f"{type(exc).__name__}: {exc}"[:300]


@router.get("/readyz", response_model=Ready, operation_id="readyz",
            responses={503: {"model": Ready, "description": "A dependency is not reachable"}})
def readyz(request: Request, settings: SettingsDep):
    """Database, broker (or embedded worker), default model and the rate limiter's Redis (when one is
    configured) reachable: 200, else 503 with reasons."""
    def model() -> None:
        read_card(settings.resolve_model(None))

    checks = {
        "database": _check(lambda: ping(settings)),
        "broker": _check(request.app.state.dispatcher.ping),
        "model": _check(model),
        "rate_limiter": request.app.state.limiter.status(),
    }
    ok = all(v == "ok" for v in checks.values())
    body = Ready(status="ready" if ok else "not_ready", mode="embedded" if settings.embedded else "service",
                 checks=checks)
    return JSONResponse(body.model_dump(), status_code=200 if ok else 503)
