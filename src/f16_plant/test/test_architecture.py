"""Architecture rules: the core never imports rclpy (the ROS nodes live in ros_ws/src/f16_nodes);
unit factors live only in units.py."""

import re
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "f16_plant"


def sources():
    """The core modules."""
    return sorted(PKG.rglob("*.py"))


def test_core_does_not_import_rclpy():
    bad = [p.name for p in sources() if re.search(r"^\s*(import|from)\s+rclpy", p.read_text(), re.M)]
    assert bad == []


def test_no_bare_unit_factors_outside_units_py():
    pattern = re.compile(r"0\.3048|57\.29|4\.448|14\.59|0\.45359|47\.88|0\.01745")
    bad = [p.name for p in sources() if p.name != "units.py" and pattern.search(p.read_text())]
    assert bad == []


def test_block_modules_do_not_import_plant():
    """Blocks are wired only in plant.py (trim / linearize / cli sit above it)."""
    blocks = ["atmosphere", "aero", "aero_tables", "engine", "actuators", "frames", "eom", "state"]
    for name in blocks:
        text = (PKG / f"{name}.py").read_text()
        assert "f16_plant.plant" not in text and "f16_plant.trim" not in text, name
