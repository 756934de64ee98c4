"""Settings of the whole product, read from the environment (one pydantic-settings class).

Environment variables carry no prefix: `DATABASE_URL`, `CELERY_BROKER_URL`, `SANDGEN_MODEL_DIR`, ...

Embedded default: with neither `DATABASE_URL` nor `CELERY_BROKER_URL` set, the catalog is a SQLite
file under `SANDGEN_DATA_DIR` and the API process runs an in-process worker (a spawned child).
Service mode: `DATABASE_URL` (PostgreSQL via psycopg) and `CELERY_BROKER_URL` (Redis).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from sandgen.paths import DEFAULT_MODEL_DIR

#: Most grains one `POST /grains:generate` may ask for (documented in the README and the API).
MAX_GENERATE_N = 10_000
#: Most grains of one batch task.
MAX_BATCH_SIZE = 128


class Settings(BaseSettings):
    """Every setting of sandgen; build with `Settings()` (environment) or keyword overrides."""

    model_config = SettingsConfigDict(env_prefix="", extra="ignore", case_sensitive=False)

    database_url: str | None = Field(
        default=None, description="SQLAlchemy URL; unset = SQLite file in data_dir (embedded default)."
    )
    celery_broker_url: str | None = Field(
        default=None, description="Celery broker (Redis) URL; unset = in-process embedded worker."
    )
    sandgen_data_dir: Path = Field(
        default=Path.home() / ".sandgen", description="Folder of the embedded SQLite catalog and bundles."
    )
    sandgen_model_dir: Path = Field(
        default=DEFAULT_MODEL_DIR, description="Default model directory; unset = the model shipped in the package.")
    sandgen_models_dir: Path | None = Field(
        default=None,
        description="Folder whose sub-folders are the models a request may name; default: parent of the model dir.",
    )
    sandgen_backend: Literal["onnx", "torch"] = Field(default="onnx", description="Default sampling backend.")
    sandgen_batch_size: int = Field(default=MAX_BATCH_SIZE, ge=1, le=MAX_BATCH_SIZE)
    sandgen_max_generate: int = Field(default=MAX_GENERATE_N, ge=1, le=MAX_GENERATE_N)
    sandgen_task_retries: int = Field(default=3, ge=0, description="Retries of a failed batch task.")
    sandgen_retry_backoff_s: float = Field(default=2.0, ge=0, description="First retry delay; doubles each retry.")
    sandgen_poll_s: float = Field(default=0.5, gt=0, description="Embedded worker: seconds between catalog polls.")
    sandgen_embedded_worker: bool = Field(
        default=True, description="Embedded mode only: start the in-process worker with the API."
    )
    sandgen_threads: int = Field(default=1, ge=1, description="Compute threads of one worker process.")
    sandgen_reference_dir: Path | None = Field(
        default=None, description="Grain folder that `source: reference` assemblies draw from."
    )
    sandgen_generation_queue: str = "generation"
    sandgen_deposition_queue: str = "deposition"
    sandgen_host: str = "127.0.0.1"
    sandgen_port: int = 8000
    # Access control and limits (sandgen.security; the README's service-mode section lists them).
    sandgen_require_keys: bool | None = Field(
        default=None, description="API keys on mutating routes; unset = required unless embedded on loopback.")
    sandgen_keys_for_reads: bool = Field(default=False, description="Also require a 'read' key on GET routes.")
    sandgen_rate_limit_per_minute: int = Field(default=120, ge=1, description="Requests per minute per key.")
    sandgen_auth_failures_per_minute: int = Field(
        default=10, ge=1, description=("Failed authentications per minute per client address and per key prefix "
                                       "(and, counted apart, requests without a key per address); a valid key is "
                                       "never refused for them."))
    sandgen_max_queued_grains: int = Field(default=100_000, ge=1, description=(
        "Queued work per key, in work units: a grain asked for costs 1, or up to 60 inside a box (its 20 "
        "attempts of 3 units: sandgen.security.quota)."))
    sandgen_max_sampled_per_hour: int = Field(default=100_000, ge=1, description=(
        "Work units sampled (reserved while unfinished) by the jobs one key made in the last hour."))
    sandgen_redis_url: str | None = Field(
        default=None, description="Redis of the rate limiter; unset = CELERY_BROKER_URL; neither = counted in the API process.")
    sandgen_cors_origins: str = Field(default="", description="Comma-separated CORS origins; empty = no CORS.")
    sandgen_allowed_hosts: str = Field(
        default="", description="Comma-separated accepted Host names (port aside); * = any; empty = localhost, "
        "127.0.0.1 and [::1] when bound to loopback, and `sandgen serve` refuses to start off loopback.")
    sandgen_trusted_proxies: str = Field(
        default="", description="Comma-separated addresses or networks whose X-Forwarded-For/-Proto are "
        "believed; empty = none (the peer address is the client).")
    sandgen_header_timeout_s: float = Field(
        default=10.0, gt=0, description="Seconds a connection may take to send a request's headers (then closed).")
    sandgen_keepalive_timeout_s: float = Field(
        default=5.0, gt=0, description="Seconds an idle keep-alive connection is kept open.")
    sandgen_body_timeout_s: float = Field(
        default=30.0, gt=0, description="Seconds a request may take to send its body (then 408).")
    sandgen_max_body_bytes: int = Field(default=65_536, ge=1024, description="Largest request body (413 above).")
    sandgen_reliability_dir: Path = Field(
        default=Path("out") / "reliability", description="Folder of the reliability records the fault tests write.")
    sandgen_model_cache: int = Field(default=8, ge=1, description=(
        "Loaded models a worker process keeps, the least recently used dropped first (about 24 MB each for "
        "the shipped model after the first: `sandgen bench model-memory`)."))
    sandgen_reconcile_s: float = Field(
        default=30.0, gt=0, description="Service mode: seconds between reconciler passes (lost batches re-sent).")

    @property
    def embedded(self) -> bool:
        """True when no broker is configured: jobs run in a child of the API process."""
        return not self.celery_broker_url

    @property
    def catalog_url(self) -> str:
        """The database URL in force (the embedded SQLite file when DATABASE_URL is unset)."""
        if self.database_url:
            url = self.database_url
            if url.startswith("postgresql://") or url.startswith("postgres://"):
                url = "postgresql+psycopg://" + url.split("://", 1)[1]
            return url
        return f"sqlite:///{(self.sandgen_data_dir / 'catalog.sqlite').resolve()}"

    @property
    def models_dir(self) -> Path:
        """Folder of named models (`model=NAME` in a generation request)."""
        return self.sandgen_models_dir or self.sandgen_model_dir.parent

    @property
    def bundles_dir(self) -> Path:
        """Folder where assembly bundles are written."""
        return self.sandgen_data_dir / "bundles"

    def resolve_model(self, name: str | None) -> Path:
        """Model directory for a request's `model` (None = the default model): sandgen.model.registry.

        Raises
        ------
        sandgen.model.registry.UnknownModel (a ValueError) naming the served models, when no model of
        that name is served (no such sub-folder with a model.json, or no model at all).
        """
        from sandgen.model.registry import ModelRegistry

        return ModelRegistry.of(self).resolve(name)
