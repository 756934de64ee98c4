"""Access control of the HTTP API: key dependencies, per-key limits, and the protective middleware.

- `require_key(scope)`: a dependency for mutating routes. 401 without a valid key, 403 for a revoked
  key or one without the scope, 429 + Retry-After over the key's requests per minute (keyed reads of
  grain pictures count apart, at ten times the limit: OWN_BUCKETS); a failed
  authentication gets 429 instead of 401 after too many failures from its address or for the key
  prefix it tried (a valid key is never refused for those). Returns the key's row, or
  None when keys are not required (embedded default on loopback). Limits are counted in Redis, or
  in the API process without one (sandgen.security.ratelimit.Limiter).
- `claim_grains(session, key, job_id, n, settings, targeted)`: inside the transaction that creates a job,
  count its worst-case work units against the key's queued-work cap and hourly budget (429 with
  the figures when over; sandgen.security.quota).
- `install_security(app, settings)`: call in the app factory before the routers are included: keyed
  reads (when configured), the HTTP guard (services.api.http_guard), CORS, the body-size limit (413),
  JSON-safe error answers, and 503
  (never a hang or a 500) when the catalog database cannot be reached.
"""

from __future__ import annotations

import asyncio
import logging
import re
from typing import Annotated, Callable

from fastapi import Depends, FastAPI, HTTPException, Request
from fastapi.responses import JSONResponse, Response
from fastapi.security import APIKeyHeader
from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey
from sandgen.config import Settings
from sandgen.security import policy
from sandgen.security.keystore import SCOPES, AuthError, authenticate
from sandgen.security.quota import QuotaError, claim_job
from sandgen.security.ratelimit import Limiter
from sandgen.security.tokens import key_prefix
from services.api.deps import get_session  # the route's own session dependency: one session per request
from services.api.http_guard import HttpGuard, duplicate_keys, is_json as _is_json, json_safe, shortened

log = logging.getLogger("sandgen.security")

KEY_HEADER = "X-API-Key"
#: Seconds a client is told to wait when the catalog database is unreachable.
DB_RETRY_AFTER_S = 5
#: Paths never keyed (probes and the API's own documents).
OPEN_PATHS = ("/healthz", "/readyz", "/openapi.json", "/docs")
#: Routes of owned objects: they check their viewer against the owner themselves (viewer_key).
OWNED_PREFIXES = ("/jobs/", "/assemblies/")
#: Keyed reads counted in a bucket of their own, at a multiple of the key's requests per minute: the
#: page's grid asks for one picture per card (40 a page), which would spend the key's limit for every
#: other request in three pages.
OWN_BUCKETS = {"pictures": (re.compile(r"/grains/[^/]+/picture\.png"), 10)}

api_key_header = APIKeyHeader(name=KEY_HEADER, auto_error=False,
                              description="API key (`sandgen keys create`); required on mutating routes in service mode.")


def _settings(request: Request) -> Settings:
    return request.app.state.settings


def _client_address(request: Request) -> str:
    """The client's address (the peer, or the one a trusted proxy forwarded: services.api.http_guard)."""
    return request.client.host if request.client else "unknown"


def _failure_buckets(request: Request, token: str | None) -> list[str]:
    """Rate-limit buckets of a failed authentication: a request without a key counts in its address's
    keyless bucket alone; a wrong key in its address's bucket and in the bucket of the key prefix tried."""
    address = _client_address(request)
    if not token:
        return [f"authmissing:addr:{address}"]
    buckets = [f"authfail:addr:{address}"]
    prefix = key_prefix(token) if isinstance(token, str) else None
    if prefix:
        buckets.append(f"authfail:prefix:{prefix}")
    return buckets


def _too_many(decision, detail: str) -> HTTPException:
    return HTTPException(status_code=429, detail=detail, headers={
        "Retry-After": str(decision.retry_after_s), "X-RateLimit-Limit": str(decision.limit),
        "X-RateLimit-Remaining": "0"})


def _refuse_failed(request: Request, token: str | None, exc: AuthError) -> HTTPException:
    """The answer to a failed authentication: 401 (403), or 429 + Retry-After once its address, or the key
    prefix it tried, has failed more than `SANDGEN_AUTH_FAILURES_PER_MINUTE` times in a minute.

    Only failures are counted, and only failures are refused: a valid key is served whatever its prefix
    or its address has suffered. Requests without a key are counted apart from wrong keys."""
    if exc.status != 401:  # a valid secret (revoked, or without the scope): nothing to throttle
        return HTTPException(status_code=exc.status, detail=exc.message)
    limiter, failures = request.app.state.limiter, _settings(request).sandgen_auth_failures_per_minute
    for bucket in _failure_buckets(request, token):
        decision = limiter.check(bucket, failures)
        if not decision.allowed:
            what = "requests without an API key" if not token else "failed authentications"
            return _too_many(decision, f"more than {failures} {what} in a minute from this address or for this "
                                       "key prefix: wait before trying again")
    return HTTPException(status_code=401, detail=exc.message, headers={"WWW-Authenticate": KEY_HEADER})


def _check(request: Request, session: Session, token: str | None, scope: str | None,
           bucket: str | None = None, factor: int = 1) -> ApiKey | None:
    """Authenticate `token` for `scope` and count the request against the key's rate limit (times
    `factor`, in the key's `bucket` of OWN_BUCKETS when one is named).

    The key is checked first, always: a valid key answers to its own rate limit alone. A failed
    authentication is counted and answered by _refuse_failed.
    """
    settings = _settings(request)
    try:
        key = authenticate(session, token, scope)
    except AuthError as exc:
        raise _refuse_failed(request, token, exc) from None
    if session.dirty:  # last_used_at moved
        session.commit()
    limit = factor * (key.rate_limit_per_minute or settings.sandgen_rate_limit_per_minute)
    decision = request.app.state.limiter.check(key.id if bucket is None else f"{key.id}:{bucket}", limit)
    if not decision.allowed:
        what = "requests" if bucket is None else f"requests for {bucket}"
        raise _too_many(decision, f"rate limit of {limit} {what} per minute exceeded for this API key")
    request.state.api_key = key
    return key


def report_limiter(app: FastAPI) -> None:
    """Say at startup where rate limits are counted, and loudly when that is not where they should be."""
    settings, limiter = _settings_of(app), app.state.limiter
    if limiter.url is None:
        level = logging.WARNING if not settings.embedded and policy.keys_required(settings) else logging.INFO
        log.log(level, "rate limits are counted in this API process (no Redis configured): each API process "
                "allows the full limit")
        return
    status = limiter.status()
    if status == "ok":
        log.info("rate limits are counted in Redis")
    else:
        log.warning("rate limiter unavailable at startup: %s", status)


def _settings_of(app: FastAPI) -> Settings:
    return app.state.settings


def require_key(scope: str) -> Callable[..., ApiKey | None]:
    """Dependency factory: the request's key, checked for `scope` (see the module docstring).

    Parameters
    ----------
    scope : one of SCOPES (`generate`, `assemble`, `read`, `admin`).
    """
    if scope not in SCOPES:
        raise ValueError(f"unknown scope {scope!r}")

    def dependency(request: Request, session: Annotated[Session, Depends(get_session)],
                   token: Annotated[str | None, Depends(api_key_header)]) -> ApiKey | None:
        if not policy.keys_required(_settings(request)):
            return None
        return _check(request, session, token, scope)

    dependency.__name__ = f"require_{scope}_key"
    return dependency


def viewer_key(request: Request, session: Annotated[Session, Depends(get_session)],
               token: Annotated[str | None, Depends(api_key_header)]) -> ApiKey | None:
    """Dependency of the routes of owned objects (jobs, assemblies): any live key, checked against
    the object's owner by the route (sandgen.security.owners.may_act_on). None when keys are not required."""
    if not policy.keys_required(_settings(request)):
        return None
    return _check(request, session, token, None)


GenerateKey = Annotated[ApiKey | None, Depends(require_key("generate"))]
ViewerKey = Annotated[ApiKey | None, Depends(viewer_key)]
AssembleKey = Annotated[ApiKey | None, Depends(require_key("assemble"))]
AdminKey = Annotated[ApiKey | None, Depends(require_key("admin"))]


def read_access(request: Request) -> None:
    """App-wide dependency: a `read` key on GET routes when `SANDGEN_KEYS_FOR_READS` is on.

    Reads the header itself (no OpenAPI security entry: reads are open by default). Mutating routes
    are checked by their own `require_key` dependency.
    """
    settings = _settings(request)
    path = request.url.path
    if (request.method not in ("GET", "HEAD") or path in OPEN_PATHS or path.startswith(OWNED_PREFIXES)
            or not policy.reads_keyed(settings)):
        return
    bucket, factor = next(((name, factor) for name, (pattern, factor) in OWN_BUCKETS.items()
                           if pattern.fullmatch(path)), (None, 1))
    with request.app.state.sessionmaker() as session:
        _check(request, session, request.headers.get(KEY_HEADER), "read", bucket, factor)


def claim_grains(session: Session, key: ApiKey | None, job_id: str, n: int, settings: Settings,
                 targeted: bool = False) -> None:
    """Count a new job of n grains against its key's queued-work cap and hourly budget, in work units
    (sandgen.security.quota: a targeted job reserves its attempt cap), in the transaction creating the job.

    No-op without a key (keys not required). Raises HTTPException 429 when over; the caller's
    transaction must then be rolled back (FastAPI's session dependency closes it uncommitted).
    """
    if key is None:
        return
    try:
        claim_job(session, key, job_id, n, settings.sandgen_max_queued_grains, targeted=targeted,
                  per_hour=settings.sandgen_max_sampled_per_hour)
    except QuotaError as exc:
        session.rollback()
        raise HTTPException(status_code=429, detail=str(exc)) from None


class BodySizeLimit:
    """ASGI middleware: 413 for a request body over `max_bytes` (declared or streamed), 408 for one
    that takes over `timeout_s` to arrive, 422 for a JSON body with a key given twice in one object
    (the JSON parser would keep the last one silently).

    The body is read up to the limit before the app sees it (bounded memory), then replayed.
    """

    def __init__(self, app, max_bytes: int, timeout_s: float = 30.0):
        self.app, self.max_bytes, self.timeout_s = app, max_bytes, timeout_s

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope.get("headers") or ()).get(b"content-length")
        if declared is not None:
            try:
                too_big = int(declared) > self.max_bytes
            except ValueError:
                return await self._refuse(scope, receive, send, 400, "invalid Content-Length header")
            if too_big:
                return await self._refuse(scope, receive, send, 413, self._message())
        chunks, size = [], 0
        deadline = asyncio.get_running_loop().time() + self.timeout_s
        while True:
            try:
                message = await asyncio.wait_for(receive(), deadline - asyncio.get_running_loop().time())
            except (asyncio.TimeoutError, ValueError):
                return await self._refuse(scope, receive, send, 408,
                                          f"the request body did not arrive within {self.timeout_s:g} s")
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_bytes:
                return await self._refuse(scope, receive, send, 413, self._message())
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body, replayed = b"".join(chunks), False
        if body and _is_json(scope):
            repeated = duplicate_keys(body)
            if repeated:
                return await self._refuse(scope, receive, send, 422, [
                    {"loc": ["body", shortened(key)], "msg": "given more than once in one JSON object; give it once",
                     "type": "value_error"} for key in repeated])

        async def replay():
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        return await self.app(scope, replay, send)

    def _message(self) -> str:
        return f"request body larger than {self.max_bytes} bytes"

    @staticmethod
    async def _refuse(scope, receive, send, status: int, detail):
        await JSONResponse({"detail": json_safe(detail)}, status_code=status,
                           headers={"Connection": "close"})(scope, receive, send)


def _invalid_request(request: Request, exc: Exception) -> JSONResponse:
    """FastAPI's 422, with the offending inputs made JSON-safe (NaN or a lone surrogate gave a 500 otherwise)
    and cut short (http_guard.shortened): a huge input is not echoed back whole."""
    from fastapi.encoders import jsonable_encoder

    errors = json_safe(jsonable_encoder(exc.errors()))
    for error in errors:
        if "input" in error:
            error["input"] = shortened(error["input"])
        error["loc"] = [shortened(part) for part in error.get("loc", ())]
    return JSONResponse({"detail": errors}, status_code=422)


def _http_error(request: Request, exc: Exception) -> Response:
    """Starlette's HTTPException answer, its detail made JSON-safe like the 422s."""
    if exc.status_code in (204, 304):
        return Response(status_code=exc.status_code, headers=exc.headers)
    return JSONResponse({"detail": json_safe(exc.detail)}, status_code=exc.status_code, headers=exc.headers)


def _database_unavailable(request: Request, exc: Exception) -> JSONResponse:
    log.warning("catalog database unavailable on %s %s: %s", request.method, request.url.path, exc)
    return JSONResponse({"detail": "the catalog database is unavailable; retry later"}, status_code=503,
                        headers={"Retry-After": str(DB_RETRY_AFTER_S)})


_MESSAGE = {"type": "object", "properties": {"detail": {"type": "string"}}, "required": ["detail"],
            "title": "Message"}
_KEY_RESPONSES = {
    "401": "No API key, or an invalid one (header X-API-Key)",
    "403": "The API key is revoked or lacks the route's scope",
    "429": "Over the key's requests per minute (Retry-After says when to come back), its queued-work cap or "
           "its hourly budget of work units, or too many failed authentications",
}


def _document_responses(app: FastAPI, settings: Settings) -> None:
    """Add the responses this module produces (401/403/429, 413, 503) to the app's OpenAPI document."""
    build = app.openapi

    def openapi() -> dict:
        if app.openapi_schema:
            return app.openapi_schema
        schema = build()
        schema.setdefault("components", {}).setdefault("schemas", {})["Message"] = _MESSAGE
        ref = {"content": {"application/json": {"schema": {"$ref": "#/components/schemas/Message"}}}}
        for path, operations in schema.get("paths", {}).items():
            for method, op in operations.items():
                responses = op.setdefault("responses", {})
                keyed = bool(op.get("security")) or (
                    method in ("get", "head") and path not in OPEN_PATHS and policy.reads_keyed(settings))
                if keyed:
                    for code, text in _KEY_RESPONSES.items():
                        responses.setdefault(code, {"description": text, **ref})
                if "requestBody" in op:
                    responses.setdefault("413", {"description": "Request body too large", **ref})
                if path != "/healthz":
                    responses.setdefault("503", {"description": "The catalog database is unavailable", **ref})
        return schema

    app.openapi = openapi


def install_security(app: FastAPI, settings: Settings) -> None:
    """Add keyed reads, trusted hosts, CORS, the body limit and the 503 handler to an app.

    Call before `include_router` (the read dependency applies to routes added afterwards).
    """
    from sqlalchemy import exc as sa_exc
    from starlette.middleware.cors import CORSMiddleware

    app.state.limiter = Limiter(policy.rate_limit_url(settings))
    app.router.dependencies.append(Depends(read_access))
    _document_responses(app, settings)
    from fastapi.exceptions import RequestValidationError
    from starlette.exceptions import HTTPException as StarletteHTTPException

    for error in (sa_exc.OperationalError, sa_exc.InterfaceError, sa_exc.TimeoutError):
        app.add_exception_handler(error, _database_unavailable)
    app.add_exception_handler(RequestValidationError, _invalid_request)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    # Middleware added last runs first: hosts, framing and the query are checked before CORS and the body.
    app.add_middleware(BodySizeLimit, max_bytes=settings.sandgen_max_body_bytes,
                       timeout_s=settings.sandgen_body_timeout_s)
    origins = policy.split_csv(settings.sandgen_cors_origins)
    if origins:
        app.add_middleware(CORSMiddleware, allow_origins=origins, allow_methods=["GET", "POST", "DELETE"],
                           allow_headers=[KEY_HEADER, "Content-Type"],
                           expose_headers=["Location", "Retry-After", "X-Next-Cursor"])
    app.add_middleware(HttpGuard, hosts=policy.allowed_hosts(settings), proxies=policy.trusted_proxies(settings))
