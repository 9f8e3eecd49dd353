"""A plain (non-symlink, non-editable) install of ``f16_bringup``, as ``colcon build`` makes it,
finds its bring-up description, parameter files and launch file in its share directory through
the ament index (issue 12: it used to look for them at ``Path(__file__).parents[3]``)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "ros_ws" / "src" / "f16_bringup"


@pytest.mark.slow
def test_an_installed_package_finds_its_share_files(tmp_path):
    pytest.importorskip("ament_index_python")
    src, prefix = tmp_path / "src", tmp_path / "install"
    shutil.copytree(PKG, src, ignore=shutil.ignore_patterns("*.egg-info", "build", "__pycache__"))
    subprocess.run([sys.executable, "setup.py", "-q", "install", "--prefix", str(prefix),
                    "--single-version-externally-managed", "--record", str(tmp_path / "files.txt")],
                   cwd=src, check=True, capture_output=True)
    share = prefix / "share" / "f16_bringup"
    nodes = ("plant", "estimator", "controller", "scenario", "recorder")
    files = ("config/bringup.yaml", "launch/sil.launch.py", "package.xml",
             *(f"config/params/{n}.yaml" for n in nodes))
    for f in files:
        assert (share / f).is_file(), f
    site = next(prefix.glob("lib/python3*/site-packages"))
    code = ("import f16_bringup, f16_bringup.bringup as b; print(f16_bringup.__file__); "
            "print(b.default_bringup()); "
            "print(sorted({str(s.params.parent) for s in b.plan('sil_default').values()}))")
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(site), "AMENT_PREFIX_PATH": str(prefix),
           "HOME": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    module, desc, params = out.stdout.splitlines()
    assert module.startswith(str(site))                          # the installed copy, not the source tree
    assert desc == str(share / "config" / "bringup.yaml")
    assert params == str([str(share / "config" / "params")])
