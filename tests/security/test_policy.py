"""When keys are required, and where limits are counted, from the settings."""

import pytest

from sandgen.config import Settings
from sandgen.security.policy import keys_required, rate_limit_url, reads_keyed, split_csv


@pytest.mark.parametrize("host, required", [
    ("127.0.0.1", False), ("localhost", False), ("::1", False), ("127.0.0.7", False),
    ("0.0.0.0", True), ("::", True), ("192.168.1.4", True), ("sandgen.example.org", True),
])
def test_embedded_default_needs_keys_off_loopback_only(host, required):
    assert keys_required(Settings(celery_broker_url=None, sandgen_host=host)) is required


def test_service_mode_needs_keys_and_the_setting_decides_when_given():
    service = Settings(celery_broker_url="redis://127.0.0.1:1/0", sandgen_host="127.0.0.1")
    assert keys_required(service)
    assert not keys_required(Settings(celery_broker_url="redis://127.0.0.1:1/0", sandgen_require_keys=False))
    assert keys_required(Settings(celery_broker_url=None, sandgen_require_keys=True))
    assert not reads_keyed(service) and reads_keyed(Settings(celery_broker_url="redis://x:1/0",
                                                             sandgen_keys_for_reads=True))


def test_rate_limit_redis_and_lists():
    assert rate_limit_url(Settings(celery_broker_url=None)) is None
    assert rate_limit_url(Settings(celery_broker_url="redis://h:1/0")) == "redis://h:1/0"
    assert rate_limit_url(Settings(celery_broker_url="redis://h:1/0", sandgen_redis_url="redis://r:2/3")) == \
        "redis://r:2/3"
    assert split_csv(" a, b,,c ") == ["a", "b", "c"] and split_csv("") == []
