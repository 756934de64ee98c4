"""The FastAPI application factory.

`create_app(settings)` builds the app; its lifespan migrates the embedded SQLite catalog and starts
the embedded worker (no broker configured), or talks to Celery (service mode). Dependencies live in
services.api.deps (settings, session, dispatcher) so tests and extensions can override them.
"""

from __future__ import annotations

import gc
from contextlib import asynccontextmanager

from fastapi import FastAPI

from sandgen import __version__
from sandgen.catalog.db import session_factory, upgrade
from sandgen.config import MAX_GENERATE_N, Settings
from services.api.routes import assemblies, grains, health, jobs, models, pictures
from services.api.routes.docs import install_docs
from services.api.routes.web import install_web
from services.api.security import install_security, report_limiter
from services.worker.dispatch import dispatcher_for

DESCRIPTION = f"""Realistic 3D sand grains on demand, from a SQL grain catalog filled by diffusion workers.

Lengths are in mm. D is the diameter of a grain's minimum bounding sphere; C, F, E are compactness,
flatness and elongation from the surface orientation tensor (C + F + E = 1).

Filters (GET /grains, GET /stats): `d_min`, `d_max`, `c_min` ... `e_max` (inclusive), or `cfe` as a
compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI` with empty sides open (`0.3:0.6,:0.4,0.1:`).
`POST /grains:generate` accepts n from 1 to {MAX_GENERATE_N}.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the API for the given settings (default: from the environment)."""
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        report_limiter(app)
        worker = None
        if settings.embedded:
            upgrade(settings.catalog_url)
            if settings.sandgen_embedded_worker:
                from services.worker.embedded import EmbeddedWorker

                worker = EmbeddedWorker(settings).start()
                app.state.dispatcher.worker = worker
        # What startup made (modules, the app, the engine) lives as long as the process: out of the
        # collector's generations it costs the first requests no full collection.
        gc.collect()
        gc.freeze()
        try:
            yield
        finally:
            if worker is not None:
                worker.stop()

    app = FastAPI(title="sandgen", version=__version__, description=DESCRIPTION, lifespan=lifespan,
                  docs_url=None, redoc_url=None)  # /docs from local files: services.api.routes.docs
    app.state.settings = settings
    app.state.sessionmaker = session_factory(settings)
    app.state.dispatcher = dispatcher_for(settings)
    install_security(app, settings)  # keys, limits, hosts, CORS, body size, 503 on a lost database
    for module in (health, grains, pictures, jobs, assemblies, models):
        app.include_router(module.router)
    install_docs(app)  # Swagger UI at /docs, no CDN
    install_web(app)  # the catalog page at /
    return app
