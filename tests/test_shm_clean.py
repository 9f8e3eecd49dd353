"""Stale Fast DDS shared-memory files are removed, live ones kept (issue 13: 31 stale segment
files after aborted runs; the launcher cleans before each flight)."""

import os
import subprocess
import sys
import time

from f16_bringup.shm_clean import clean_stale_segments, stale_segments


def test_only_old_unused_segments_of_this_user_are_removed(tmp_path):
    old = time.time() - 120.0
    dead = tmp_path / "fastrtps_0123456789abcdef"
    dead_lock = tmp_path / "fastrtps_0123456789abcdef_el"
    young = tmp_path / "fastrtps_port7411"
    held = tmp_path / "fastrtps_fedcba9876543210"
    other = tmp_path / "not_fastdds"
    for f in (dead, dead_lock, young, held, other):
        f.write_bytes(b"x")
    for f in (dead, dead_lock, held, other):
        os.utime(f, (old, old))
    # a live process holding the segment open (as a Fast DDS participant does)
    keeper = subprocess.Popen([sys.executable, "-c", f"f = open({str(held)!r}); import time; time.sleep(60)"])
    try:
        deadline = time.monotonic() + 30
        while not any(os.readlink(f"/proc/{keeper.pid}/fd/{fd}") == str(held)
                      for fd in os.listdir(f"/proc/{keeper.pid}/fd")):
            assert time.monotonic() < deadline
            time.sleep(0.05)
        assert stale_segments(tmp_path) == [dead, dead_lock]
        assert clean_stale_segments(tmp_path) == 2
    finally:
        keeper.kill()
    assert not dead.exists() and not dead_lock.exists()
    assert young.exists() and held.exists() and other.exists()
