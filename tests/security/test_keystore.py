"""API keys in the catalog (SQLite and PostgreSQL): create, authenticate, scopes, revoke, list."""

import pytest
from sqlalchemy import select

from sandgen.catalog.models import ApiKey
from sandgen.security.keystore import (AuthError, authenticate, create_key, find_key, key_summary, list_keys,
                                       parse_scopes, revoke_key)


def _make(session_maker, name="ci", scopes="generate", **limits):
    with session_maker.begin() as s:
        row, token = create_key(s, name, scopes, **limits)
        return row.id, row.prefix, token


def _auth_status(session_maker, token, scope):
    with session_maker.begin() as s:
        try:
            authenticate(s, token, scope)
            return 200
        except AuthError as exc:
            return exc.status


def test_created_key_authenticates_for_its_scopes_only(session_maker):
    key_id, _, token = _make(session_maker, scopes="generate,assemble")
    with session_maker.begin() as s:
        assert authenticate(s, token, "generate").id == key_id
        assert authenticate(s, token, "assemble").id == key_id
    with session_maker.begin() as s:
        with pytest.raises(AuthError) as exc:
            authenticate(s, token, "admin")
    assert exc.value.status == 403 and "'admin' scope" in exc.value.message
    with session_maker.begin() as s:
        assert s.get(ApiKey, key_id).last_used_at is not None


def test_admin_key_has_every_scope(session_maker):
    _, _, token = _make(session_maker, scopes="admin")
    assert [_auth_status(session_maker, token, sc) for sc in ("generate", "assemble", "read", "admin")] == [200] * 4


def test_missing_unknown_and_wrong_keys_get_401(session_maker):
    _, prefix, token = _make(session_maker)
    wrong_secret = f"sgk_{prefix}_" + "x" * 43
    for bad in (None, "", "garbage", "sgk_0123456789ab_" + "y" * 43, wrong_secret, token + "z"):
        assert _auth_status(session_maker, bad, "generate") == 401, bad


def test_revoked_key_gets_403_and_revoke_is_idempotent(session_maker):
    key_id, prefix, token = _make(session_maker)
    with session_maker.begin() as s:
        first = revoke_key(s, prefix).revoked_at.replace(tzinfo=None)
    with session_maker.begin() as s:
        assert revoke_key(s, key_id).revoked_at.replace(tzinfo=None) == first
    assert _auth_status(session_maker, token, "generate") == 403


def test_key_is_stored_hashed_never_in_clear(session_maker):
    key_id, _, token = _make(session_maker)
    secret = token.split("_", 2)[2]
    with session_maker() as s:
        row = s.execute(select(ApiKey).where(ApiKey.id == key_id)).scalar_one()
        stored = " ".join(str(getattr(row, c.key)) for c in ApiKey.__table__.columns)
    assert secret not in stored and token not in stored
    assert "key" not in key_summary(row) and "key_hash" not in key_summary(row) and "salt" not in key_summary(row)


def test_list_and_find(session_maker):
    a = _make(session_maker, name="a")
    b = _make(session_maker, name="b", scopes="read", rate_limit_per_minute=5, max_queued_grains=100)
    with session_maker.begin() as s:
        revoke_key(s, a[0])
    with session_maker() as s:
        assert [k.name for k in list_keys(s)] == ["a", "b"]
        assert [k.name for k in list_keys(s, include_revoked=False)] == ["b"]
        assert find_key(s, b[2]).id == b[0]  # by the whole key
        row = find_key(s, b[1])
        assert (row.rate_limit_per_minute, row.max_queued_grains, row.scopes) == (5, 100, ["read"])
        with pytest.raises(LookupError):
            find_key(s, "0123456789ab")


@pytest.mark.parametrize("catalog_url", ["sqlite"], indirect=True)
@pytest.mark.parametrize("name, scopes, limits, message", [
    ("", "generate", {}, "name"),
    ("x" * 256, "generate", {}, "name"),
    ("ok", "generate,root", {}, "unknown scope"),
    ("ok", " , ", {}, "at least one scope"),
    ("ok", "generate", {"rate_limit_per_minute": 0}, "rate limit"),
    ("ok", "generate", {"max_queued_grains": -5}, "max queued"),
])
def test_bad_key_requests_are_refused(session_maker, name, scopes, limits, message):
    with session_maker.begin() as s:
        with pytest.raises(ValueError, match=message):
            create_key(s, name, scopes, **limits)
    with session_maker() as s:
        assert list_keys(s) == []


def test_parse_scopes_orders_and_dedups():
    assert parse_scopes(" assemble,generate,ASSEMBLE ") == ["generate", "assemble"]
    assert parse_scopes(["read"]) == ["read"]
