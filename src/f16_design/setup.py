"""ament_python / pip package of the offline F-16 longitudinal design."""

from setuptools import find_packages, setup

PACKAGE = "f16_design"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={PACKAGE: ["config/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="F-16 SIL maintainers",
    maintainer_email="f16-sil@example.org",
    description="Offline F-16 longitudinal design: EMF synthesis model, LQRy, margins, schedule",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
    entry_points={"console_scripts": ["f16-design = f16_design.cli.design_cli:main",
                                    "f16-clear = f16_design.cli.clear_cli:main"]},
)
