"""Design grid: config validation, trim of every point, every skipped point reported."""

import math

import numpy as np
import pytest
import yaml
from f16_design.grid import DEFAULT_GRID, load_grid, trim_grid


def write(tmp_path, **changes):
    d = yaml.safe_load(DEFAULT_GRID.read_text()) | changes
    p = tmp_path / "grid.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def test_default_grid_loads():
    g = load_grid()
    assert g.altitude_m[0] == pytest.approx(1524.0) and g.altitude_m[-1] == pytest.approx(12192.0)
    assert g.mach[-1] == 0.6 and g.xcg == (0.25, 0.30, 0.35, 0.38) and g.weight_factor == (0.9, 1.05, 1.2)
    assert np.allclose(np.diff(g.altitude_m), 1524.0)           # 5 000 ft steps (issue 11)
    assert len(g.points()) == 8 * 5 * 4 * 3


def test_reduced_grid_trims_or_reports_every_point(tmp_path):
    g = load_grid(write(tmp_path, altitude_m=[3048.0, 12192.0], mach=[0.2, 0.4, 0.6], xcg=[0.30, 0.38],
                        weight_factor=[1.0]))
    ok, skipped = trim_grid(g, progress=False)
    assert len(ok) + len(skipped) == 12
    for t in ok:
        assert t.trim.residual_norm < 1e-8
        assert t.trim.airspeed_mps == pytest.approx(t.point.airspeed_mps)
        assert math.degrees(t.trim.alpha_rad) <= g.trim_alpha_max_deg
    reasons = {(s.point.altitude_m, s.point.mach): s.reason for s in skipped}
    # Mach 0.2 at 10 000 ft needs about 23 deg of alpha: below the grid's low-speed end
    assert "alpha" in reasons[(3048.0, 0.2)] and "limit" in reasons[(3048.0, 0.2)]
    # Mach 0.2 at 40 000 ft is beyond the engine
    assert "throttle at 1.00" in reasons[(12192.0, 0.2)]
    assert any(t.point.altitude_m == 12192.0 and t.point.mach == 0.6 for t in ok)


@pytest.mark.parametrize("change,match", [
    (dict(mach=[0.3, 0.7]), r"'mach\[1\]' = 0.7: Input should be less than or equal to 0.6"),
    (dict(xcg=[0.3, 0.2]), r"'xcg' = \[0.3, 0.2\]: must increase strictly"),
    (dict(altitude_m=[]), "'altitude_m' = \\[\\]: List should have at least 1 item"),
    (dict(schema_version=2), "'schema_version' = 2: Input should be 1"),
    (dict(trim_alpha_max_deg=60.0), "'trim_alpha_max_deg' = 60.0: Input should be less than or equal to 45"),
    (dict(trim_alpha_max_deg="15"), "'trim_alpha_max_deg' = '15': Input should be a valid number"),
    (dict(machh=[0.3]), "unknown key 'machh'")])
def test_bad_config_names_the_field(tmp_path, change, match):
    with pytest.raises(ValueError, match=match):
        load_grid(write(tmp_path, **change))


def test_missing_key(tmp_path):
    d = yaml.safe_load(DEFAULT_GRID.read_text())
    del d["xcg"]
    p = tmp_path / "g.yaml"
    p.write_text(yaml.safe_dump(d))
    with pytest.raises(ValueError, match="missing key 'xcg'"):
        load_grid(p)
