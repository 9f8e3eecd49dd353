"""ament_python / pip package of the F-16 flight control system core."""

from setuptools import find_packages, setup

PACKAGE = "f16_estimator"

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
    description="F-16 AoA estimation: complementary filter and vane monitor",
    license="Apache-2.0",
    extras_require={"test": ["pytest"]},      # colcon test runs pytest when it is declared here
)
