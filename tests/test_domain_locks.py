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


def test_this_pytest_process_holds_the_domain_its_in_process_graphs_use():
    """Each pytest process (each xdist worker) claims its ROS_DOMAIN_ID for the session
    (``conftest.py``): the in-process graphs that take no ``domain_id`` (``test_ros_graph``'s module
    flight) never share a domain with the other worker's or another session's."""
    import os

    did = int(os.environ["ROS_DOMAIN_ID"])
    assert 1 <= did <= 100
    with open(LOCK_DIR / f"{did}.lock", "w") as other:
        with pytest.raises(BlockingIOError):
            fcntl.flock(other, fcntl.LOCK_EX | fcntl.LOCK_NB)
