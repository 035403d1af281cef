"""Test-session settings: the on-disk compile cache of ``sra`` subprocesses goes to a temporary
directory, never to the user's own cache."""

import os
import tempfile

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_compile_cache():
    with tempfile.TemporaryDirectory(prefix="sra-test-cache-") as d:
        old = os.environ.get("SRA_CACHE_DIR")
        os.environ["SRA_CACHE_DIR"] = d
        yield
        if old is None:
            os.environ.pop("SRA_CACHE_DIR", None)
        else:
            os.environ["SRA_CACHE_DIR"] = old
