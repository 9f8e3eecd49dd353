"""The SIL report's verdict (issue 13, no flight that lies): a flight that completed but applied
no command, lost or rejected commands, or held failsafe for more than 10 % of its frames says
so (and f16-sil exits 1)."""

import pytest

pytest.importorskip("rosbags")


def test_a_flight_with_no_command_or_long_failsafe_is_called_out():
    from f16_bringup.report import flight_problems

    ok = {"applied_commands": 1600, "rejected_commands": 0, "dropped_commands": 0}
    assert flight_problems(0, 1600, ok) == []
    assert flight_problems(0, 1600, ok | {"applied_commands": 0}) == ["the plant applied no command at all"]
    assert flight_problems(0, 1600, ok | {"dropped_commands": 753}) == ["the plant dropped 753 commands"]
    long = "the controller held failsafe in 161 of 1600 frames (more than 10%)"
    assert flight_problems(161, 1600, ok) == [long]
    assert flight_problems(160, 1600, ok) == []
