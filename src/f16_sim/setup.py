"""ament_python / pip package of the F-16 flight control system core."""

from setuptools import find_packages, setup

PACKAGE = "f16_sim"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={PACKAGE: ["scenarios/*.yaml", "campaigns/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="F-16 SIL maintainers",
    maintainer_email="f16-sil@example.org",
    description="F-16 SIL offline closed-loop scenario runner",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
    entry_points={"console_scripts": ["f16-scenario = f16_sim.cli.scenario_cli:main",
                                      "f16-aoa-eval = f16_sim.cli.aoa_eval_cli:main",
                                      "f16-sweep = f16_sim.cli.sweep_cli:main",
                                      "f16-campaign = f16_sim.cli.campaign_cli:main"]},
)
