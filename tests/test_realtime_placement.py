"""Real-time mode's CPU placement (issue 12, item 2): the plan pins the plant and the recorder to
one CPU and the flight computer's nodes to the others (``realtime_cpus``), lockstep pins nothing,
and ``pin_process`` moves every thread of a process, DDS's included, or refuses a bad value by
name. (The timing it buys is measured by ``bench/bench_ros_graph.py``, not asserted.)"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

pytest.importorskip("rclpy")

from f16_bringup.bringup import plan, realtime_cpus  # noqa: E402

NAMES = ("plant", "estimator", "controller", "scenario", "recorder")


def test_the_plant_and_the_recorder_share_one_cpu_the_loop_nodes_the_rest():
    assert realtime_cpus(NAMES, {0, 1}) == {"plant": "0", "recorder": "0", "estimator": "1",
                                            "controller": "1", "scenario": "1"}
    assert realtime_cpus(NAMES, {2, 5, 7})["controller"] == "5,7"
    assert realtime_cpus(NAMES, {3}) == {}                      # one CPU: nothing to separate


def test_only_real_time_flights_are_pinned_unless_asked_not_to(tmp_path):
    rt = plan("sil_default", tmp_path, mode="realtime")
    ls = plan("sil_default", tmp_path, mode="lockstep")
    free = plan("sil_default", tmp_path, mode="realtime", pin=False)        # f16-sil --no-pin
    assert all("cpu_affinity" not in s.overrides for s in (*ls.values(), *free.values()))
    if len(os.sched_getaffinity(0)) >= 2:
        assert {n: s.overrides["cpu_affinity"] for n, s in rt.items()} == realtime_cpus(rt)


PROBE = """
import os, threading, time
from f16_nodes.node_util import NodeStartError, pin_process
ev = threading.Event()
t = threading.Thread(target=ev.wait, daemon=True); t.start()          # a thread that exists before
try:
    pin_process({cpus!r})
except NodeStartError as e:
    print("refused:", e); raise SystemExit(0)
sets = {{tid: sorted(os.sched_getaffinity(int(tid))) for tid in os.listdir("/proc/self/task")}}
print(len(sets), sorted(set(map(tuple, sets.values()))))
"""


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="needs two CPUs")
def test_pinning_moves_every_thread_or_refuses_by_name():
    cpu = max(os.sched_getaffinity(0))
    out = subprocess.run([sys.executable, "-c", PROBE.format(cpus=str(cpu))], capture_output=True,
                         text=True, timeout=60, check=True).stdout.split(maxsplit=1)
    assert int(out[0]) >= 2 and out[1].strip() == f"[({cpu},)]"
    for bad, says in (("x", "must be CPU numbers"), ("999", "CPU(s) [999] not available")):
        got = subprocess.run([sys.executable, "-c", PROBE.format(cpus=bad)], capture_output=True,
                             text=True, timeout=60, check=True).stdout
        assert got.startswith("refused:") and says in got and "cpu_affinity" in got, got
