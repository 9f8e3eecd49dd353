"""Guard for numba's on-disk cache of the compiled kernels (plant, sensors, law blocks, estimator,
closed loop).

Numba checks a cached function against its own source file only, not against the compiled
functions it calls from other files (numba documentation, "Cache invalidation"): after a change
in ``aero.py`` the cached ``plant.evaluate`` keeps the old aerodynamics, and after a change in
``f16_sim/compiled_estimator.py`` the cached closed loop keeps the old estimator. Measured here
(issue 14): a loop compiled while a test had broken the estimator's bias gain kept flying the
doubled gain after the file was restored, 0.4 deg of AoA-estimate error in a campaign row.
``check`` hashes the sources of every package with compiled code and deletes their numba cache
files when the hash changed since the last check, so a stale kernel is never loaded.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
from pathlib import Path

PACKAGES = ("f16_plant", "f16_fcs", "f16_estimator", "f16_sim")
STAMP = "f16_jit_sources.sha256"


def package_roots() -> list[Path]:
    """The source directories of the installed ``PACKAGES`` (missing ones skipped)."""
    roots = []
    for name in PACKAGES:
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.origin:
            roots.append(Path(spec.origin).parent)
    return roots


def sources_digest(roots: list[Path]) -> str:
    h = hashlib.sha256()
    for root in roots:
        for f in sorted(root.rglob("*.py")):
            h.update(f.relative_to(root.parent).as_posix().encode())
            h.update(f.read_bytes())
    return h.hexdigest()


def check(roots: list[Path] | None = None) -> bool:
    """Delete the numba cache files (``*.nbi``, ``*.nbc`` in ``__pycache__``) under ``roots`` when
    their sources changed since the last check; True when it deleted. A read-only install is left
    alone (numba then caches elsewhere or not at all)."""
    roots = package_roots() if roots is None else roots
    if not roots:
        return False
    stamp = roots[0] / "__pycache__" / STAMP
    digest = sources_digest(roots)
    try:
        if stamp.read_text() == digest:
            return False
    except OSError:
        pass
    try:
        for root in roots:
            for f in [*root.rglob("__pycache__/*.nbi"), *root.rglob("__pycache__/*.nbc")]:
                f.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        tmp = stamp.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(digest)
        tmp.replace(stamp)
    except OSError:
        return False
    return True
