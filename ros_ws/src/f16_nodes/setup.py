"""ament_python / pip package of the F-16 SIL nodes: plant, estimator, controller, scenario."""

from setuptools import find_packages, setup

PACKAGE = "f16_nodes"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={PACKAGE: ["*.xml"]},                  # the Fast DDS loopback profile
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="F-16 SIL maintainers",
    maintainer_email="f16-sil@example.org",
    description="F-16 SIL nodes: plant, AoA estimator, controller and scenario on one frame-synced base",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
    entry_points={"console_scripts": ["plant_node = f16_nodes.plant_node:run",
                                      "estimator_node = f16_nodes.estimator_node:run",
                                      "controller_node = f16_nodes.controller_node:run",
                                      "scenario_node = f16_nodes.scenario_node:run"]},
)
