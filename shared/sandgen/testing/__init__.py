"""Helpers of the test suite and the benchmarks: scratch databases, private servers on loopback,
measured synthetic grains, and the reliability records. Nothing here fakes a result; no product
code path imports it."""
