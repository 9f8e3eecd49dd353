"""Rewrite the build host's Python paths that the ROS 2 wheels' exported CMake files name
(``share/*/cmake/*.cmake``: the manylinux image's ``/opt/python/cp311-cp311`` include and numpy
directories) to this venv's, so that ``find_package`` of the rosidl generators works
(``../shared/docs/ros2-pip-recipe.md`` section 6). Idempotent; prints how many files changed."""

from __future__ import annotations

import glob
import os
import re
import sys
import sysconfig

import numpy


def main() -> int:
    include = sysconfig.get_paths()["include"]
    pattern = re.compile(r"/opt/python/cp3\d+-cp3\d+/(?:lib/python3\.\d+/site-packages/numpy/_core/include"
                         r"|include/python3\.\d+)")

    def repl(m: re.Match) -> str:
        return numpy.get_include() if "numpy" in m.group(0) else include

    changed = 0
    for f in glob.glob(os.path.join(sys.prefix, "share", "*", "cmake", "*.cmake")):
        with open(f) as fh:
            s = fh.read()
        t = pattern.sub(repl, s)
        if t != s:
            with open(f, "w") as fh:
                fh.write(t)
            changed += 1
    print(f"fix_ros_cmake_paths: {changed} CMake file(s) rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
