"""The HTTP layer: Host names (loopback by default, required off loopback), forwarded headers believed
from trusted proxies only, ambiguous framing, and slow clients cut off (a real uvicorn server)."""

import socket
import time

import httpx
import pytest
from fastapi.testclient import TestClient

from sandgen.catalog.db import engine_for, upgrade
from sandgen.config import Settings
from sandgen.security import policy
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app
from services.api.http_guard import _client_from_forwarded, host_name
from services.api.server import ApiServer, serve


def _settings(tmp_path, **over):
    base = dict(database_url=f"sqlite:///{tmp_path / 'catalog.sqlite'}", celery_broker_url=None,
                sandgen_data_dir=tmp_path, sandgen_embedded_worker=False, sandgen_model_dir=tmp_path / "none",
                sandgen_require_keys=False, sandgen_allowed_hosts="")
    return Settings(**(base | over))


def test_loopback_server_accepts_only_loopback_host_names(tmp_path):
    settings = _settings(tmp_path)
    upgrade(settings.catalog_url)
    with TestClient(create_app(settings), base_url="http://127.0.0.1:8000") as client:
        bad = ["evil.example:666", "evil.example", "127.0.0.1.evil.example", "localhost:x", "[::1", ""]
        codes = [client.get("/healthz", headers={"Host": h}).status_code for h in bad]
        record_bad_input("host_header_loopback", codes)
        assert codes == [400] * len(bad)
        for host in ("127.0.0.1:8000", "localhost:8000", "[::1]:8000", "localhost"):
            assert client.get("/healthz", headers={"Host": host}).status_code == 200, host
        r = client.post("/assemblies", json={"source": "catalog"}, headers={"Host": "evil.example:666"})
        assert r.status_code == 400 and "Location" not in r.headers
    engine_for(settings.catalog_url).dispose()


def test_off_loopback_needs_allowed_hosts(tmp_path):
    exposed = _settings(tmp_path, sandgen_host="0.0.0.0")
    assert "SANDGEN_ALLOWED_HOSTS" in policy.startup_problem(exposed)
    with pytest.raises(SystemExit, match="SANDGEN_ALLOWED_HOSTS"):
        serve(exposed, "0.0.0.0", 1)
    assert policy.startup_problem(_settings(tmp_path, sandgen_host="0.0.0.0", sandgen_allowed_hosts="api.lab")) is None
    assert policy.allowed_hosts(_settings(tmp_path, sandgen_allowed_hosts="*")) is None
    assert host_name("[::1]:8000") == "[::1]" and host_name("API.lab:443") == "api.lab" and host_name("a:b") is None


def test_forwarded_for_is_believed_from_trusted_proxies_only():
    import ipaddress

    proxies = [ipaddress.ip_network("10.0.0.0/8")]
    assert _client_from_forwarded("6.6.6.6, 203.0.113.9, 10.0.0.2", proxies, "10.0.0.1") == "203.0.113.9"
    assert _client_from_forwarded("not-an-ip", proxies, "10.0.0.1") == "10.0.0.1"


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("http")
    settings = _settings(tmp, sandgen_header_timeout_s=1.0, sandgen_body_timeout_s=1.0,
                         sandgen_keepalive_timeout_s=1.0, sandgen_trusted_proxies="10.0.0.0/8")
    upgrade(settings.catalog_url)
    api = ApiServer(settings, log_path=tmp / "api.log")
    yield api
    api.stop()


def _raw(port: int, data: bytes, wait_s: float = 5.0) -> bytes:
    """Send raw bytes, return what comes back until the server closes (or wait_s passes)."""
    with socket.create_connection(("127.0.0.1", port), timeout=wait_s) as s:
        s.sendall(data)
        out = b""
        try:
            while chunk := s.recv(4096):
                out += chunk
        except socket.timeout:
            out += b"<still open>"
        return out


def test_forged_forwarded_for_from_loopback_is_ignored(server):
    r = httpx.get(server.url + "/healthz", headers={"X-Forwarded-For": "6.6.6.6"})
    assert r.status_code == 200
    time.sleep(0.3)
    log = server.log_tail(20000)
    assert "GET /healthz" in log and "6.6.6.6" not in log


def test_ambiguous_framing_is_400(server):
    req = (b"POST /grains:generate HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
           b"Content-Length: 4\r\nTransfer-Encoding: chunked\r\n\r\n9\r\n{\"n\": 1}\r\n0\r\n\r\n")
    answer = _raw(server.port, req)
    record_bad_input("ambiguous_framing", [int(answer.split()[1]) if answer.startswith(b"HTTP/") else None])
    assert answer.startswith(b"HTTP/1.1 400"), answer[:200]


def test_slow_clients_are_cut_off(server):
    t0 = time.monotonic()
    headers = _raw(server.port, b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n")  # never ends its headers
    header_s = time.monotonic() - t0
    t0 = time.monotonic()
    body = _raw(server.port, b"POST /grains:generate HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json"
                             b"\r\nContent-Length: 100\r\n\r\n{\"n\":")
    body_s = time.monotonic() - t0
    t0 = time.monotonic()
    idle = _raw(server.port, b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")  # then stays idle
    idle_s = time.monotonic() - t0
    closed_idle = idle.startswith(b"HTTP/1.1 200") and b"<still open>" not in idle
    record_bad_input("slow_clients", [f"closed after {header_s:.1f} s without headers" if headers == b"" else "",
                                      int(body.split()[1]) if body.startswith(b"HTTP/") else "",
                                      f"idle keep-alive closed after {idle_s:.1f} s" if closed_idle else ""])
    assert headers == b"" and header_s < 3.5, (headers, header_s)
    assert body.startswith(b"HTTP/1.1 408") and body_s < 3.5, (body[:200], body_s)
    assert idle.startswith(b"HTTP/1.1 200") and b"<still open>" not in idle and idle_s < 3.5
