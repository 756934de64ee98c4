"""Key format and hashing."""

import pytest

from sandgen.security.tokens import KEY_TAG, MAX_KEY_LENGTH, hash_key, key_prefix, new_key, verify_key


def test_new_key_has_public_prefix_and_verifies():
    made = new_key()
    tag, prefix, secret = made.token.split("_", 2)
    assert tag == KEY_TAG and prefix == made.prefix and len(prefix) == 12
    assert len(secret) >= 43  # 32 random bytes, URL-safe base64
    assert key_prefix(made.token) == made.prefix
    assert verify_key(made.token, made.salt, made.key_hash)
    assert made.token not in made.key_hash and made.key_hash == hash_key(made.token, made.salt)


def test_keys_salts_and_hashes_are_unique():
    keys = [new_key() for _ in range(200)]
    assert len({k.token for k in keys}) == len({k.prefix for k in keys}) == len({k.salt for k in keys}) == 200
    a = keys[0]
    assert hash_key(a.token, keys[1].salt) != a.key_hash  # the salt enters the hash


def test_altered_key_does_not_verify():
    made = new_key()
    last = made.token[-1]
    altered = made.token[:-1] + ("A" if last != "A" else "B")
    assert not verify_key(altered, made.salt, made.key_hash)
    assert not verify_key(made.token + "x", made.salt, made.key_hash)
    assert not verify_key(made.token, new_key().salt, made.key_hash)


@pytest.mark.parametrize("bad", [
    "", "sgk", "sgk__secret", "sgk_abc_secret", "xyz_0123456789ab_secret", "sgk_0123456789ab_",
    "sgk_0123456789AB_secret", "sgk_01234567890g_secret", "Bearer sgk_0123456789ab_secret",
    "sgk_0123456789ab_" + "s" * MAX_KEY_LENGTH, "../../etc/passwd", "sgk_0123456789ab",
])
def test_malformed_keys_have_no_prefix(bad):
    assert key_prefix(bad) is None


def test_non_string_has_no_prefix():
    assert key_prefix(None) is None and key_prefix(b"sgk_0123456789ab_x") is None
