"""Model dispersions (issue 14, item 1): each term changes the model in the intended term and
nothing else, by the intended amount; ranges and names are checked; sampling is reproducible
by seed."""

import math

import numpy as np
import pytest
from f16_plant.aero import coefficients
from f16_plant.loading import InputError

from f16_plant import nominal, uncertainty

NAMES = ("cx", "cy", "cz", "cl", "cm", "cn")
# a flight condition where every term of the build-up is non-zero: alpha, sideslip, all three
# surfaces deflected, rates on every axis, the LEF partly down (deg, deg, deg, deg, deg, deg, rad/s x3, m/s)
POINT = (8.0, 4.0, -3.0, 5.0, 6.0, 10.0, 0.3, 0.2, -0.25, 150.0)


def coeffs(d: dict | None = None, point=POINT, base=None) -> dict[str, float]:
    p = uncertainty.apply(base or nominal(), d or {})
    *c, flags = coefficients(*point, p.packed)
    assert flags == 0
    return dict(zip(NAMES, c))


def changed(d: dict) -> set[str]:
    a, b = coeffs(), coeffs(d)
    return {k for k in NAMES if a[k] != b[k]}


@pytest.mark.parametrize("term, which", [
    ("cx", {"cx"}), ("cz", {"cz", "cm"}),           # Cz's moment about the CG (xcg 0.30 vs 0.35)
    ("cm_de", {"cm"}), ("cm_q", {"cm"}),
    ("cy_beta", {"cy", "cn"}),                       # and the sideforce's yawing moment about the CG
    ("cl_beta", {"cl"}), ("cn_beta", {"cn"}), ("cl_da", {"cl"}), ("cl_dr", {"cl"}),
    ("cn_da", {"cn"}), ("cn_dr", {"cn"}), ("cl_p", {"cl"}), ("cn_r", {"cn"}),
    ("cm_ref_shift_mac", {"cm", "cn"}),
])
def test_each_aero_term_changes_only_its_coefficients_and_linearly(term, which):
    """+10 % (or +0.01 c-bar) moves only the coefficients the term is part of, and a step twice
    as big moves them twice as far (the dispersion is one term of the build-up, scaled)."""
    nom = uncertainty.TERMS[term].nominal
    step = 0.01 if term == "cm_ref_shift_mac" else 0.1
    assert changed({term: nom + step}) == which
    a, b, c = coeffs(), coeffs({term: nom + step}), coeffs({term: nom + 2 * step})
    for k in which:
        assert c[k] - a[k] == pytest.approx(2 * (b[k] - a[k]), rel=1e-9, abs=1e-15), k


def _without(**zero) -> tuple:
    names = ("alpha", "beta", "de", "da", "dr", "dlef", "p", "q", "r", "vt")
    return tuple(zero.get(n, v) for n, v in zip(names, POINT))


@pytest.mark.parametrize("term, coefficient, zeroed", [
    ("cm_q", "cm", {"q": 0.0}),          # the pitch-damping moment: what q contributes to Cm
    ("cl_p", "cl", {"p": 0.0}),          # roll damping (Cl_r's share stays: r unchanged)
    ("cn_r", "cn", {"r": 0.0}),          # yaw damping
    ("cm_de", "cm", {"de": 0.0}),        # the elevator's increment of Cm
    ("cl_da", "cl", {"da": 0.0}),        # the aileron's increment of Cl
    ("cn_dr", "cn", {"dr": 0.0}),        # the rudder's increment of Cn
])
def test_a_ten_percent_scale_moves_its_term_by_ten_percent(term, coefficient, zeroed):
    """+10 % Cm_q changes the pitch-damping moment by 10 % and nothing else (the issue's
    example), and likewise for the other damping and control terms: the change is 0.1 x the
    term's contribution, which is the coefficient minus the coefficient with its rate or
    surface at zero. The CG is at the moment reference here, so the forces' moments about the
    CG (which a rate or a surface also changes, through Cz_q or CY_dr) drop out; the
    elevator's eta is 1 at -3 deg."""
    at_ref = nominal().with_xcg(nominal().xcg_ref)
    without = coeffs(point=_without(**zeroed), base=at_ref)
    contribution = coeffs(base=at_ref)[coefficient] - without[coefficient]
    assert abs(contribution) > 1e-4, "the point must exercise the term"
    delta = coeffs({term: 1.1}, base=at_ref)[coefficient] - coeffs(base=at_ref)[coefficient]
    assert delta == pytest.approx(0.1 * contribution, rel=1e-9)


def test_the_moment_reference_shift_adds_cz_times_the_shift_to_cm():
    a, b = coeffs(), coeffs({"cm_ref_shift_mac": 0.02})
    assert b["cm"] - a["cm"] == pytest.approx(0.02 * a["cz"], rel=1e-12)


def test_the_nominal_dispersion_is_the_nominal_aircraft_bit_for_bit():
    p = nominal()
    assert uncertainty.apply(p, {}) is p
    full = {k: t.nominal for k, t in uncertainty.TERMS.items()}
    assert np.array_equal(uncertainty.apply(p, full).packed, p.packed)


def test_mass_property_and_actuator_terms():
    p = nominal()
    q = uncertainty.apply(p, {"inertia": 1.2, "elevator_rate": 0.8, "elevator_bandwidth": 1.5,
                              "delay_s": 0.03})
    for k in ("ixx_kgm2", "iyy_kgm2", "izz_kgm2", "ixz_kgm2"):
        assert getattr(q, k) == pytest.approx(1.2 * getattr(p, k), rel=1e-15)
    assert q.mass_kg == p.mass_kg
    assert q.elevator.rate_rad_s == pytest.approx(0.8 * p.elevator.rate_rad_s)
    assert q.elevator.bandwidth_rad_s == pytest.approx(1.5 * p.elevator.bandwidth_rad_s)
    assert q.aileron == p.aileron and q.rudder == p.rudder
    assert uncertainty.extra_delay_s({"delay_s": 0.03}) == 0.03


@pytest.mark.parametrize("d, says", [
    ({"cm_qq": 1.1}, "unknown uncertainty term 'cm_qq'"),
    ({"cm_q": 3.5}, "'cm_q' = 3.5 outside its range [0.0, 3.0]"),
    ({"delay_s": -0.01}, "'delay_s' = -0.01 outside its range"),
    ({"cz": True}, "'cz' = True: expected a finite number"),
    ({"cz": math.nan}, "expected a finite number"),
])
def test_a_bad_dispersion_is_refused_by_name(d, says):
    with pytest.raises(InputError, match=f"^f.yaml: .*{__import__('re').escape(says)}"):
        uncertainty.check_dispersion(d, "f.yaml")


SPACE = {"cm_q": {"dist": "uniform", "low": 0.8, "high": 1.2},
         "cz": {"dist": "normal", "mean": 1.0, "sd": 0.05},
         "cm_ref_shift_mac": {"dist": "truncnorm", "mean": 0.0, "sd": 0.01, "low": -0.015, "high": 0.01}}


@pytest.mark.parametrize("method", ["monte_carlo", "lhs"])
def test_sampling_is_reproducible_by_seed_and_respects_the_distributions(method):
    s = uncertainty.space(SPACE)
    a, b, c = s.sample(400, 7, method), s.sample(400, 7, method), s.sample(400, 8, method)
    assert a == b and a != c
    x = np.array([[r[k] for k in SPACE] for r in a])
    assert x[:, 0].min() >= 0.8 and x[:, 0].max() <= 1.2
    assert x[:, 2].min() >= -0.015 and x[:, 2].max() <= 0.01
    # 400 draws: the sample mean of N(1, 0.05) is within 4 standard errors (0.01) of 1
    assert abs(x[:, 1].mean() - 1.0) < 4 * 0.05 / math.sqrt(400)
    assert abs(x[:, 0].mean() - 1.0) < 4 * (0.4 / math.sqrt(12)) / math.sqrt(400)


def test_a_latin_hypercube_has_one_draw_per_stratum():
    s = uncertainty.space({"cm_q": {"dist": "uniform", "low": 0.0, "high": 2.0},
                           "cz": {"dist": "uniform", "low": 0.5, "high": 1.5}})
    rows = s.sample(50, 3, "lhs")
    for k, lo in (("cm_q", 0.0), ("cz", 0.5)):
        span = 2.0 if k == "cm_q" else 1.0
        bins = sorted(int((r[k] - lo) / span * 50) for r in rows)
        assert bins == list(range(50)), k


def test_a_grid_is_the_product_of_levels():
    s = uncertainty.space({"cm_q": {"dist": "uniform", "low": 0.0, "high": 2.0},
                           "cz": {"dist": "uniform", "low": 0.5, "high": 1.5}})
    rows = s.sample(3, 0, "grid")
    assert len(rows) == 9
    assert sorted({round(r["cm_q"], 12) for r in rows}) == pytest.approx([1 / 3, 1.0, 5 / 3])


@pytest.mark.parametrize("d, says", [
    ({"cm_qq": {"dist": "uniform", "low": 0.9, "high": 1.1}}, "unknown dispersion 'cm_qq'"),
    ({"cm_q": {"dist": "uniform", "low": 0.9, "high": 4.0}}, "cm_q.high = 4.0 outside the allowed range"),
    ({"cm_q": {"dist": "uniform", "low": 1.1, "high": 0.9}}, "below high"),
    ({"cm_q": {"dist": "beta", "a": 1}}, "cm_q"),
    ({"cm_q": {"dist": "normal", "mean": 1.0, "sd": 0.1, "sdd": 1}}, "sdd"),
])
def test_a_bad_space_is_refused_by_name(d, says):
    with pytest.raises(InputError, match=__import__("re").escape(says)):
        uncertainty.space(d, source="c.yaml")
