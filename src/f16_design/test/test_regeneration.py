"""The design run is deterministic: a reduced grid regenerates the committed reference schedule.

Reference: test/data/schedule_reduced_reference.yaml, written by
    f16-design --jobs 1 --grid test/data/grid_reduced.yaml --config test/data/design_reduced.yaml \\
               --schedule test/data/schedule_reduced_reference.yaml --no-report
Regenerate it (and say why in the commit) only when the design method changes on purpose.
Tolerance: 1e-7 relative. The same code on the same inputs gives identical numbers; the
tolerance absorbs LAPACK differences between machines (Riccati and eigen-solvers, ~1e-12
relative on these well-scaled problems) with five decades to spare.
"""

from pathlib import Path

import numpy as np
import pytest
from f16_design.run import run_design

from f16_fcs import load_schedule

DATA = Path(__file__).resolve().parent / "data"


@pytest.mark.parametrize("jobs", [1, 2])
def test_reduced_grid_regenerates_the_reference(tmp_path, jobs):
    """Serial and 2-process runs (spawned workers, single-threaded BLAS) give the reference."""
    run = run_design(DATA / "grid_reduced.yaml", DATA / "design_reduced.yaml", jobs=jobs, progress=False)
    out = tmp_path / "schedule.yaml"
    run.schedule.save(out)
    new, ref = load_schedule(out), load_schedule(DATA / "schedule_reduced_reference.yaml")
    assert new.grid_shape == ref.grid_shape == (2, 2, 2, 1)
    for name in ref.breakpoints:
        np.testing.assert_allclose(new.breakpoints[name], ref.breakpoints[name], rtol=1e-12)
    for name, a in ref.fields.items():
        scale = np.max(np.abs(a)) or 1.0
        np.testing.assert_allclose(new.fields[name], a, rtol=1e-7, atol=1e-9 * scale, err_msg=name)
    assert [p["status"] for p in new.points] == [p["status"] for p in ref.points]
    assert [p["passed"] for p in new.points] == [p["passed"] for p in ref.points]
    assert [p["targets"] for p in new.points] == [p["targets"] for p in ref.points]
    assert new.metadata["common_candidate"] == ref.metadata["common_candidate"]
    assert all(c.passed for c in run.cells) and len(run.cells) == 1


def test_the_report_shows_the_flown_law_at_the_published_point(tmp_path):
    """The report's published-point table is the written schedule's interpolated law there
    (re-analysed here from the saved file, as the FCS would fly it), its count of designed points
    meeting every requirement is the run's, and every figure it links exists."""
    import re

    from f16_design.report import published_point_flown, write_report

    run = run_design(DATA / "grid_reduced.yaml", DATA / "design_reduced.yaml", jobs=1, progress=False)
    sched = tmp_path / "schedule.yaml"
    run.schedule.save(sched)
    text = write_report(run, tmp_path / "report", sched).read_text()
    n_pass = sum(d.passed for d in run.designs)
    assert f"**Requirements met at {n_pass} of {len(run.designs)} designed points" in text
    run_flown = type(run)(**{**run.__dict__, "schedule": load_schedule(sched)})
    pub = published_point_flown(run_flown)
    for loop, m in pub.analysis.margins.items():
        assert (f"| {loop} | {m.gain_increase_db:.2f} ({m.gain_increase_freq_rad_s:.3g}) | "
                f"{m.gain_reduction_db:.2f} ({m.gain_reduction_freq_rad_s:.3g}) | "
                f"{m.phase_margin_deg:.1f} |") in text, loop
    assert f"CAP {pub.analysis.cap:.2f}" in text
    figs = re.findall(r"!\[[^]]*\]\(([^)]+)\)", text)
    assert len(figs) == 4
    for f in figs:
        assert (tmp_path / "report" / f).stat().st_size > 10_000, f
