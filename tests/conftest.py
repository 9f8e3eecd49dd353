"""Fixtures of the ROS 2 integration tests: every test gets its own domain ID (1..101) and the
loopback-only network settings before any rclpy.init, subprocesses included. Each pytest process
(each pytest-xdist worker) also claims one domain ID for itself as its ``ROS_DOMAIN_ID``: the
in-process graphs, which take no ``domain_id``, never share a domain with the other worker's."""

from __future__ import annotations

import fcntl
import itertools
import os
import tempfile
from pathlib import Path

import pytest

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
try:
    from f16_nodes.node_util import network_safe_env

    network_safe_env()
except ImportError:  # the ROS wheels are not installed: the ROS tests skip themselves
    pass

_BASE = (os.getpid() % 5) * 20  # where this pytest process starts looking
_IDS = itertools.count()
LOCK_DIR = Path(tempfile.gettempdir()) / "f16_sil_domains"


def _claim() -> tuple[int, object]:
    """The next free domain ID in 1..100 and its open, exclusively locked file."""
    LOCK_DIR.mkdir(exist_ok=True)
    start = next(_IDS)
    for k in range(100):
        did = 1 + (_BASE + start + k) % 100
        f = open(LOCK_DIR / f"{did}.lock", "w")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        return did, f
    raise RuntimeError(f"every ROS domain ID 1..100 is held by another test ({LOCK_DIR})")


_SESSION_ID, _SESSION_LOCK = _claim()      # held until this process exits
os.environ["ROS_DOMAIN_ID"] = str(_SESSION_ID)


@pytest.fixture
def domain_id():
    """A domain ID in 1..101 that no other test holds on this machine: each ID is claimed with an
    exclusive lock on ``LOCK_DIR/<id>.lock`` for the test's duration, so two test sessions at once
    (a shared machine, CI beside a developer's run) never fly in one domain."""
    did, f = _claim()
    try:
        yield did
    finally:
        fcntl.flock(f, fcntl.LOCK_UN)
        f.close()


@pytest.fixture
def ros_env(domain_id) -> dict:
    """The environment for ROS subprocesses of this test."""
    from f16_nodes.node_util import network_safe_env

    return network_safe_env(
        dict(
            os.environ,
            ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
            ROS_DOMAIN_ID=str(domain_id),
            PYTHONUNBUFFERED="1",
        )
    )
