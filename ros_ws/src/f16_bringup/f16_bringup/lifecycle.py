"""Bring-up of the graph's managed (lifecycle) nodes (issue 12, item 8): every node configured,
then activated in ``ACTIVATION_ORDER``, the plant last, so the flight starts only when every node
that takes part is active. ``f16-sil`` drives the nodes' ``change_state`` services
(``LifecycleBringup``, polled from its own loop); the in-process graph calls the transitions
directly (``bring_up``). The plant still waits for its subscribers to have matched
(``ready_subscriptions``) before the first frame: lifecycle states say a node is ready, not that
DDS has paired its endpoints."""

from __future__ import annotations

import time

from lifecycle_msgs.msg import State, Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.lifecycle import TransitionCallbackReturn

ACTIVATION_ORDER = ("recorder", "scenario", "controller", "estimator", "plant")


class BringupError(RuntimeError):
    """A node (``node``) refused a transition (its reason is in its log) or did not answer in time."""

    def __init__(self, node: str, message: str):
        super().__init__(message)
        self.node = node


def ordered(names) -> list[str]:
    """``names`` in ``ACTIVATION_ORDER`` (unknown names before the plant, in the given order)."""
    known = [n for n in ACTIVATION_ORDER if n in names and n != "plant"]
    other = [n for n in names if n not in ACTIVATION_ORDER]
    return known + other + (["plant"] if "plant" in names else [])


def bring_up(nodes: dict) -> None:
    """Configure every node of ``nodes`` ({name: ManagedNode}, one process), then activate them in
    order. A failed configure raises ``BringupError`` with the node's reason."""
    for name, node in nodes.items():
        if node.trigger_configure() != TransitionCallbackReturn.SUCCESS:
            raise BringupError(name, f"{name} refused to configure: {node.start_error or 'no reason given'}")
    for name in ordered(nodes):
        if nodes[name].trigger_activate() != TransitionCallbackReturn.SUCCESS:
            raise BringupError(name, f"{name} refused to activate")


# the state a transition leads to, and how often (wall s) a node whose answer is late is asked for
# its state: a node can make the transition and lose the answer ("failed to send response
# (timeout): client will not receive response", rmw_fastrtps, when the service has not yet matched
# the client's reply reader; seen in a fresh-clone CI run with two busy loops beside the graph,
# 2026-12-23, which then waited out the 300 s)
REACHED = {"configure": (State.PRIMARY_STATE_INACTIVE, State.PRIMARY_STATE_ACTIVE),
           "activate": (State.PRIMARY_STATE_ACTIVE,)}
ASK_STATE_S = 2.0


class LifecycleBringup:
    """The same bring-up over the nodes' ``<namespace>/<node>/change_state`` services, from the
    launcher's monitor node. ``poll()`` advances it without blocking and returns True once the
    plant is active; ``BringupError`` when a node refuses or ``timeout_s`` (wall s) passes without
    an answer. A transition whose answer is ``ASK_STATE_S`` late is also taken as done when the
    node's ``get_state`` says it is in the state the transition leads to (``REACHED``): its answer
    was lost. Nothing is sent twice."""

    def __init__(self, node, names, timeout_s: float = 300.0):   # a cold start compiles numba kernels
        self.node, self.timeout_s = node, timeout_s
        ns = node.get_namespace().rstrip("/")
        self.clients = {n: node.create_client(ChangeState, f"{ns}/{n}/change_state") for n in names}
        self.state_clients = {n: node.create_client(GetState, f"{ns}/{n}/get_state") for n in names}
        self.steps = [("configure", n) for n in names] + [("activate", n) for n in ordered(names)]
        self.pending: dict[str, object] = {}
        self.asked: dict[str, tuple[float, object]] = {}     # key -> (sent at, get_state future)
        self.sent_at: dict[str, float] = {}
        self.phase_started, self.done = time.monotonic(), False

    def _reached(self, key: str) -> bool:
        """Whether the node of a pending transition ``key`` said (get_state) it is where the
        transition leads; asks again every ``ASK_STATE_S`` while it is late."""
        transition, name = key.split(":")
        now = time.monotonic()
        if now - self.sent_at[key] < ASK_STATE_S:
            return False
        asked = self.asked.get(key)
        if asked is not None and asked[1].done():
            state = asked[1].result().current_state.id
            if state in REACHED[transition]:
                return True
        if (asked is None or asked[1].done() or now - asked[0] > ASK_STATE_S) and \
                self.state_clients[name].service_is_ready():
            self.asked[key] = (now, self.state_clients[name].call_async(GetState.Request()))
        return False

    def _send(self, transition: str, name: str):
        t = Transition(id=Transition.TRANSITION_CONFIGURE if transition == "configure"
                       else Transition.TRANSITION_ACTIVATE)
        return self.clients[name].call_async(ChangeState.Request(transition=t))

    def poll(self) -> bool:
        if self.done:
            return True
        if time.monotonic() - self.phase_started > self.timeout_s:
            waiting = [k.split(":")[1] for k in self.pending] or [s[1] for s in self.steps[:1]]
            raise BringupError(waiting[0] if waiting else "",
                               f"no lifecycle answer in {self.timeout_s:.0f} s from {', '.join(waiting)}")
        for key, fut in list(self.pending.items()):
            if fut.done():
                if not fut.result().success:
                    transition, name = key.split(":")
                    raise BringupError(name, f"{name} refused to {transition}")
            elif not self._reached(key):
                continue
            del self.pending[key]
            self.asked.pop(key, None)
            self.phase_started = time.monotonic()
        if self.pending:
            return False
        # every configure goes out at once; the activations one after the other, in order
        while self.steps:
            transition, name = self.steps[0]
            if not self.clients[name].service_is_ready():
                return False
            if transition == "activate" and any(k.startswith("configure:") for k in self.pending):
                return False
            self.pending[f"{transition}:{name}"] = self._send(transition, name)
            self.sent_at[f"{transition}:{name}"] = time.monotonic()
            self.steps.pop(0)
            if transition == "activate":
                return False
        self.done = not self.pending
        return self.done
