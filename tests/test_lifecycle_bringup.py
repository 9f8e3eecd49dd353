"""``f16_bringup.lifecycle.LifecycleBringup`` against fake services (no graph): a node that makes
its transition but whose answer is lost (rmw_fastrtps "failed to send response (timeout)", seen
in a fresh-clone CI run under load, 2026-12-23: the bring-up waited out its 300 s) is taken as done
once its get_state says so; nothing is sent twice; a node still in a transition state is not."""

from __future__ import annotations

import pytest

pytest.importorskip("lifecycle_msgs")

from f16_bringup import lifecycle  # noqa: E402
from lifecycle_msgs.msg import State  # noqa: E402
from lifecycle_msgs.srv import ChangeState, GetState  # noqa: E402

NAMES = ["plant", "estimator", "controller", "scenario", "recorder"]


class Future:
    def __init__(self, result=None):
        self._result = result

    def done(self) -> bool:
        return self._result is not None

    def result(self):
        return self._result


class Graph:
    """Fake nodes: a change_state request moves the node to ``lands_in`` (per transition) and its
    answer is lost; get_state answers at once."""

    def __init__(self, lands_in: dict):
        self.state = dict.fromkeys(NAMES, State.PRIMARY_STATE_UNCONFIGURED)
        self.lands_in, self.sent = lands_in, []

    def get_namespace(self) -> str:
        return "/"

    def create_client(self, srv, name: str):
        graph, node = self, name.strip("/").split("/")[0]

        class Client:
            def service_is_ready(self) -> bool:
                return True

            def call_async(self, req):
                if srv is ChangeState:
                    conf = req.transition.id == req.transition.TRANSITION_CONFIGURE
                    t = "configure" if conf else "activate"
                    graph.sent.append((t, node))
                    graph.state[node] = graph.lands_in[t]
                    return Future()                          # the answer is lost
                assert srv is GetState
                res = GetState.Response()
                res.current_state.id = graph.state[node]
                return Future(res)

        return Client()


def _poll(b, n: int = 100) -> bool:
    return any(b.poll() for _ in range(n))


def test_a_transition_whose_answer_is_lost_is_taken_from_the_node_state(monkeypatch):
    monkeypatch.setattr(lifecycle, "ASK_STATE_S", 0.0)
    g = Graph({"configure": State.PRIMARY_STATE_INACTIVE, "activate": State.PRIMARY_STATE_ACTIVE})
    b = lifecycle.LifecycleBringup(g, NAMES)
    assert _poll(b)
    assert g.sent == [("configure", n) for n in NAMES] + [("activate", n) for n in lifecycle.ordered(NAMES)]
    assert g.sent[-1] == ("activate", "plant") and set(g.state.values()) == {State.PRIMARY_STATE_ACTIVE}


def test_a_node_still_in_its_transition_is_not_taken_as_done(monkeypatch):
    monkeypatch.setattr(lifecycle, "ASK_STATE_S", 0.0)
    g = Graph({"configure": State.TRANSITION_STATE_CONFIGURING, "activate": State.PRIMARY_STATE_ACTIVE})
    b = lifecycle.LifecycleBringup(g, NAMES)
    assert not _poll(b)
    assert g.sent == [("configure", n) for n in NAMES]       # no activation, nothing sent twice
