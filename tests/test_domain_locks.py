"""The ROS test fixtures claim their domain ID machine-wide (``conftest.domain_id``): while a test
runs, another session cannot take its ID, so two test sessions never fly in one domain."""

import fcntl
import tempfile
from pathlib import Path

import pytest

LOCK_DIR = Path(tempfile.gettempdir()) / "f16_sil_domains"      # tests/conftest.py's


def test_a_test_holds_its_domain_id(domain_id):
    assert 1 <= domain_id <= 101
    with open(LOCK_DIR / f"{domain_id}.lock", "w") as other:       # what another session would try
        with pytest.raises(BlockingIOError):
            fcntl.flock(other, fcntl.LOCK_EX | fcntl.LOCK_NB)
