"""Command-line tools: --help, output, JSON, errors (exit code 2 with a message)."""

import json

import pytest
from f16_plant.cli import linearize_cli, open_loop, trim_cli


@pytest.mark.parametrize("mod", [trim_cli, linearize_cli, open_loop])
def test_help(mod, capsys):
    with pytest.raises(SystemExit) as e:
        mod.main(["--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "--altitude-m" in out and "m/s" in out


def test_trim_json(tmp_path, capsys):
    path = tmp_path / "trim.json"
    assert trim_cli.main(["--altitude-m", "3000", "--airspeed-mps", "180", "--json", str(path)]) == 0
    d = json.loads(path.read_text())
    assert d["kind"] == "level" and len(d["x"]) == 19 and len(d["u"]) == 4
    assert d["alpha_deg"] > 0 and d["residual_norm"] < 1e-8
    assert "angle of attack" in capsys.readouterr().out


def test_trim_error_exit_code(capsys):
    assert trim_cli.main(["--altitude-m", "12000", "--airspeed-mps", "60"]) == 2
    assert "throttle at 1.00" in capsys.readouterr().err


def test_linearize_prints_modes(capsys):
    assert linearize_cli.main(["--matrices"]) == 0
    out = capsys.readouterr().out
    assert "short period" in out and "phugoid" in out and "Dutch roll" in out
    assert "f16_long.A" in out


def test_open_loop_writes_plot(tmp_path, capsys):
    assert open_loop.main(["--duration-s", "5", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "open_loop.png").stat().st_size > 10_000
    assert "real-time factor" in capsys.readouterr().out


def test_open_loop_bad_dt(capsys):
    assert open_loop.main(["--dt-s", "0.1", "--duration-s", "1"]) == 2
    assert "--dt-s=0.1 must be in [0.001, 0.02] s" in capsys.readouterr().err


@pytest.mark.parametrize(("argv", "message"), [
    (["--dt-s", "0"], "--dt-s=0.0 must be in [0.001, 0.02] s"),
    (["--dt-s", "1e-9"], "--dt-s=1e-09 must be in"),          # issue 13: kept allocating
    (["--duration-s", "1e6"], "--duration-s=1000000.0 must be in (0, 3600] s"),  # used all 23 GB
    (["--doublet-width-s", "-1"], "--doublet-width-s > 0"),
])
def test_open_loop_bounds_its_inputs_before_allocating(capsys, argv, message):
    assert open_loop.main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
