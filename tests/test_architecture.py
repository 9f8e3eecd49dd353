"""Repository-wide architecture rules (architecture.md): pure cores, one-way dependencies, units
only in f16_plant.units."""

import re
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
CORES = ("f16_plant", "f16_design", "f16_fcs", "f16_estimator", "f16_sim")


def sources(pkg):
    return sorted((SRC / pkg / pkg).rglob("*.py"))


def imports(path):
    return set(re.findall(r"^\s*(?:import|from)\s+([a-zA-Z_][\w]*)", path.read_text(), re.M))


def test_cores_never_import_rclpy():
    bad = [str(p) for pkg in CORES for p in sources(pkg) if "rclpy" in imports(p)]
    assert bad == []


def test_dependencies_point_one_way():
    """f16_design -> f16_fcs (the law and the schedule contract) and f16_plant; f16_fcs ->
    f16_plant only for the sensor-sample contract; f16_estimator -> f16_plant (aero database,
    sensor sample); f16_sim -> the flight cores; f16_plant -> nothing of ours."""
    allowed = {"f16_plant": {"f16_plant"}, "f16_fcs": {"f16_fcs", "f16_plant"},
               "f16_design": {"f16_design", "f16_fcs", "f16_plant"},
               "f16_estimator": {"f16_estimator", "f16_plant"},
               "f16_sim": {"f16_sim", "f16_plant", "f16_fcs", "f16_estimator"}}
    for pkg in CORES:
        for p in sources(pkg):
            ours = {m for m in imports(p) if m.startswith("f16_")}
            assert ours <= allowed[pkg], (p, ours - allowed[pkg])


def test_no_bare_unit_factors_outside_units_py():
    pattern = re.compile(r"0\.3048|0\.5144|57\.29|4\.448|14\.59|0\.45359|47\.88|0\.01745")
    bad = [str(p) for pkg in CORES for p in sources(pkg)
           if p.name != "units.py" and pattern.search(p.read_text())]
    assert bad == []
