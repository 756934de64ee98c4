"""API key format and hashing.

A key reads `sgk_<prefix>_<secret>`: `prefix` is 12 hex characters, public, stored in clear and used
to find the key's row; `secret` is 32 random bytes, URL-safe base64 (43 characters): 256 bits of
entropy (SECRET_BITS), the public prefix adding none, so a guess is right with chance 2^-256. The catalog
keeps a per-key random salt and HMAC-SHA256(salt, whole key): a stolen catalog gives no usable key,
and the check compares digests in constant time.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
from dataclasses import dataclass

KEY_TAG = "sgk"
PREFIX_HEX = 12
SECRET_BYTES = 32
#: Entropy of a key's secret (the part a guesser must find), bits.
SECRET_BITS = 8 * SECRET_BYTES
SALT_BYTES = 16
#: Longest string accepted as a key before any parsing (a key is 4 + 12 + 1 + 43 = 60 characters).
MAX_KEY_LENGTH = 128


@dataclass(frozen=True)
class NewKey:
    """A freshly made key: `token` is shown once; the rest is what the catalog stores."""

    token: str
    prefix: str
    salt: str
    key_hash: str


def hash_key(token: str, salt: str) -> str:
    """HMAC-SHA256 of a key under its salt.

    Parameters
    ----------
    token : the whole key string; salt : hex string (32 characters).

    Returns
    -------
    64 hex characters.
    """
    return hmac.new(bytes.fromhex(salt), token.encode("utf-8"), hashlib.sha256).hexdigest()


def new_key() -> NewKey:
    """Make a random key with its prefix, salt and hash."""
    prefix = secrets.token_hex(PREFIX_HEX // 2)
    token = f"{KEY_TAG}_{prefix}_{secrets.token_urlsafe(SECRET_BYTES)}"
    salt = secrets.token_hex(SALT_BYTES)
    return NewKey(token=token, prefix=prefix, salt=salt, key_hash=hash_key(token, salt))


def key_prefix(token: str) -> str | None:
    """The public prefix of a well-formed key, or None when the string is not a key."""
    if not isinstance(token, str) or len(token) > MAX_KEY_LENGTH:
        return None
    parts = token.split("_", 2)
    if len(parts) != 3 or parts[0] != KEY_TAG or len(parts[1]) != PREFIX_HEX or not parts[2]:
        return None
    if any(c not in "0123456789abcdef" for c in parts[1]):
        return None
    return parts[1]


def verify_key(token: str, salt: str, key_hash: str) -> bool:
    """True when `token` hashes to `key_hash` under `salt` (constant-time comparison)."""
    return hmac.compare_digest(hash_key(token, salt), key_hash)


#: Salt and hash checked when no row matches a prefix, so that unknown and wrong keys cost the same.
DUMMY_SALT = "00" * SALT_BYTES
DUMMY_HASH = "0" * 64
