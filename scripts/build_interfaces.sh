#!/usr/bin/env bash
# Build ros_ws/src/f16_interfaces (the graph's .msg types) with ament_cmake + rosidl from the ROS 2
# wheels and install it into the venv (.venv/lib, .venv/lib/python3.11/site-packages,
# .venv/share), where rclpy and the ament index find it. Needs cmake >= 3.16 and a C/C++ compiler
# (the only system prerequisites). Called by bootstrap.sh when the .msg files change.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
for tool in cmake cc c++; do
  command -v "$tool" >/dev/null 2>&1 || {
    echo "bootstrap: '$tool' not found: building the f16_interfaces messages needs cmake and a C/C++ compiler (e.g. apt-get install cmake g++)" >&2
    exit 2; }
done
venv="$root/.venv"
.venv/bin/python scripts/fix_ros_cmake_paths.py >/dev/null
build="$venv/build/f16_interfaces"
rm -rf "$build"
export AMENT_PREFIX_PATH="$venv" CMAKE_PREFIX_PATH="$venv" PATH="$venv/bin:$PATH"
log="$build.log"
mkdir -p "$build"
if ! { cmake -S ros_ws/src/f16_interfaces -B "$build" -DCMAKE_INSTALL_PREFIX="$venv" -DBUILD_TESTING=OFF \
         -DPython3_EXECUTABLE="$venv/bin/python" -DCMAKE_BUILD_TYPE=Release \
       && cmake --build "$build" -j 2 && cmake --install "$build"; } >"$log" 2>&1; then
  tail -20 "$log" >&2
  echo "bootstrap: building f16_interfaces failed (full log: $log)" >&2
  exit 1
fi
