"""Every YAML loader the stack has refuses an unknown key, naming the key and the file (issue 14,
item 6; the strict loading layer of issue 13, f16_plant.loading)."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
import yaml


def _loaders():
    from f16_bringup import bringup
    from f16_bringup.bringup import load_bringup
    from f16_design.config import DEFAULT_DESIGN, load_design_config
    from f16_design.grid import DEFAULT_GRID, load_grid
    from f16_estimator.estimator import DEFAULT_ESTIMATOR, load_estimator_settings
    from f16_fcs.fcs import DEFAULT_FCS, load_fcs_config
    from f16_fcs.schedule import DEFAULT_SCHEDULE, load_schedule
    from f16_sim.campaign import CAMPAIGN_DIR, load_campaign
    from f16_sim.scenario import SCENARIO_DIR, load_scenario

    return [
        ("scenario", SCENARIO_DIR / "sil_default.yaml", load_scenario),
        ("campaign", CAMPAIGN_DIR / "default.yaml", load_campaign),
        ("fcs", DEFAULT_FCS, load_fcs_config),
        ("estimator", DEFAULT_ESTIMATOR, load_estimator_settings),
        ("schedule", DEFAULT_SCHEDULE, load_schedule),
        ("design", DEFAULT_DESIGN, lambda p: load_design_config(p, actuator_bandwidth_rad_s=20.2)),
        ("grid", DEFAULT_GRID, load_grid),
        ("bringup", bringup.default_bringup(), load_bringup),
    ]


@pytest.mark.parametrize("index", range(8))
def test_every_yaml_loader_refuses_an_unknown_key_by_name(tmp_path, index):
    """Issue 14 (item 6): the scenario, campaign (and its dispersions), schedule, settings, design
    and bring-up loaders each refuse a misspelt top-level key, naming the key and the file."""
    pytest.importorskip("rclpy")
    what, shipped, load = _loaders()[index]
    d = yaml.safe_load(Path(shipped).read_text())
    d["bogus_key"] = 1
    p = tmp_path / Path(shipped).name
    shutil.copytree(Path(shipped).parent, tmp_path, dirs_exist_ok=True)    # files it refers to
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    with pytest.raises(ValueError, match=f"{re.escape(str(p))}.*unknown key 'bogus_key'"):
        load(p)
