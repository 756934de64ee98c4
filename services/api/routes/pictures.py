"""Grain pictures: `GET /grains/{id}/picture.png`, a small rendering of the grain (the page's grid
shows one on every card), made once per grain and cached (sandgen.catalog.pictures)."""

from __future__ import annotations

from fastapi import APIRouter, Request, Response
from fastapi.responses import JSONResponse

from sandgen.catalog.models import is_row_id
from sandgen.catalog.pictures import MeshNotStored, grain_exists, grain_picture_png, picture_etag, pictures_dir
from sandgen.geometry.picture import PICTURE_SIZE, MeshNotDrawable
from sandgen.security import policy
from services.api.deps import GrainId, SessionDep, SettingsDep

router = APIRouter(tags=["grains"])

#: A day in the browser's cache; the entity tag answers a revalidation with 304.
MAX_AGE_S = 86_400


def _etag_matches(header: str | None, etag: str) -> bool:
    if not header:
        return False
    tags = [t.strip() for t in header.split(",")]
    return "*" in tags or etag in tags or f"W/{etag}" in tags


@router.get("/grains/{grain_id}/picture.png", name="grain_picture", operation_id="get_grain_picture",
            response_class=Response,
            responses={200: {"content": {"image/png": {"schema": {"type": "string", "format": "binary"}}},
                             "description": f"The picture, PNG, {PICTURE_SIZE} x {PICTURE_SIZE} pixels, "
                                            "transparent background."},
                       304: {"description": "Not modified (the If-None-Match entity tag is the picture's)"},
                       404: {"description": "No such grain"},
                       410: {"description": "The grain's mesh is no longer stored"},
                       422: {"description": "The grain's stored mesh cannot be drawn (damaged, or beyond the "
                                            "bounds of a picture's cost)"}})
def grain_picture(grain_id: GrainId, request: Request, session: SessionDep, settings: SettingsDep):
    """A small picture of the grain: its mesh seen along one fixed oblique direction (the same for every
    grain), shaded, fitted to the picture (the picture shows the shape; D gives the size). Rendered the
    first time it is asked for, then served from a cache; `ETag` and `Cache-Control` let browsers keep it.
    A grain whose mesh is gone is a 410, one whose stored mesh cannot be drawn a 422."""
    missing = JSONResponse({"detail": "no grain with this id"}, status_code=404)
    if not is_row_id(grain_id):
        return missing
    etag = picture_etag(grain_id)
    headers = {"ETag": etag, "Cache-Control": f"{'private' if policy.reads_keyed(settings) else 'public'}, "
                                              f"max-age={MAX_AGE_S}"}
    if _etag_matches(request.headers.get("if-none-match"), etag):
        return Response(status_code=304, headers=headers) if grain_exists(session, grain_id) else missing
    try:
        png = grain_picture_png(session, pictures_dir(settings.sandgen_data_dir), grain_id)
    except MeshNotStored as exc:  # e.g. a mesh reference whose grain is gone: the catalog lost that mesh
        return JSONResponse({"detail": str(exc)}, status_code=410)
    except MeshNotDrawable as exc:
        return JSONResponse({"detail": f"grain {grain_id}: its stored mesh cannot be drawn: {exc}"}, status_code=422)
    if png is None:
        return missing
    return Response(png, media_type="image/png", headers=headers)
