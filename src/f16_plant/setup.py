"""ament_python / pip package of the F-16 plant core."""

from glob import glob

from setuptools import find_packages, setup

PACKAGE = "f16_plant"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={PACKAGE: ["data/*.yaml", "data/f16_hifi_aero/*"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/data", glob(f"{PACKAGE}/data/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="F-16 SIL maintainers",
    maintainer_email="f16-sil@example.org",
    description="Nonlinear 6-DOF F-16 plant core: aero, engine, atmosphere, trim, linearisation",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
    entry_points={
        "console_scripts": [
            "f16-trim = f16_plant.cli.trim_cli:main",
            "f16-linearize = f16_plant.cli.linearize_cli:main",
            "f16-open-loop = f16_plant.cli.open_loop:main",
        ],
    },
)
