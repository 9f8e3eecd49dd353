"""What a graph node binds (issue 13, isolation). Measured with rmw_fastrtps (Jazzy wheels) under
the project's ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: discovery listens on 127.0.0.1 only and
its peers are 127.0.0.1 only; Fast DDS also binds one user-data socket to the wildcard address
and one to the host's interface address, and uses shared memory, because under LOCALHOST the
middleware keeps its default transports (the XML profile's UDP-on-127.0.0.1 transport applies
only with ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT, which the network rule excludes). The
README states this; the test fails when a node binds anything else (TCP, another address, a
discovery port off loopback)."""

from __future__ import annotations

import os
import socket
import struct
import subprocess
import sys
import textwrap

import pytest

pytest.importorskip("rclpy")

NODE = textwrap.dedent("""
    import sys, time
    from f16_nodes.node_util import network_safe_env
    network_safe_env()
    import rclpy
    from rclpy.node import Node
    from std_msgs.msg import String
    rclpy.init()
    n = Node("socket_probe")
    n.create_publisher(String, "probe", 10)
    n.create_subscription(String, "probe", lambda m: None, 10)
    time.sleep(1.0)
    print("READY", flush=True)
    sys.stdin.readline()
""")


def _sockets(pid: int) -> list[tuple[str, str, int]]:
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            t = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if t.startswith("socket:["):
            inodes.add(t[8:-1])
    out = []
    for proto in ("udp", "udp6", "tcp", "tcp6"):
        for line in open(f"/proc/net/{proto}").read().splitlines()[1:]:
            f = line.split()
            if f[9] in inodes:
                a, port = f[1].split(":")
                addr = socket.inet_ntoa(struct.pack("<I", int(a, 16))) if len(a) == 8 else a
                out.append((proto, addr, int(port, 16)))
    return out


def _host_addresses() -> set[str]:
    out = subprocess.run(["hostname", "-I"], capture_output=True, text=True).stdout.split()
    return {a for a in out if "." in a}


@pytest.mark.slow
def test_a_node_binds_only_what_the_readme_says(ros_env, domain_id):
    p = subprocess.Popen([sys.executable, "-c", NODE], env=ros_env, stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "READY"
        socks = _sockets(p.pid)
    finally:
        p.communicate("\n", timeout=30)
    assert socks and all(proto == "udp" for proto, _, _ in socks), socks      # no TCP, no IPv6
    base = 7400 + 250 * domain_id                                           # RTPS port formula
    discovery = [(a, port) for _, a, port in socks if base <= port < base + 250]
    assert discovery and all(a == "127.0.0.1" for a, _ in discovery), socks
    others = {a for _, a, port in socks if not base <= port < base + 250}
    assert others <= {"127.0.0.1", "0.0.0.0"} | _host_addresses(), socks
    print("bound:", sorted(socks))
