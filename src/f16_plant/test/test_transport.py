"""The ROS-free sensor link and sample hold (``f16_plant.transport``) that the plant node and
the offline runner share."""

import numpy as np
import pytest
from f16_plant.transport import NO_TRANSPORT_FAULTS, SampleHold, TransportLink

IMU, AIR = "/sensors/imu", "/sensors/air_data"
MS = 1_000_000


def test_added_latency_keeps_each_topic_in_order_and_leaves_the_others():
    link = TransportLink(NO_TRANSPORT_FAULTS | {"delay_topics": AIR, "delay_extra_s": 0.03,
                                                "delay_start_s": 1.0, "delay_end_s": 2.0}, seed=0)
    link.offer(AIR, 1.0, 1000 * MS, 980 * MS, np.zeros(3))       # in the window: due at 1.030 s
    link.offer(IMU, 1.0, 1000 * MS, 980 * MS, np.zeros(6))       # another topic: now
    assert [m[0] for m in link.due(1000 * MS)] == [IMU]
    assert link.due(1029 * MS) == []
    assert [m[1] for m in link.due(1030 * MS)] == [980 * MS]
    link.offer(AIR, 1.99, 1990 * MS, 1970 * MS, np.ones(3))      # due at 2.020 s
    link.offer(AIR, 2.0, 2000 * MS, 1980 * MS, np.ones(3))       # after the window, but FIFO
    assert link.due(2000 * MS) == []
    assert [m[1] for m in link.due(2020 * MS)] == [1970 * MS, 1980 * MS]


def test_loss_applies_in_its_window_only_with_its_probability():
    link = TransportLink(NO_TRANSPORT_FAULTS | {"loss_topics": IMU, "loss_probability": 0.3,
                                                "loss_start_s": 1.0, "loss_end_s": 2.0}, seed=4)
    kept = 0
    for k in range(2000):
        t = 1.0 + k * 0.0005
        link.offer(IMU, t, round(t * 1e9), round(t * 1e9), np.zeros(6))
        kept += len(link.due(round(t * 1e9)))
    assert kept / 2000 == pytest.approx(0.7, abs=0.035)           # binomial: 3.5 sigma of 0.010
    link.offer(IMU, 2.0, 2 * 10**9, 2 * 10**9, np.zeros(6))       # end_s is exclusive: kept
    link.offer(IMU, 0.999, 999 * MS, 999 * MS, np.zeros(6))
    assert len(link.due(2 * 10**9)) == 2


def test_the_hold_reports_a_topic_stale_beyond_the_age_limit():
    h = SampleHold()
    h.put(IMU, 975 * MS, np.arange(6.0))
    assert IMU not in h.stale(1035 * MS, 0.06) and IMU in h.stale(1040 * MS, 0.06)
    s = h.sample([IMU])
    assert np.isnan(s).any()
