"""Suite-wide rule (issue 13): with ``F16_REQUIRE_ROS=1`` (set by ``scripts/test.sh``, hence by
CI) a skipped test or test module is a failure, so a missing ROS wheel or tool can never pass CI
by skipping. Expected failures (xfail) stay what they are."""

from __future__ import annotations

import os

import pytest

STRICT = os.environ.get("F16_REQUIRE_ROS") == "1"


def _why(longrepr) -> str:
    return str(longrepr[-1] if isinstance(longrepr, tuple) else longrepr)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    if STRICT and rep.skipped and not hasattr(rep, "wasxfail"):
        rep.outcome = "failed"
        rep.longrepr = f"skipped, but F16_REQUIRE_ROS=1 runs everything: {_why(rep.longrepr)}"


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    rep = outcome.get_result()
    if STRICT and rep.skipped:
        rep.outcome = "failed"
        rep.longrepr = f"module skipped, but F16_REQUIRE_ROS=1 runs everything: {_why(rep.longrepr)}"


PART = os.environ.get("F16_TEST_PART", "")   # "", "ros" or "rest" (scripts/test.sh)


def _starts_ros(item) -> bool:
    """A test that flies a ROS graph: it takes a ``domain_id`` or lives in a ``tests/test_ros_*``
    module (whose module fixtures fly in-process graphs)."""
    return "domain_id" in getattr(item, "fixturenames", ()) or item.path.name.startswith("test_ros_")


def pytest_collection_modifyitems(config, items):
    """``F16_TEST_PART=rest`` keeps the tests that start no ROS graph (``scripts/test.sh`` runs
    them on two pytest-xdist workers, each module whole on one worker, ``--dist loadgroup``, so
    its module fixtures are computed once); ``F16_TEST_PART=ros`` keeps the ROS flights, which
    ``scripts/test.sh`` then runs one at a time with nothing beside them: a five-process flight
    fills both cores, and beside a busy test worker the recorder lagged and the bag of a lockstep
    flight lost 28 of 1 600 frames (measured in a fresh-clone run)."""
    if PART not in ("", "ros", "rest"):
        raise pytest.UsageError(f"F16_TEST_PART must be ros or rest, got {PART!r}")
    keep, drop = [], []
    for item in items:
        item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::")[0]))
        (keep if PART == "" or (PART == "ros") == _starts_ros(item) else drop).append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = keep
