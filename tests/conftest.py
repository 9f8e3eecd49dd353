"""Fixtures of the ROS 2 integration tests: every test gets its own domain ID (1..101) and the
loopback-only network settings before any rclpy.init, subprocesses included."""

from __future__ import annotations

import itertools
import os

import pytest

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
try:
    from f16_nodes.node_util import network_safe_env

    network_safe_env()
except ImportError:  # the ROS wheels are not installed: the ROS tests skip themselves
    pass

_BASE = (os.getpid() % 5) * 20  # a different block per pytest process, 20 IDs each
_IDS = itertools.count()


@pytest.fixture
def domain_id() -> int:
    """A fresh domain ID in 1..101 for this test."""
    return 1 + (_BASE + next(_IDS) % 20) % 100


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
