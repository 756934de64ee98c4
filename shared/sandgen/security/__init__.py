"""Access control of the service: API keys (hashed, scoped, revocable), per-key rate limits, queue caps.

- `tokens`: key format and hashing (pure functions, no database).
- `keystore`: create, list, revoke and authenticate keys in the catalog.
- `ratelimit`: a Redis sliding-window limiter (requests per key per minute).
- `quota`: the cap on grains queued per key.
"""
