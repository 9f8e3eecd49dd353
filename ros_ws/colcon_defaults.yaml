# colcon defaults for a full ROS 2 install: build the packages in ../src and ./src from ros_ws/.
build:
  base-paths: ["../src", "src"]
  symlink-install: true
