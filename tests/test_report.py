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


def test_counts_match_allows_a_users_injections_only_on_the_injection_topic():
    """Issue 13: every run that used the documented /plant/inject route exited 1, because the
    user's own message made the bag hold one more than the nodes published."""
    from f16_bringup.report import counts_match

    pub = {"/sensors/imu": 3200, "/plant/inject": 1}
    assert counts_match(pub, {"/sensors/imu": 3200, "/plant/inject": 2, "/rosout": 7})
    assert not counts_match(pub, {"/sensors/imu": 3199, "/plant/inject": 2})   # a lost sensor message
    assert not counts_match(pub, {"/sensors/imu": 3201, "/plant/inject": 1})   # a stray publisher
    assert not counts_match(pub, {"/sensors/imu": 3200, "/plant/inject": 0})   # the node's own, lost


def test_the_summary_reports_the_measured_period_and_latency():
    """Issue 13: real-time mode reports its period and latency in the summary (median, p99,
    max), from the plant's timing statistics."""
    from f16_bringup.report import timing_lines

    stats = {"frame_interval_median_s": 0.00995, "frame_interval_p99_s": 0.0173,
             "frame_interval_max_s": 0.0438, "command_latency_median_s": 0.0033,
             "command_latency_p99_s": 0.0069, "command_latency_max_s": 0.0146}
    text = "\n".join(timing_lines(stats))
    assert "| frame period (tick to tick) | 9.95 | 17.30 | 43.8 |" in text
    assert "| frame tick to command | 3.30 | 6.90 | 14.6 |" in text
    assert timing_lines({"applied_commands": 1600}) == []
