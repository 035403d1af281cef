"""Test-session settings: the on-disk compile cache goes to a temporary directory, never to the
user's own cache, and is off unless a test turns it on: a test that runs ``sra_aug.cli.main`` in
this process (which switches the cache on for one-shot commands) must not make later tests
read compilations that earlier ones left (tests that count compilations would see none)."""

import os
import tempfile

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_compile_cache():
    names = ("SRA_CACHE_DIR", "SRA_CACHE")
    old = {k: os.environ.get(k) for k in names}
    with tempfile.TemporaryDirectory(prefix="sra-test-cache-") as d:
        os.environ["SRA_CACHE_DIR"], os.environ["SRA_CACHE"] = d, "off"
        yield
    for k, v in old.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v
