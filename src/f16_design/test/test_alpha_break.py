"""The aero tables' alpha breaks (issue 11, item 1): a node on the stable side of a break, next to
a node across it, is designed on a partner plant just across (``f16_design.design.break_partners``).

The grid is one altitude and xcg / weight cell edge at 10 668 m, xcg 0.35, W 1.2: Mach 0.6 trims
at 8.4 deg (below the 10-deg break), Mach 0.5 at 12.1 deg (above it)."""

import dataclasses
import math

import pytest
from f16_design.design import break_partners, design_candidate, design_point, plant_at
from f16_design.grid import DesignGrid, GridPoint, trim_grid


@pytest.fixture(scope="module")
def edge(cfg):
    grid = DesignGrid((10668.0,), (0.5, 0.6), (0.35,), (1.2,), 22.0)
    trimmed, skipped = trim_grid(grid, progress=False)
    return grid, trimmed, skipped


def _alpha_deg(pt: GridPoint) -> float:
    return math.degrees(plant_at(pt)[0].alpha_rad)


def test_the_node_below_the_break_gets_a_partner_just_above_it(cfg, edge):
    grid, trimmed, skipped = edge
    partners = break_partners(trimmed, skipped, grid, cfg.tuning)
    low = GridPoint(10668.0, 0.6, 0.35, 1.2)
    assert set(partners) == {low}                      # the Mach 0.5 node, above the break, is its own
    p = partners[low]
    assert (p.altitude_m, p.xcg, p.weight_factor) == (low.altitude_m, low.xcg, low.weight_factor)
    # trim alpha at the partner: the break plus the configured offset (root tolerance 1e-5 in Mach)
    assert _alpha_deg(p) == pytest.approx(10.0 + cfg.tuning.alpha_break_partner_deg, abs=0.01)
    # what the partner is for: the airframe is statically stable at the node and unstable at the
    # partner (pitching moment per alpha of the design plant, 1/s^2; measured -0.11 and +1.6)
    assert plant_at(low)[1].a[2, 1] < 0.0 < plant_at(p)[1].a[2, 1]


def test_no_partner_far_below_the_break_or_without_the_setting(cfg, edge):
    grid, trimmed, skipped = edge
    wide = dataclasses.replace(cfg.tuning, alpha_break_window_deg=1.0)   # 8.4 deg is 1.6 below
    assert break_partners(trimmed, skipped, grid, wide) == {}
    assert break_partners(trimmed, skipped, grid, dataclasses.replace(cfg.tuning, alpha_breaks_deg=())) == {}


def test_above_the_15_deg_break_the_partner_is_below_it(cfg):
    """At 15 deg the stable side is above: Mach 0.44 at 10 668 m, xcg 0.35, W 1.2 trims at 15.7 deg
    (M_alpha -0.68 1/s^2), next to Mach 0.46 at 14.3 deg (+0.48); with 15 deg among the breaks
    (the shipped config lists 10 only) its partner trims at 14.9 deg, and the Mach 0.46 node,
    already on the less stable side, keeps its own plant."""
    grid = DesignGrid((10668.0,), (0.44, 0.46), (0.35,), (1.2,), 22.0)
    trimmed, skipped = trim_grid(grid, progress=False)
    assert break_partners(trimmed, skipped, grid, cfg.tuning) == {}
    both = dataclasses.replace(cfg.tuning, alpha_breaks_deg=(10.0, 15.0))
    partners = break_partners(trimmed, skipped, grid, both)
    node = GridPoint(10668.0, 0.44, 0.35, 1.2)
    assert set(partners) == {node}
    assert _alpha_deg(partners[node]) == pytest.approx(15.0 - cfg.tuning.alpha_break_partner_deg, abs=0.01)
    assert plant_at(node)[1].a[2, 1] < 0.0 < plant_at(partners[node])[1].a[2, 1]


def test_a_partner_node_is_designed_on_the_partner_plant_and_holds_on_both(cfg, edge):
    """The law's feedback at the node is the design on the partner's plant (same gains); its
    command generator inverts the node's own plant, its trim is its own, and it is analysed on
    its own plant."""
    grid, trimmed, skipped = edge
    low = GridPoint(10668.0, 0.6, 0.35, 1.2)
    partner = break_partners(trimmed, skipped, grid, cfg.tuning)[low]
    d = design_point(low, cfg, partner=partner)
    assert d.designed_on == partner
    _, p_plant, _ = plant_at(partner)
    _, own_plant, own_an = plant_at(low)
    *_, law, _ = design_candidate(p_plant, cfg, d.candidate, full=False, analysis_plant=own_an,
                                  generator_plant=own_plant)
    assert law.k_plant == pytest.approx(d.law.k_plant, rel=1e-9)
    assert law.k_integral == pytest.approx(d.law.k_integral, rel=1e-9)
    *_, own_law, _ = design_candidate(own_plant, cfg, d.candidate, full=False, analysis_plant=own_an)
    assert d.law.generator_den == pytest.approx(own_law.generator_den, rel=1e-9)    # its own aircraft's
    assert d.law.generator_num == pytest.approx(own_law.generator_num, rel=1e-9, abs=1e-12)
    assert d.alpha_trim_rad == pytest.approx(plant_at(low)[0].alpha_rad, rel=1e-12)   # its own trim
    own = design_point(low, cfg)                       # without the partner: other alpha gain
    assert own.designed_on is None
    assert abs(own.law.k_plant[1] - d.law.k_plant[1]) > 0.1 * abs(d.law.k_plant[1])
