"""The catalog web page: `/` serves the bundled page (web/, built into services/api/static), `/static`
its files. Both stay outside the OpenAPI document and the API's access rules (the page is static; its
own calls to the API carry the key typed into it). The page's responses carry a strict CSP.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from starlette.requests import Request
from starlette.responses import FileResponse, PlainTextResponse
from starlette.staticfiles import StaticFiles

STATIC_DIR = Path(__file__).resolve().parents[1] / "static"

#: Own origin only: no inline script or style, no plugin, no framing; blob: for the images and downloads
#: the page makes from fetched bytes.
CONTENT_SECURITY_POLICY = "; ".join([
    "default-src 'none'",
    "script-src 'self'",
    "style-src 'self'",
    "img-src 'self' blob:",
    "connect-src 'self'",
    "base-uri 'none'",
    "form-action 'none'",
    "frame-ancestors 'none'",
])
PAGE_HEADERS = {
    "Content-Security-Policy": CONTENT_SECURITY_POLICY,
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Cache-Control": "no-cache",
}


class PageFiles(StaticFiles):
    """The bundle's files, with the page's security headers; a file is served at its own path only
    (StaticFiles would also serve `/static/app.js/`, its path normalised)."""

    async def get_response(self, path: str, scope):
        if scope["path"].endswith("/"):
            return PlainTextResponse("Not Found", status_code=404, headers=PAGE_HEADERS)
        response = await super().get_response(path, scope)
        response.headers.update(PAGE_HEADERS)
        return response


async def index(request: Request) -> FileResponse:
    return FileResponse(STATIC_DIR / "index.html", media_type="text/html", headers=PAGE_HEADERS)


def install_web(app: FastAPI) -> None:
    """Serve the page at `/` and its bundle at `/static` (plain Starlette routes: no API dependency)."""
    app.add_route("/", index, methods=["GET", "HEAD"], include_in_schema=False)
    app.mount("/static", PageFiles(directory=STATIC_DIR), name="static")
