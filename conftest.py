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


def pytest_collection_modifyitems(config, items):
    """Distribution over the pytest-xdist workers (``scripts/test.sh`` runs ``-n 2 --dist
    loadgroup``): every test that starts a ROS graph (it takes a ``domain_id``) runs on one worker,
    one flight at a time (a five-process flight already fills both cores); every other module stays
    on one worker, so its module-scoped fixtures (schedules, flights) are computed once."""
    for item in items:
        group = "ros" if "domain_id" in getattr(item, "fixturenames", ()) else item.nodeid.split("::")[0]
        item.add_marker(pytest.mark.xdist_group(group))
