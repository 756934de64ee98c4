"""The `Idempotency-Key` header of the creating routes (POST /grains:generate, POST /assemblies).

    replay = begin(session, key, header, route, body)
    if isinstance(replay, Response): return replay   # the first answer, no new job
    ... create the job in the same transaction ...
    finish(replay, 202, out)                          # before the commit

See sandgen.security.idempotency for the rules (24 h per API key, 422 for another body).
"""

from __future__ import annotations

from typing import Annotated

from fastapi import Header, HTTPException
from fastapi.responses import JSONResponse
from pydantic import BaseModel
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey, IdempotencyKey
from sandgen.security import idempotency
from services.api.deps import unprocessable

HEADER = "Idempotency-Key"

IdempotencyHeader = Annotated[str | None, Header(
    alias=HEADER, min_length=1, max_length=255, pattern=r"^[\x21-\x7e]+$",
    description="Any 1 to 255 visible ASCII characters: a request sent again with the same key (and the same "
                "body) within 24 h gets the first answer and makes no new job; another body gets a 422.")]


def _replay(row: IdempotencyKey) -> JSONResponse:
    headers = {"Idempotent-Replayed": "true"}
    if isinstance(row.response, dict) and row.response.get("url"):
        headers["Location"] = row.response["url"]
    return JSONResponse(row.response, status_code=row.status_code, headers=headers)


def begin(session: Session, key: ApiKey | None, header: str | None, route: str,
          body: BaseModel) -> JSONResponse | IdempotencyKey | None:
    """The first answer to replay, or the claimed row to fill with `finish`, or None without a header."""
    if header is None:
        return None
    owner = key.id if key is not None else idempotency.ANONYMOUS
    # a field sent with its default value (`"steps": null`) asks for what leaving it out asks for
    print_ = idempotency.fingerprint(route, body.model_dump(mode="json", exclude_defaults=True))
    for _ in range(2):
        try:
            row = idempotency.lookup(session, owner, header, print_)
        except idempotency.IdempotencyConflict as exc:
            session.rollback()
            raise unprocessable(HEADER, str(exc), "header") from None
        if row is not None:
            session.commit()  # the expired keys forgotten
            return _replay(row)
        try:
            return idempotency.claim(session, owner, header, print_)
        except IntegrityError:  # a concurrent request with this key committed first: replay its answer
            session.rollback()
    raise HTTPException(status_code=409, detail=f"a request with this {HEADER} is still being processed; retry")


def finish(row: IdempotencyKey | JSONResponse | None, status_code: int, out: BaseModel) -> None:
    """Remember the answer of a claimed key (call before the transaction commits)."""
    if isinstance(row, IdempotencyKey):
        row.status_code, row.response = status_code, out.model_dump(mode="json", by_alias=True)
