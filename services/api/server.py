"""Running the API and workers as processes: `sandgen serve`, and start/stop helpers for tests and benches."""

from __future__ import annotations

import atexit
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

from sandgen.config import Settings


def header_timeout_protocol(timeout_s: float):
    """uvicorn's h11 protocol that closes a connection whose request headers take over `timeout_s`
    (from its opening, or from the previous response on a kept-alive connection): uvicorn itself
    waits for them forever, so a few slow clients could hold every connection."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol

    class HeaderTimeoutProtocol(H11Protocol):
        _header_timer = None

        def _arm(self) -> None:
            self._disarm()
            self._header_timer = self.loop.call_later(timeout_s, self._headers_too_slow)

        def _disarm(self) -> None:
            if self._header_timer is not None:
                self._header_timer.cancel()
                self._header_timer = None

        def _headers_too_slow(self) -> None:
            self._header_timer = None
            if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
                self.transport.close()

        def connection_made(self, transport) -> None:
            super().connection_made(transport)
            self._arm()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            if self.conn.their_state is not h11.IDLE:  # the request line and headers are in
                self._disarm()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            if not self.transport.is_closing():
                self._arm()

        def connection_lost(self, exc) -> None:
            self._disarm()
            super().connection_lost(exc)

    return HeaderTimeoutProtocol


def serve(settings: Settings, host: str, port: int, log_level: str = "info") -> None:
    """Run the API in this process with uvicorn until interrupted (embedded worker included when no broker).

    Refuses (SystemExit) settings it must not run with (sandgen.security.policy.startup_problem).
    Forwarded headers are the app's business (SANDGEN_TRUSTED_PROXIES), not uvicorn's, which would
    believe any from loopback. Slow clients are cut off: headers within SANDGEN_HEADER_TIMEOUT_S,
    idle keep-alive connections after SANDGEN_KEEPALIVE_TIMEOUT_S, bodies within SANDGEN_BODY_TIMEOUT_S.
    """
    import uvicorn

    from sandgen.security import policy
    from services.api.app import create_app

    problem = policy.startup_problem(settings)
    if problem:
        raise SystemExit(f"sandgen serve: {problem}")
    uvicorn.run(create_app(settings), host=host, port=port, log_level=log_level, timeout_graceful_shutdown=10,
                proxy_headers=False, http=header_timeout_protocol(settings.sandgen_header_timeout_s),
                timeout_keep_alive=settings.sandgen_keepalive_timeout_s)


def free_port() -> int:
    """An unused TCP port on 127.0.0.1."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


_RUNNING: set["ManagedProcess"] = set()


def _libc_prctl():
    try:
        import ctypes

        return ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None


_PRCTL = _libc_prctl() if sys.platform == "linux" else None  # resolved here, not in the forked child


def _die_with_parent() -> None:
    """In the child before exec: SIGTERM when the thread that started it dies (PR_SET_PDEATHSIG),
    so a killed test or bench run leaves no server or worker behind."""
    _PRCTL(1, signal.SIGTERM)


@atexit.register
def _stop_all() -> None:
    for proc in list(_RUNNING):
        proc.stop(timeout=10)


class ManagedProcess:
    """A child process started with a given environment, stopped with SIGTERM then SIGKILL.

    Start it from the main thread: it is also sent SIGTERM when the starting thread dies, and
    stopped at interpreter exit.
    """

    def __init__(self, args: list[str], env: dict[str, str], log_path: Path | None = None):
        self.args, self.log_path = args, log_path
        self._log = open(log_path, "ab") if log_path else subprocess.DEVNULL
        self.proc = subprocess.Popen(args, env={**os.environ, **env}, stdout=self._log, stderr=subprocess.STDOUT,
                                     start_new_session=True,
                                     preexec_fn=_die_with_parent if _PRCTL is not None else None)
        _RUNNING.add(self)

    @property
    def pid(self) -> int:
        return self.proc.pid

    def alive(self) -> bool:
        return self.proc.poll() is None

    def log_tail(self, n: int = 4000) -> str:
        return self.log_path.read_text(errors="replace")[-n:] if self.log_path else ""

    def stop(self, timeout: float = 30.0) -> int | None:
        """SIGTERM the process group, wait up to timeout, then SIGKILL; returns the exit code."""
        if self.alive():
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        if self._log is not subprocess.DEVNULL and not self._log.closed:
            self._log.close()
        _RUNNING.discard(self)
        return self.proc.returncode

    def __enter__(self) -> "ManagedProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


def settings_env(settings: Settings) -> dict[str, str]:
    """Environment variables that reproduce the settings in a child process."""
    env = {}
    for name, value in settings.model_dump().items():
        if value is None:
            continue
        env[name.upper()] = ("1" if value else "0") if isinstance(value, bool) else str(value)
    for name in ("DATABASE_URL", "CELERY_BROKER_URL"):
        if getattr(settings, name.lower()) is None:
            env[name] = ""  # unset in the child even if set here
    return env


class ApiServer(ManagedProcess):
    """`sandgen serve` on a free port of 127.0.0.1; `.url` is its base URL."""

    def __init__(self, settings: Settings, log_path: Path | None = None, port: int | None = None,
                 wait_s: float = 60.0):
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        super().__init__([sys.executable, "-m", "services.cli", "serve", "--host", "127.0.0.1", "--port",
                          str(self.port)], settings_env(settings), log_path)
        self.wait_healthy(wait_s)

    def wait_healthy(self, wait_s: float) -> None:
        """Block until GET /healthz answers 200; RuntimeError with the log when it does not."""
        deadline = time.monotonic() + wait_s
        while time.monotonic() < deadline:
            if not self.alive():
                raise RuntimeError(f"API server exited ({self.proc.returncode}):\n{self.log_tail()}")
            try:
                if httpx.get(self.url + "/healthz", timeout=2).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        self.stop()
        raise RuntimeError(f"API server not healthy after {wait_s} s:\n{self.log_tail()}")


class CeleryWorker(ManagedProcess):
    """`sandgen worker` (a real Celery worker process) on the given queues."""

    def __init__(self, settings: Settings, queues: str = "generation", concurrency: int = 1,
                 log_path: Path | None = None):
        self.queues = queues
        super().__init__([sys.executable, "-m", "services.cli", "worker", "--queues", queues,
                          "--concurrency", str(concurrency)], settings_env(settings), log_path)
