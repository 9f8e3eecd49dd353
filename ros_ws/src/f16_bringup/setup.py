"""ament_python / pip package of the F-16 SIL bring-up: recorder, launcher, bag tools."""

from glob import glob

from setuptools import find_packages, setup

PACKAGE = "f16_bringup"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/config", ["config/bringup.yaml"]),       # the bring-up description
        (f"share/{PACKAGE}/config/params", glob("config/params/*.yaml")),
        (f"share/{PACKAGE}/launch", ["launch/sil.launch.py"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="F-16 SIL maintainers",
    maintainer_email="f16-sil@example.org",
    description="F-16 SIL bring-up: recorder node (rosbag2 MCAP), multi-process launcher, bag reader, report",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
    entry_points={"console_scripts": ["recorder_node = f16_bringup.recorder_node:run",
                                      "f16-sil = f16_bringup.launcher:main"]},
)
