#!/usr/bin/env python3
"""Where example-robot-data's robots are: from $CASADYN_ROBOT_DATA (ctest sets it to CMake's
CASADYN_ROBOT_DATA, cmake/CasadynPeers.cmake), else from the installed example-robot-data
wheel of the running Python (its cmeel prefix, found through the package metadata). No path
is spelled out: the Python version and the venv's place come from the interpreter.

    robot_data_dir()            the robots/ folder (a Path; it may not exist)
    robot_data("ur_description/urdf/ur5_robot.urdf")   a file in it

As a script (for the shell scripts): `python tests/oracles/robot_data.py [REL]` prints the folder
or the file.
"""
from __future__ import annotations

import functools
import os
import sys
from importlib import metadata
from pathlib import Path

_IN_WHEEL = "cmeel.prefix/share/example-robot-data/robots"


@functools.lru_cache(maxsize=None)
def robot_data_dir() -> Path:
    env = os.environ.get("CASADYN_ROBOT_DATA")
    if env:
        return Path(env)
    try:
        return Path(str(metadata.distribution("example-robot-data").locate_file(_IN_WHEEL)))
    except metadata.PackageNotFoundError:
        # not installed (./setup.sh installs it): a path that does not exist, so that the
        # tests that need it say so
        return Path(sys.prefix) / _IN_WHEEL


def robot_data(rel: str) -> Path:
    return robot_data_dir() / rel


if __name__ == "__main__":
    if len(sys.argv) > 2:
        sys.exit("usage: robot_data.py [RELATIVE_PATH]")
    print(robot_data(sys.argv[1]) if len(sys.argv) == 2 else robot_data_dir())
