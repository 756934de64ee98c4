"""The API's interactive documentation at `/docs`: Swagger UI from the installed `swagger-ui-py`
package (nothing from a CDN, so it works offline), under a Content-Security-Policy of its own origin
with no framing. No inline script: the page's start-up script is a file of its own.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from starlette.requests import Request
from starlette.responses import FileResponse, HTMLResponse, PlainTextResponse, Response

#: Swagger UI's own files, as the package ships them.
ASSETS = {"swagger-ui-bundle.js": "text/javascript", "swagger-ui.css": "text/css"}

#: Own origin only. Swagger UI sets style attributes and draws its icons as data: images, hence those two.
DOCS_CSP = "; ".join([
    "default-src 'none'",
    "script-src 'self'",
    "style-src 'self' 'unsafe-inline'",
    "img-src 'self' data:",
    "connect-src 'self'",
    "base-uri 'none'",
    "form-action 'none'",
    "frame-ancestors 'none'",
])
DOCS_HEADERS = {
    "Content-Security-Policy": DOCS_CSP,
    "X-Frame-Options": "DENY",
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
}

_PAGE = """<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title} - API documentation</title>
<link rel="stylesheet" href="/docs/swagger-ui.css">
</head>
<body>
<div id="swagger-ui"></div>
<script src="/docs/swagger-ui-bundle.js"></script>
<script src="/docs/start.js"></script>
</body>
</html>
"""

_START = """window.ui = SwaggerUIBundle({
  url: "/openapi.json",
  dom_id: "#swagger-ui",
  deepLinking: true,
  presets: [SwaggerUIBundle.presets.apis],
  layout: "BaseLayout",
});
"""


def assets_dir() -> Path:
    """The folder of Swagger UI's files in the installed swagger-ui-py package."""
    import swagger_ui

    return Path(swagger_ui.__file__).resolve().parent / "static"


def install_docs(app: FastAPI) -> None:
    """Serve `/docs` and its three files (the app is made with docs_url=None, redoc_url=None)."""
    page = _PAGE.format(title=app.title)

    async def docs(request: Request) -> HTMLResponse:
        return HTMLResponse(page, headers=DOCS_HEADERS)

    async def start(request: Request) -> Response:
        return Response(_START, media_type="text/javascript", headers=DOCS_HEADERS)

    async def asset(request: Request) -> Response:
        name = request.path_params["name"]
        if name not in ASSETS:
            return PlainTextResponse("Not Found", status_code=404, headers=DOCS_HEADERS)
        return FileResponse(assets_dir() / name, media_type=ASSETS[name], headers=DOCS_HEADERS)

    app.add_route("/docs", docs, methods=["GET", "HEAD"], include_in_schema=False)
    app.add_route("/docs/start.js", start, methods=["GET", "HEAD"], include_in_schema=False)
    app.add_route("/docs/{name}", asset, methods=["GET", "HEAD"], include_in_schema=False)
