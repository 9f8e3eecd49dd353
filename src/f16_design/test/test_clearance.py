"""Clearance of the flown schedule (issue 11): the requirement set, its band relief, the
interpolated law at the nodes, a seeded reduced sample of ``f16-clear`` and its CLI errors."""

import dataclasses
import math

import pytest
from f16_design.analysis import LoopMargins
from f16_design.clearance import analyse_flown, run_clearance
from f16_design.cli.clear_cli import main as clear_main
from f16_design.config import load_design_config
from f16_design.grid import GridPoint
from f16_design.requirements import requirement_checks

from f16_fcs import DEFAULT_SCHEDULE, load_schedule
from f16_plant import nominal


@pytest.fixture(scope="module")
def cfg():
    return load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


@pytest.fixture(scope="module")
def node(gs, cfg):
    """A designed node of the shipped schedule that met every requirement in the design."""
    rec = next(p for p in gs.points if p["status"] == "designed" and p["passed"] and p["xcg"] == 0.30
               and p["altitude_m"] == 6096.0)
    pt = GridPoint(rec["altitude_m"], rec["mach"], rec["xcg"], rec["weight_factor"])
    return rec, analyse_flown(gs, cfg, pt)


def test_the_interpolated_law_at_a_node_is_the_node_design(node):
    """At a node the schedule's law is the node's: the margins the clearance computes equal the
    design's record (rounded to 1e-6 in the file) and every requirement is met there."""
    rec, fp = node
    for loop, m in rec["achieved"]["margins"].items():
        got = fp.analysis.margins[loop]
        for key in ("gain_increase_db", "gain_reduction_db", "phase_margin_deg"):
            want = m[key]
            if isinstance(want, str):
                assert math.isinf(getattr(got, key)), (loop, key)
            else:
                assert getattr(got, key) == pytest.approx(want, abs=2e-6), (loop, key)
    failed = [str(r.check) for r in fp.requirements if not r.check.passed and r.group != "command_path"]
    assert failed == []


def test_band_relief_applies_by_crossing_frequency(node, cfg):
    """MIL-F-9490D Table III: a 5 dB / 35 deg crossing passes below 0.06 Hz (4.5 dB / 30 deg) and
    fails at or above it (6 dB / 45 deg); each crossing is judged in its own band."""
    _, fp = node
    for freq, ok in ((0.1, True), (0.5, False)):
        m = LoopMargins(math.inf, math.nan, 5.0, freq, 35.0, freq,
                        crossings=(("gain_reduction", 5.0, freq), ("phase", 35.0, freq)))
        an = dataclasses.replace(fp.analysis, margins={"actuator": m})
        reqs = [r for r in requirement_checks(an, cfg.requirements)
                if r.group in ("gain_margin", "phase_margin")]
        assert len(reqs) == 2 and all(r.check.passed == ok for r in reqs), [str(r.check) for r in reqs]


@pytest.mark.parametrize("pt", [GridPoint(1607.4, 0.2434, 0.293, 1.0234),
                                GridPoint(7620.0, 0.34, 0.264, 0.949)])
def test_back_side_points_meet_every_requirement_with_the_flown_law(gs, cfg, pt):
    """The worst feedback-loop points of the washout law (trim alpha 13.3 and 14.4 deg, the back
    side of the drag curve: +0.0015 and +0.0001 1/s there) meet every requirement with the
    interpolated law: speed mode left of -0.005 1/s, command path too, margins by band."""
    fp = analyse_flown(gs, cfg, pt)
    assert fp.analysis.feedback_eigenvalues.real.max() <= cfg.requirements.stability_real_max_1_s
    assert fp.passed, [str(r.check) for r in fp.requirements if not r.check.passed]


def test_the_issue_interior_point_is_stable(gs, cfg):
    """5 200 m, M 0.33, xcg 0.30, W 1.0 (trim alpha 11.2 deg; +0.0007 1/s in the issue, +0.0119
    with the washout law): feedback loop and command path left of -0.005 1/s. (Its phase margin,
    36 deg at 0.72 rad/s, still misses 45: issue 11.)"""
    fp = analyse_flown(gs, cfg, GridPoint(5200.0, 0.33, 0.30, 1.0))
    assert all(r.check.passed for r in fp.requirements if r.group in ("stability", "command_path"))


def test_reduced_seeded_sample_is_reproducible_and_meets_the_command_model_requirements(gs, cfg):
    """12 seeded points: the same sample in 1 and 2 processes, and at every point the commanded
    response (the command model) is Level 1 and every slow oscillatory mode has zeta >= 0.04."""
    st = dataclasses.replace(cfg.clearance, points=12)
    a = run_clearance(DEFAULT_SCHEDULE, cfg, st, jobs=1, progress=False)
    b = run_clearance(DEFAULT_SCHEDULE, cfg, st, jobs=2, progress=False)
    assert [p.point for p in a.points] == [p.point for p in b.points] and len(a.inside) == 12
    for p, q in zip(a.inside, b.inside):
        values = [r.check.value for r in q.requirements]
        assert [r.check.value for r in p.requirements] == pytest.approx(values)
        for g in ("zeta_cmd", "cap_cmd", "slow_zeta"):
            assert all(r.check.passed for r in p.requirements if r.group == g), (p.point, g)


def test_reduced_seeded_sample_meets_every_requirement(gs, cfg):
    """Issue 11's CI clearance: the first 12 points of the seeded sample, with the shipped
    schedule's interpolated gains, meet every requirement. (The full 300-point sample does not:
    279 of 300, docs/clearance/clearance.md; before the alpha-break partners point 9, 7 416 m,
    M 0.373, trim alpha 11.0 deg, missed PM by 2 deg and the disk GM by 1.1 dB.)"""
    st = dataclasses.replace(cfg.clearance, points=12)
    run = run_clearance(DEFAULT_SCHEDULE, cfg, st, jobs=1, progress=False)
    assert all(p.passed for p in run.inside), [str(r.check) for p in run.inside for r in p.requirements
                                               if not r.check.passed]


def test_cli_refuses_bad_input_by_name(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        clear_main(["--points", "0"])
    assert e.value.code == 2
    assert "--points must be in 1..100000, got 0" in capsys.readouterr().err
    rc = clear_main(["--schedule", str(tmp_path / "none.yaml"), "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and "none.yaml" in err and len(err.strip().splitlines()) == 1


def test_a_failing_requirement_is_reported_with_its_shortfall_and_location(cfg, tmp_path):
    """With a 70 deg phase-margin requirement (above what any point reaches) every point fails
    it: the check's shortfall is limit - value, and the report's failing-point table names the
    requirement, its value, the shortfall in degrees and where it occurs."""
    from f16_design.clearance_report import write_clearance_report

    req = dataclasses.replace(cfg.requirements, phase_margin_deg=70.0)
    strict = dataclasses.replace(cfg, requirements=req)
    st = dataclasses.replace(cfg.clearance, points=3)
    run = run_clearance(DEFAULT_SCHEDULE, strict, st, jobs=1, progress=False)
    text = write_clearance_report(run, tmp_path).read_text()
    assert len(run.inside) == 3
    for p in run.inside:
        pm = [r for r in p.requirements if r.group == "phase_margin" and not r.check.passed
              and r.check.limit == 70.0]
        assert pm, p.point
        c = pm[0].check
        assert c.shortfall == pytest.approx(70.0 - c.value, abs=1e-12) and c.shortfall > 0
        assert f"FAIL by {c.shortfall:.3g} deg" in str(c)
        row = next(line for line in text.splitlines() if line.startswith(f"| {p.index} |"))
        assert f"{c.value:.3g} deg (>= 70, short by {c.shortfall:.3g} deg) at {pm[0].where}" in row
        assert f"h {p.point.altitude_m:.0f} m, M {p.point.mach:.3f}" in row
    assert "**0 of 3 points meet every requirement.**" in text


def test_the_report_names_the_region_of_the_shortfalls():
    """The region table counts points and failures per bin (trim alpha, qbar, the trim-alpha
    spread of the cell's nodes) and names the requirements failed there; the sentence gives the
    box the failing points span. Synthetic points: two fail the phase margin at 11 deg / 3 kPa
    in a cell spanning 10 deg of trim alpha, one fails the CAP at 13 deg, two pass at 3 deg."""
    from f16_design.clearance import ClearancePoint
    from f16_design.clearance_report import region_lines
    from f16_design.requirements import Check, Requirement

    def pt(i, alpha, qbar_kpa, spread, fail=None):
        ok = Requirement("gain_margin", "actuator", Check("gain margin", 9.0, 6.0, ">=", "dB"))
        bad = {"pm": Requirement("phase_margin", "alpha_rad", Check("phase margin", 40.0, 45.0, ">=", "deg")),
               "cap": Requirement("cap", "pair", Check("CAP", 0.2, 0.28, ">=", "1/(g s^2)"))}
        reqs = (ok,) + ((bad[fail],) if fail else ())
        return ClearancePoint(i, GridPoint(5000.0, 0.3, 0.3, 1.0), "", alpha, 1000.0 * qbar_kpa, reqs,
                              corner_alpha_spread_deg=spread)

    ins = [pt(0, 11.0, 3.0, 10.0, "pm"), pt(1, 11.5, 3.5, 10.5, "pm"), pt(2, 13.0, 2.5, 4.0, "cap"),
           pt(3, 3.0, 12.0, 4.0), pt(4, 3.5, 11.0, 3.0)]
    text = "\n".join(region_lines(ins))
    assert "The 3 failing points lie at 1-g trim alpha 11.0-13.0 deg and qbar 2.5-3.5 kPa." in text
    assert "| 1-g trim alpha | 0-5 deg | 2 | 0 | 0% | - |" in text
    assert "| 1-g trim alpha | 10-12 deg | 2 | 2 | 100% | phase_margin (2) |" in text
    assert "| 1-g trim alpha | >= 12 deg | 1 | 1 | 100% | cap (1) |" in text
    assert "| dynamic pressure | 0-5 kPa | 3 | 3 | 100% | phase_margin (2), cap (1) |" in text
    assert "| trim-alpha spread of the nodes it flies between | 9-12 deg | 2 | 2 | 100% |" in text
    assert "| trim-alpha spread of the nodes it flies between | 0-6 deg | 3 | 1 | 33% | cap (1) |" in text
    assert region_lines(ins[3:]) == []


def test_the_corner_spread_is_the_trim_alpha_range_of_the_cell(gs):
    """At 9 505 m, M 0.456, xcg 0.297, W 0.941 (a failing point of the 300) the law blends the
    16 nodes of its cell; the spread is the range of their 1-g trim alpha, here from the
    7.5 deg of 9 144 m / M 0.5 / xcg 0.30 / W 0.9 to the 18.7 deg of 10 668 m / M 0.4 / xcg 0.25 /
    W 1.05 (the nodes' trims, f16-design)."""
    import numpy as np
    from f16_design.clearance import corner_alpha_spread_deg
    from f16_plant.atmosphere import isa1976

    p_s = float(isa1976(9505.0)[1])
    cs = gs.corners(p_s, 0.456, 0.297, 0.941)
    assert len(cs) == 16
    a = np.degrees([gs.fields["alpha_trim_rad"][k] for k, _ in cs])
    assert a.min() == pytest.approx(7.5, abs=0.1) and a.max() == pytest.approx(18.7, abs=0.1)
    assert corner_alpha_spread_deg(gs, p_s, 0.456, 0.297, 0.941) == pytest.approx(a.max() - a.min(), abs=1e-9)


def test_the_height_mode_comes_from_the_altitude_state_and_the_trims_altitude_path(gs, cfg):
    """At 9 037 m, M 0.487, xcg 0.30, W 1.0 the loop without the altitude state (the requirement
    table's model) has its slowest root at -0.0168 1/s. With the altitude state the height mode
    appears at -0.0039 1/s, and the law's elevator altitude path (trims at the measured static
    pressure, -1.5e-5 rad of elevator per metre) moves it to -0.0033 1/s. Expected values from an
    independent build (the linearisation's altitude column folded in by hand, d/dp at fixed
    Mach: -0.00388 and -0.00321 1/s); the tolerance covers the Mach term this one adds. The Nz
    reference path (the scheduled trim reading, -2.1e-6 g/m; the true trims' -3.3e-6 g/m, the
    schedule's multilinear slope between its nodes is what flies) moves it to -0.00286 1/s
    (measured 2026-12-18)."""
    from unittest import mock

    import f16_design.clearance as clearance
    from f16_design.design import plant_at
    from f16_plant.trim import trim

    from f16_plant import nominal

    pt = GridPoint(9037.0, 0.487, 0.30, 1.0)
    tr, plant, plant_an = plant_at(pt)
    fp = analyse_flown(gs, cfg, pt, (tr, plant, plant_an))
    assert max(fp.analysis.feedback_eigenvalues.real) == pytest.approx(-0.0168, abs=5e-4)
    e_h = clearance.altitude_path_rad_per_m(gs, pt, float(fp.law.k_plant[1]))
    assert e_h == pytest.approx(-1.5e-5, rel=0.1)
    n_h = clearance.nz_reference_path_g_per_m(gs, pt)
    up, down = (trim(nominal(), altitude_m=pt.altitude_m + d, airspeed_mps=pt.airspeed_mps)
                for d in (5.0, -5.0))
    true_slope = (up.nz_g - down.nz_g) / 10.0
    assert true_slope == pytest.approx(-3.26e-6, rel=0.05)
    assert 0.5 * true_slope > n_h > 1.5 * true_slope and n_h == pytest.approx(-2.14e-6, rel=0.05)
    lam = clearance.height_mode(gs, cfg, pt, tr, fp.law)
    assert lam.imag == 0.0 and lam.real == pytest.approx(-0.00286, abs=1e-4)
    with mock.patch.object(clearance, "nz_reference_path_g_per_m", return_value=0.0):
        assert clearance.height_mode(gs, cfg, pt, tr, fp.law).real == pytest.approx(-0.00321, abs=3e-4)
        with mock.patch.object(clearance, "altitude_path_rad_per_m", return_value=0.0):
            bare = clearance.height_mode(gs, cfg, pt, tr, fp.law)
    assert bare.real == pytest.approx(-0.00388, abs=1e-4)


def test_the_report_gives_the_height_mode_apart_with_its_worst_point():
    from f16_design.clearance import ClearancePoint
    from f16_design.clearance_report import height_lines

    ins = [ClearancePoint(i, GridPoint(1000.0 * (i + 1), 0.4, 0.3, 1.0), "", 5.0, 8000.0, (),
                          height_mode=complex(v)) for i, v in enumerate((-0.006, -0.002, 1e-4))]
    text = "\n".join(height_lines(ins, -0.005))
    assert "at the 3 points -0.006 to 0.0001 1/s (median -0.002)" in text
    assert "worst 0.0001+0j 1/s at h 3000 m" in text
    assert "1 of 3 points have it at or left of -0.005 1/s, 1 unstable" in text
    assert "time to double amplitude 6.93e+03 s" in text


def test_explain_shows_the_blend_its_corners_and_a_point_design(capsys, tmp_path):
    """``f16-clear --explain`` at the worst phase-margin point of the 300: the interpolated law
    misses 4 requirements (PM 37.4 deg at the alpha break first), 4 of the 16 corner nodes' gains
    alone meet everything on this aircraft, their blend weights sum to 1, and a point design of
    its own meets everything (measured 2026-12-18). A point that does not trim is refused in one
    line with exit 2, and nothing is written."""
    rc = clear_main(["--explain", "9505", "0.456", "0.297", "0.941", "--out", str(tmp_path / "o")])
    out = capsys.readouterr().out
    assert rc == 0 and not (tmp_path / "o").exists()
    rows = [line for line in out.splitlines() if line.startswith("| corner node")]
    assert len(rows) == 16
    assert sum(float(r.split("|")[2]) for r in rows) == pytest.approx(1.0, abs=16 * 5e-4)   # 3 decimals each
    assert sum(r.rstrip().endswith("| - |") for r in rows) == 4
    flown = next(line for line in out.splitlines() if line.startswith("| the schedule, interpolated"))
    assert "| 4: phase margin at alpha_rad sensor" in flown and "37.4 deg" in flown
    assert next(line for line in out.splitlines() if "point design of its own" in line).endswith("| - |")
    rc = clear_main(["--explain", "12000", "0.2", "0.3", "1.0"])
    err = capsys.readouterr().err
    assert rc == 2 and "--explain 12000 0.2 0.3 1: no trim" in err and len(err.strip().splitlines()) == 1


def test_the_linear_tracking_of_the_flown_law_and_with_its_own_generator(gs, cfg, node):
    """``clearance.tracking``: Nz - command per g of the analysis model's 1-g step at 3 and 5 s.
    At a node the flown generator is the node's own, so both variants are the same and the 5-s
    value is the step metrics' one (-0.211 per g at 6 096 m, M 0.3, W 0.9: the shipped design's
    own tracking there). At 8 177 m, M 0.501, xcg 0.317, W 1.148 (sweep point #3, its cell's
    nodes 5.9 deg of trim alpha apart) the blend of the corners' generators costs about 0.1 per g
    at 3 s: flown -0.150, own generator -0.053 (measured 2026-12-18; 0.005 covers the analysis'
    round-off across machines, far below the 0.097 difference the test is about)."""
    from f16_design.clearance import tracking
    from f16_design.design import plant_at

    rec, _ = node
    for pt, want in ((GridPoint(rec["altitude_m"], rec["mach"], rec["xcg"], rec["weight_factor"]), None),
                     (GridPoint(8176.6, 0.5011, 0.3170, 1.1478), (-0.150, -0.141, -0.053, -0.084))):
        tr, plant, plant_an = plant_at(pt)
        fp = analyse_flown(gs, cfg, pt, (tr, plant, plant_an))
        t = tracking(fp, cfg, plant, plant_an)
        assert t.flown_5s_g == pytest.approx(fp.analysis.step.error_at_5s_g, abs=1e-6)
        if want is None:
            assert (t.own_generator_3s_g, t.own_generator_5s_g) == pytest.approx(
                (t.flown_3s_g, t.flown_5s_g), abs=1e-6)
            assert t.flown_5s_g == pytest.approx(-0.211, abs=0.005)
        else:
            got = (t.flown_3s_g, t.flown_5s_g, t.own_generator_3s_g, t.own_generator_5s_g)
            assert got == pytest.approx(want, abs=0.005)


def test_the_report_gives_the_linear_tracking_apart_by_corner_spread():
    """Synthetic points: the table gives the range and median of each variant and how many are
    within 0.04 per g at 5 s (the issue's 0.02 g after a 0.5 g step), overall and by the
    trim-alpha spread of the cell's nodes."""
    from f16_design.clearance import ClearancePoint, Tracking
    from f16_design.clearance_report import tracking_lines

    def pt(i, spread, flown5, own5):
        return ClearancePoint(i, GridPoint(5000.0, 0.3, 0.3, 1.0), "", 5.0, 8000.0, (),
                              corner_alpha_spread_deg=spread, tracking=Tracking(-0.05, flown5, -0.02, own5))

    ins = [pt(0, 3.0, -0.03, -0.01), pt(1, 4.0, -0.05, -0.03), pt(2, 10.0, 0.30, -0.02),
           pt(3, 13.0, -0.2, -0.1)]
    text = "\n".join(tracking_lines(ins))
    assert ("| flown (interpolated) | -0.050 to -0.050 (median -0.050) | -0.200 to +0.300 (median -0.040) "
            "| 1/4 |") in text
    assert ("| flown, own generator | -0.020 to -0.020 (median -0.020) | -0.100 to -0.010 (median -0.025) "
            "| 3/4 |") in text
    assert "| 0-6 deg | 2 | 1 | 2 |" in text and "| 9-12 deg | 1 | 0 | 1 |" in text
    assert "| >= 12 deg | 1 | 0 | 0 |" in text and "6-9 deg" not in text
    assert tracking_lines([]) == []
