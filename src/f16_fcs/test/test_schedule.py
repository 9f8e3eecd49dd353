"""The gain-schedule contract: round trip, every malformed case named, interpolation."""

import copy
import math
import re

import numpy as np
import pytest
import yaml
from f16_fcs.schedule import POINT_FIELDS, GainSchedule, ScheduleError, from_dict

from f16_fcs import DEFAULT_SCHEDULE, load_schedule

BP = {"static_pressure_pa": np.array([30000.0, 60000.0]), "mach": np.array([0.3, 0.4, 0.5]),
      "xcg": np.array([0.3]), "weight_factor": np.array([1.0, 1.2])}
GS = (2, 3, 1, 2)


def synthetic() -> GainSchedule:
    """Every field = a known affine function of the scheduling variables, so multilinear
    interpolation must reproduce it exactly."""
    p, m, x, w = np.meshgrid(*BP.values(), indexing="ij")
    base = 1e-5 * p + 2.0 * m + 3.0 * x - 0.5 * w
    fields = {}
    for i, (name, (_, shape)) in enumerate(POINT_FIELDS.items()):
        shp = tuple(8 if s == -1 else s for s in shape)
        fields[name] = base.reshape(GS + (1,) * len(shp)) * (i + 1) + np.arange(
            int(np.prod(shp)) if shp else 1).reshape(shp or ())
    # physically plausible values where the loader checks them (still affine in the variables)
    for name, (scale, offset) in {"alpha_trim_rad": (0.02, 0.0), "elevator_trim_rad": (-0.02, 0.0),
                                  "throttle_trim": (0.1, 0.0), "qbar_pa": (1000.0, 0.0),
                                  "model_omega_rad_s": (1.0, 0.0), "model_zeta": (0.1, 0.3),
                                  "nz_trim_g": (0.01, 0.95)}.items():
        fields[name] = scale * base + offset
    for name, order in (("generator_den", 7), ("shaping_den", 3)):   # (s + 1)^order, scaled
        fields[name] = (1.0 + 0.01 * base)[..., None] * np.poly(-np.ones(order))
    consts = {"speed_term_g_per_mps": -6.6e-4, "delay_s": 0.08, "actuator_bandwidth_rad_s": 20.2,
              "elevator_min_rad": -0.436, "elevator_max_rad": 0.436, "elevator_rate_rad_s": 1.047,
              "stick_force_per_g_n": 22.24}
    return GainSchedule(dict(BP), fields, consts, [{"index": [0, 0, 0, 0], "status": "designed"}],
                        {"package": "test"})


@pytest.fixture()
def doc():
    return yaml.safe_load(yaml.safe_dump(synthetic().to_dict()))


def test_round_trip_is_exact(tmp_path):
    gs = synthetic()
    path = tmp_path / "s.yaml"
    gs.save(path)
    back = load_schedule(path)
    for n in POINT_FIELDS:
        assert np.array_equal(back.fields[n], gs.fields[n]), n
    for n in BP:
        assert np.array_equal(back.breakpoints[n], gs.breakpoints[n])
    assert back.constants == gs.constants and back.points == gs.points


def test_interpolation_is_multilinear_and_exact_on_affine_data():
    gs = synthetic()
    q = (45000.0, 0.37, 0.3, 1.05)
    got = gs.at(*q)
    want = 1e-5 * q[0] + 2.0 * q[1] + 3.0 * q[2] - 0.5 * q[3]
    assert got["k_integral"] == pytest.approx(want * (list(POINT_FIELDS).index("k_integral") + 1), rel=1e-12)
    assert np.allclose(got["k_plant"], want * 1 + np.arange(4), rtol=1e-12)
    # at a node: the node's values
    node = gs.at(60000.0, 0.5, 0.3, 1.2)
    assert np.array_equal(node["generator_num"], gs.fields["generator_num"][1, 2, 0, 1])


def test_corners_are_the_cell_the_interpolation_blends():
    """``corners`` names the nodes of the point's cell (the single-node xcg axis once) with their
    multilinear weights, by hand here (t = 0.5 in static pressure, 0.3 in Mach, 0.25 in weight);
    the blend with those weights is what ``at`` (the compiled interpolation) gives, inside the
    grid and outside it, where the edge cell is held."""
    gs = synthetic()
    q = (45000.0, 0.43, 0.3, 1.05)
    got = dict(gs.corners(*q))
    tp, tm, tw = 0.5, 0.3, 0.25                             # fraction towards the upper node
    want = {(ip, im, 0, iw): (tp if ip else 1 - tp) * (tm if im == 2 else 1 - tm) * (tw if iw else 1 - tw)
            for ip in (0, 1) for im in (1, 2) for iw in (0, 1)}
    assert got.keys() == want.keys()
    assert all(got[k] == pytest.approx(want[k], rel=1e-12) for k in want)
    for x in (q, (20000.0, 0.7, 0.3, 2.0)):
        cs = gs.corners(*x)
        assert sum(w for _, w in cs) == pytest.approx(1.0, rel=1e-12)
        blend = sum(w * gs.fields["qbar_pa"][k] for k, w in cs)
        assert blend == pytest.approx(gs.at(*x)["qbar_pa"], rel=1e-12)
    assert len(gs.corners(20000.0, 0.7, 0.3, 2.0)) == 8          # outside: the edge cell


def test_outside_the_grid_the_edge_is_held_and_reported():
    gs = synthetic()
    assert gs.clamped(20000.0, 0.45, 0.3, 1.1) == ["static_pressure_pa"]
    edge = gs.at(30000.0, 0.45, 0.3, 1.1)["qbar_pa"]
    assert gs.at(20000.0, 0.45, 0.3, 1.1)["qbar_pa"] == pytest.approx(edge)
    with pytest.raises(ValueError, match="finite"):
        gs.at(math.nan, 0.4, 0.3, 1.0)


def _edit(doc, path, value=None, delete=False):
    d = copy.deepcopy(doc)
    cur = d
    for k in path[:-1]:
        cur = cur[k]
    if delete:
        del cur[path[-1]]
    else:
        cur[path[-1]] = value
    return d


@pytest.mark.parametrize(("path", "value", "delete", "message"), [
    (("fields", "k_integral"), None, True, "missing key 'fields.k_integral'"),
    (("fields", "k_plant", "unit"), "deg per (kt, deg, deg/s, deg)", False,
     "unit mismatch in 'fields.k_plant'"),
    (("fields", "k_plant", "shape"), [2, 3, 1, 2, 5], False, "do not fill shape"),
    (("fields", "k_shaping", "shape"), [2, 3, 1, 2, 3, 1], False, "field 'k_shaping' has shape"),
    (("constants", "delay_s", "unit"), "ms", False, "unit mismatch in 'constants.delay_s'"),
    (("constants", "delay_s"), None, True, "missing key 'constants.delay_s'"),
    (("schema_version",), 1, False, "'schema_version' must be 4"),
    (("schema",), "something_else", False,
     "'schema' = 'something_else': Input should be 'f16_gain_schedule'"),
    (("fields", "k_plant", "shape"), 5, False, "'fields.k_plant.shape' = 5: Input should be a valid list"),
    (("fields", "k_plant", "values"), "1, 2", False, "'fields.k_plant.values' = '1, 2'"),
    (("fields", "k_plant_typo"), {"unit": "1", "shape": [1], "values": [0.0]}, False,
     "unknown key 'fields.k_plant_typo'"),
    (("constants", "delay_s", "value"), True, False, "'constants.delay_s.value' = True"),
    (("scheduling", 1, "unit"), "kt", False, "unit mismatch in 'scheduling.mach'"),
    (("scheduling", 1, "breakpoints"), [0.3, 0.5, 0.4], False, "breakpoints of 'mach' must increase"),
    # issue 13: physically implausible values under a correct unit label
    (("scheduling", 0, "breakpoints"), [300.0, 600.0], False,
     "breakpoints of 'static_pressure_pa' [300 .. 600] outside the plausible range [1000, 110000] Pa"),
    (("constants", "delay_s", "value"), -0.08, False,
     "constant 'delay_s' = -0.08 s outside the plausible range [0, 0.5]"),
    (("constants", "elevator_min_rad", "value"), 0.436, False, "constant 'elevator_min_rad' = 0.436 rad"),
])
def test_each_malformed_file_names_its_field(doc, path, value, delete, message):
    with pytest.raises(ScheduleError, match=re.escape(message)):
        from_dict(_edit(doc, path, value, delete))


def test_implausible_values_are_refused_naming_field_value_and_range(doc):
    """Trim values in degrees under a 'rad' label, a trim elevator beyond the actuator limits and
    a generator whose denominator is all zero fly wrong (issue 13: a 0.5 g command gave 5.15 g;
    no response at all); the loader refuses each."""
    d = copy.deepcopy(doc)
    a = d["fields"]["alpha_trim_rad"]
    a["values"] = [math.degrees(v) for v in a["values"]]
    want = r"field 'alpha_trim_rad' = [\d.]+ rad at grid index \[0, 0, 0, 0\] outside \[-0.174533, 0.785398\]"
    with pytest.raises(ScheduleError, match=want):
        from_dict(d)
    d = copy.deepcopy(doc)
    d["fields"]["elevator_trim_rad"]["values"][5] = -0.5
    with pytest.raises(ScheduleError, match=r"'elevator_trim_rad' = -0.5 rad .* outside \[-0.436, 0.436\]"):
        from_dict(d)
    d = copy.deepcopy(doc)
    n = d["fields"]["generator_den"]["shape"][-1]
    d["fields"]["generator_den"]["values"][:n] = [0.0] * n
    with pytest.raises(ScheduleError, match=r"'generator_den' at grid index \[0, 0, 0, 0\] is not a stable"):
        from_dict(d)
    d = copy.deepcopy(doc)
    d["fields"]["shaping_den"]["values"][:4] = [1.0, -1.0, 1.0, 1.0]
    with pytest.raises(ScheduleError, match=r"'shaping_den' .* is not a stable filter"):
        from_dict(d)
    d = copy.deepcopy(doc)
    d["constants"]["elevator_min_rad"]["value"], d["constants"]["elevator_max_rad"]["value"] = 0.436, -0.436
    with pytest.raises(ScheduleError, match="elevator_min_rad"):
        from_dict(d)


def test_nan_is_rejected_with_the_field_name(doc):
    d = copy.deepcopy(doc)
    d["fields"]["k_delay_dev"]["values"][3] = float("nan")
    want = "'fields.k_delay_dev.values[3]' = nan: Input should be a finite"
    with pytest.raises(ScheduleError, match=re.escape(want)):
        from_dict(d)


def test_missing_and_invalid_files(tmp_path):
    with pytest.raises(ScheduleError, match="no such schedule file"):
        load_schedule(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("schema: [unclosed\n")
    with pytest.raises(ScheduleError, match="not valid YAML"):
        load_schedule(bad)


def test_the_shipped_schedule_loads_and_covers_the_envelope():
    gs = load_schedule(DEFAULT_SCHEDULE)
    assert gs.grid_shape == (8, 5, 4, 3)
    assert gs.breakpoints["mach"][-1] == pytest.approx(0.6)
    designed = [p for p in gs.points if p["status"] == "designed"]
    assert len(designed) >= 100
    assert gs.metadata["package"] == "f16_design"


def test_a_reload_is_a_fresh_copy_and_sees_a_rewritten_file(tmp_path):
    """load_schedule parses a file once per process: each call gets its own copy (changing one
    schedule changes no other), and a file rewritten since is parsed again."""
    p = tmp_path / "s.yaml"
    d = yaml.safe_load(DEFAULT_SCHEDULE.read_text())
    p.write_text(yaml.safe_dump(d))
    a, b = load_schedule(p), load_schedule(p)
    assert a is not b and a.fields["k_integral"] is not b.fields["k_integral"]
    a.fields["k_integral"][...] = 0.0
    assert np.all(b.fields["k_integral"] != 0.0)
    d["constants"]["delay_s"]["value"] = 0.09
    p.write_text(yaml.safe_dump(d))
    assert load_schedule(p).constants["delay_s"] == 0.09
