"""ASGI middleware of the HTTP layer, before any route: Host names, forwarded headers, framing, query form.

- The Host header must name an allowed host (sandgen.security.policy.allowed_hosts): 400 otherwise,
  so URLs the API builds (Location, url fields) never carry a forged host, and a DNS-rebinding page
  cannot reach a loopback server.
- `X-Forwarded-For` / `X-Forwarded-Proto` are believed only from `SANDGEN_TRUSTED_PROXIES`; from
  anyone else they are ignored (the peer is the client, in logs and in per-address limits).
- A request with both `Content-Length` and `Transfer-Encoding` is ambiguous (request smuggling): 400.
- A query parameter given twice is a 422 (every parameter of this API takes one value).
- A path with an encoded slash (`%2F`) is a 404: routing sees the decoded path, so
  `/grains/{id}%2Fmesh` would otherwise reach `/grains/{id}/mesh`; no path of this API holds one.
"""

from __future__ import annotations

import ipaddress
import json
import math
from urllib.parse import parse_qsl

from fastapi.responses import JSONResponse


def host_name(header: str) -> str | None:
    """The name of a Host header without its port (`[::1]:8000` -> `[::1]`), None when malformed."""
    header = header.strip().lower()
    if header.startswith("["):
        end = header.find("]")
        if end < 0:
            return None
        name, rest = header[:end + 1], header[end + 1:]
    else:
        name, colon, port = header.partition(":")
        rest = colon + port
    if rest and not (rest.startswith(":") and rest[1:].isdigit()):
        return None
    return name or None


def _client_from_forwarded(value: str, proxies: list, peer: str) -> str:
    """The right-most address of X-Forwarded-For that is not a trusted proxy (the client as seen by them)."""
    for item in reversed([p.strip() for p in value.split(",") if p.strip()]):
        try:
            addr = ipaddress.ip_address(item)
        except ValueError:
            return peer  # garbage from outside the proxies: keep the peer
        if not any(addr in net for net in proxies):
            return item
    return peer


def _trusted(host: str, proxies: list) -> bool:
    try:
        addr = ipaddress.ip_address(host)
    except ValueError:
        return False
    return any(addr in net for net in proxies)


class HttpGuard:
    """The checks of the module docstring, in that order."""

    def __init__(self, app, hosts: list[str] | None, proxies: list):
        self.app, self.proxies = app, proxies
        # an entry may carry a port (`api.lab:443`): names are compared without it
        self.hosts = {host_name(h) or h for h in hosts} if hosts is not None else None

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = {}
        for name, value in scope.get("headers") or ():
            headers.setdefault(name.decode("latin-1").lower(), []).append(value.decode("latin-1"))
        if self.hosts is not None:
            name = host_name((headers.get("host") or [""])[0])
            if name is None or name not in self.hosts or len(headers.get("host", [])) > 1:
                return await _refuse(scope, receive, send, 400, "invalid Host header")
        if b"%2f" in (scope.get("raw_path") or b"").lower():
            return await _refuse(scope, receive, send, 404, "Not Found: a path segment holds an encoded slash (%2F)")
        if "content-length" in headers and "transfer-encoding" in headers:
            return await _refuse(scope, receive, send, 400,
                                 "a request may carry Content-Length or Transfer-Encoding, not both")
        client = scope.get("client")
        if client and self.proxies and _trusted(client[0], self.proxies):
            forwarded = ",".join(headers.get("x-forwarded-for", []))
            if forwarded:
                scope["client"] = (_client_from_forwarded(forwarded, self.proxies, client[0]), 0)
            proto = (headers.get("x-forwarded-proto") or [""])[-1].strip().lower()
            if proto in ("http", "https"):
                scope["scheme"] = proto
        query = scope.get("query_string", b"").decode("latin-1")
        if query:
            seen, repeated = set(), []
            for key, _ in parse_qsl(query, keep_blank_values=True):
                if key in seen and key not in repeated:
                    repeated.append(key)
                seen.add(key)
            if repeated:
                detail = [{"loc": ["query", key], "msg": "given more than once; give it once",
                           "type": "value_error"} for key in repeated]
                return await _refuse(scope, receive, send, 422, detail)
        return await self.app(scope, receive, send)


def json_safe(value):
    """A value JSON and UTF-8 can say back: non-finite floats as strings (a request may carry NaN),
    lone surrogates escaped as backslash-u text (a request may carry them; UTF-8 cannot encode them)."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, str):
        try:
            value.encode("utf-8")
            return value
        except UnicodeEncodeError:
            return value.encode("utf-8", "backslashreplace").decode("utf-8")
    if isinstance(value, dict):
        return {json_safe(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


#: The most characters of a request's own input a 422 says back (a 100 KB input gets no 100 KB answer).
MAX_ECHO_CHARS = 200


def shortened(value, limit: int = MAX_ECHO_CHARS):
    """A piece of the request to say back in an error: as it is when short, else its first `limit`
    characters (as JSON text for a list or an object) with how long it was."""
    if isinstance(value, (int, float, bool)) or value is None:
        return value
    text = value if isinstance(value, str) else json.dumps(json_safe(value), ensure_ascii=False, default=str)
    if len(text) <= limit:
        return value
    return f"{text[:limit]}... ({len(text)} characters in all)"


def is_json(scope) -> bool:
    """True when a request declares a JSON body (application/json or +json)."""
    for name, value in scope.get("headers") or ():
        if name.lower() == b"content-type":
            media = value.split(b";", 1)[0].strip().lower()
            return media == b"application/json" or media.endswith(b"+json")
    return False


def duplicate_keys(body: bytes) -> list[str]:
    """Keys given twice in one object of a JSON document ([] when none, or when it is no valid JSON:
    the parser of the route then says why)."""
    repeated: list[str] = []

    def pairs(items):
        seen = set()
        for key, _ in items:
            if key in seen and key not in repeated:
                repeated.append(key)
            seen.add(key)
        return dict(items)

    try:
        json.loads(body, object_pairs_hook=pairs)
    except (ValueError, RecursionError):
        return []
    return repeated


async def _refuse(scope, receive, send, status: int, detail):
    await JSONResponse({"detail": json_safe(detail)}, status_code=status,
                       headers={"Connection": "close"} if status == 400 else None)(scope, receive, send)
