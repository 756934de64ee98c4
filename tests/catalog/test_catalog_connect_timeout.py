"""A PostgreSQL server that never answers fails the connection within the connect timeout."""

import socket
import time

import pytest
from sqlalchemy.exc import OperationalError

from sandgen.catalog.db import PG_CONNECT_TIMEOUT_S, make_engine


def test_silent_server_fails_within_connect_timeout():
    with socket.socket() as silent:  # accepts TCP connections, never speaks
        silent.bind(("127.0.0.1", 0))
        silent.listen(8)
        port = silent.getsockname()[1]
        engine = make_engine(f"postgresql+psycopg://postgres@127.0.0.1:{port}/test")
        start = time.monotonic()
        with pytest.raises(OperationalError):
            with engine.connect():
                pass
        elapsed = time.monotonic() - start
        engine.dispose()
    assert elapsed < PG_CONNECT_TIMEOUT_S * 3
