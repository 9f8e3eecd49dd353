"""The plant's command ledger (issue 13, no flight that lies): every command is applied, dropped
as late, or recognised as replayed history, and counted."""

from f16_plant.command_ledger import CommandLedger

F = 10_000_000          # one 10 ms frame in ns


def test_each_command_is_counted_once_by_its_fate():
    led = CommandLedger(window_ns=10 * F)
    assert led.offer(5 * F, "a", tick_ns=5 * F)
    assert [ns for ns, _ in led.due(5 * F)] == [5 * F]
    assert not led.offer(3 * F, "old", tick_ns=6 * F)           # before the last applied: history
    assert not led.offer(20 * F, "late", tick_ns=31 * F)        # 11 frames late: dropped
    assert led.offer(25 * F, "b", tick_ns=31 * F)               # 6 frames late: still applied
    assert led.due(31 * F) == [(25 * F, "b")]
    assert not led.ended(False) and led.ended(True)            # received after the flight's end
    assert led.stats() == {"applied_commands": 2, "rejected_commands": 0, "dropped_commands": 1,
                           "replayed_commands": 1, "after_end_commands": 1}


def test_an_invalid_command_is_refused_with_its_reason_and_counted():
    from f16_plant.params import nominal

    names = ("throttle", "elevator_rad", "aileron_rad", "rudder_rad")
    led = CommandLedger(window_ns=100)
    ok = {"throttle": 0.5, "elevator_rad": -0.02, "aileron_rad": 0.0, "rudder_rad": 0.0}
    cmd, why = led.validate(lambda: ok, names, nominal())
    assert why == "" and list(cmd) == [0.5, -0.02, 0.0, 0.0] and led.rejected == 0
    for values, says in ((ok | {"elevator_rad": 1.0}, "elevator_rad"),
                         (ok | {"throttle": float("nan")}, "throttle"),
                         ({"throttle": 0.5}, "malformed ('elevator_rad')")):
        cmd, why = led.validate(lambda v=values: v, names, nominal())
        assert cmd is None and says in why, why

    def broken():
        raise ValueError("JointState has 4 names but 3 positions")

    assert led.validate(broken, names)[1] == "malformed (JointState has 4 names but 3 positions)"
    assert led.rejected == 4
