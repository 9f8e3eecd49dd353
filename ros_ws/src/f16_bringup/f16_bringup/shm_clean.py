"""Stale Fast DDS shared-memory files: ``/dev/shm/fastrtps_*`` segments and their lock files that
a killed process left behind (issue 13 measured 31 after aborted runs). Under
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` (the project's network rule) rmw_fastrtps (Jazzy)
sets up its own transports, shared memory included, whatever the XML profile says; so the
launcher removes the stale files before each flight instead. A file is stale when it is this
user's, older than ``min_age_s`` and no live process maps it or holds it open (what Fast DDS's
own ``fastdds shm clean`` decides from its locks)."""

from __future__ import annotations

import os
import time
from pathlib import Path

SHM_DIR = Path("/dev/shm")
PREFIX = "fastrtps_"


def _in_use(shm_dir: Path) -> set[str]:
    """Names of the segment files some live process maps or has open."""
    used: set[str] = set()
    mark = str(shm_dir / PREFIX)
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            for line in (proc / "maps").read_text().splitlines():
                if mark in line:
                    used.add(Path(line.split()[-1]).name)
            for fd in (proc / "fd").iterdir():
                target = os.readlink(fd)
                if target.startswith(mark):
                    used.add(Path(target).name)
        except OSError:             # gone meanwhile, or another user's process
            continue
    return used


def stale_segments(shm_dir: Path = SHM_DIR, *, min_age_s: float = 30.0) -> list[Path]:
    if not shm_dir.is_dir():
        return []
    used, now, uid = _in_use(shm_dir), time.time(), os.getuid()
    out = []
    for p in shm_dir.glob(PREFIX + "*"):
        try:
            st = p.stat()
        except OSError:
            continue
        base = p.name.removesuffix("_el").removesuffix("_sl")
        if st.st_uid == uid and now - st.st_mtime > min_age_s and p.name not in used and base not in used:
            out.append(p)
    return sorted(out)


def clean_stale_segments(shm_dir: Path = SHM_DIR, *, min_age_s: float = 30.0) -> int:
    """Remove the stale files; returns how many."""
    n = 0
    for p in stale_segments(shm_dir, min_age_s=min_age_s):
        try:
            p.unlink()
            n += 1
        except OSError:
            pass
    return n
