# colcon defaults for a full ROS 2 install: build and test the packages in ../src and ./src from
# ros_ws/ (`colcon build`, `colcon test`, `colcon test-result --verbose`).
build:
  base-paths: ["../src", "src"]
  symlink-install: true
test:
  base-paths: ["../src", "src"]
  event-handlers: ["console_direct+"]
