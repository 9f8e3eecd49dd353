"""``f16-sil``: fly a scenario through the ROS 2 graph, each node its own process.

Builds the graph with ``f16_bringup.bringup.plan`` (``config/bringup.yaml``, the nodes' parameter
files and the flight's parameters), starts every node with
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` and one domain ID, shows the flight's progress
(sim time), stops the nodes cleanly when the plant ends the flight (SIGINT; the recorder last, so
the bag is complete), then checks the bag against what the nodes published and writes the report
(plots, metrics, latency) from the bag.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from f16_plant.cli.entry import cli_entry

from f16_bringup.bringup import plan


def _die_with_parent() -> None:
    """In the child: SIGTERM when the launcher dies (Linux), so no node outlives a killed launcher."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


_NS = re.compile(r"^(/?[A-Za-z][A-Za-z0-9_]*)+$")


def check_namespace(ns: str) -> str:
    """A ROS namespace for the whole graph ("" the root, "f16a" or "/fleet/f16a"), fully qualified;
    ValueError naming it otherwise."""
    if ns in ("", "/"):
        return ""
    if not _NS.match(ns) or "//" in ns:
        raise ValueError(f"namespace {ns!r} is not a ROS name (letters, digits, '_', '/'-separated, "
                         "each part starting with a letter)")
    return "/" + ns.strip("/")


def _wait_or_kill(procs: list[subprocess.Popen], timeout_s: float) -> None:
    """Wait for ``procs`` to end, ``timeout_s`` for all of them together; kill what is left."""
    end = time.monotonic() + timeout_s
    for p in procs:
        try:
            p.wait(timeout=max(0.1, end - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


class SilLaunch:
    """The multi-process graph of one flight. ``params`` = {node: {parameter: value}} overrides."""

    def __init__(
        self,
        scenario: str,
        out_dir: str | Path,
        *,
        domain_id: int | None = None,
        mode: str = "lockstep",
        record: bool = True,
        bringup: str | Path | None = None,
        params: dict | None = None,
        namespace: str = "",
        sensor_qos: str = "reliable",
        pin: bool = True,
    ):
        self.scenario, self.out = scenario, Path(out_dir)
        self.namespace = check_namespace(namespace)
        self.domain_id = random.randint(1, 101) if domain_id is None else domain_id
        if not 1 <= self.domain_id <= 101:
            raise ValueError(f"domain ID must be in 1..101, got {self.domain_id}")
        self.specs = plan(scenario, self.out, mode=mode, record=record, bringup=bringup, params=params,
                          sensor_qos=sensor_qos, pin=pin)
        self.bag = self.out / "bag"
        self.params = {n: dict(spec.overrides) for n, spec in self.specs.items()}
        from f16_nodes.node_util import network_safe_env
        from f16_plant.threads import THREAD_ENV

        self.env = network_safe_env(
            dict(
                os.environ,
                ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
                ROS_DOMAIN_ID=str(self.domain_id),
                PYTHONUNBUFFERED="1",
                AMENT_PREFIX_PATH=sys.prefix,
                **THREAD_ENV,  # one math-library thread per node (f16_plant.threads)
            )
        )
        self.procs: dict[str, subprocess.Popen] = {}
        self.restarts: dict[str, int] = {}

    def command(self, name: str) -> list[str]:
        s = self.specs[name]
        cmd = [sys.executable, "-m", s.module, "--ros-args", "--params-file", str(s.params)]
        if self.namespace:
            cmd += ["-r", f"__ns:={self.namespace}"]
        for k, v in self.params[name].items():
            cmd += ["-p", f"{k}:={json.dumps(v) if isinstance(v, (bool, str)) else repr(v)}"]
        if not self.restarts.get(name):  # the launcher configures and activates them (``fly``); a
            cmd += ["-p", "autostart:=false"]  # node restarted mid-flight activates itself
        return cmd

    def start_node(self, name: str, *, gated: bool = False) -> None:
        """Start the node's process. ``gated``: it imports its modules, then waits for ``release``
        before it creates any ROS node (``f16_nodes.node_util.START_GATE_ENV``), so a flight can
        start its processes while it looks for another flight in the domain."""
        from f16_nodes.node_util import START_GATE_ENV

        (self.out / "logs").mkdir(parents=True, exist_ok=True)
        k = self.restarts.get(name, 0)
        log = open(self.out / "logs" / (f"{name}.log" if not k else f"{name}.{k}.log"), "w")
        self.procs[name] = subprocess.Popen(
            self.command(name),
            env=dict(self.env, **{START_GATE_ENV: "1"}) if gated else self.env,
            stdin=subprocess.PIPE if gated else subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
            preexec_fn=_die_with_parent,
        )

    def start(self) -> None:
        """Start every node's process, gated (``start_node``): no ROS node exists until ``release``."""
        if self.bag.exists():
            import shutil

            shutil.rmtree(self.bag)
        from f16_bringup.shm_clean import clean_stale_segments

        self.stale_shm_removed = clean_stale_segments()   # left by killed Fast DDS processes
        for name in self.specs:
            self.start_node(name, gated=True)

    def _open_gates(self, word: bytes) -> None:
        for p in self.procs.values():
            if p.stdin is not None and not p.stdin.closed:
                try:
                    p.stdin.write(word)
                    p.stdin.close()
                except OSError:                   # (BrokenPipeError: the process has ended)
                    pass

    def release(self) -> None:
        """Let the gated processes create their nodes."""
        self._open_gates(b"go\n")

    def abandon(self, timeout_s: float = 15.0) -> None:
        """End the gated processes before any of them created a node (the flight is refused)."""
        self._open_gates(b"")
        _wait_or_kill(list(self.procs.values()), timeout_s)

    def kill(self, name: str, sig: int = signal.SIGKILL) -> None:
        self.procs[name].send_signal(sig)
        self.procs[name].wait(timeout=10)

    def restart(self, name: str) -> None:
        self.restarts[name] = self.restarts.get(name, 0) + 1
        self.start_node(name)

    def exited(self) -> dict[str, int]:
        return {n: p.returncode for n, p in self.procs.items() if p.poll() is not None}

    def stop(self, timeout_s: float = 15.0) -> dict[str, int]:
        """SIGINT every node (the recorder last), wait, kill what is left; the exit codes."""
        for group in (("scenario", "controller", "estimator", "plant"), ("recorder",)):
            live = [self.procs[n] for n in group if n in self.procs and self.procs[n].poll() is None]
            for p in live:
                p.send_signal(signal.SIGINT)
            _wait_or_kill(live, timeout_s)
        return {n: p.returncode for n, p in self.procs.items()}

    def log_tail(self, name: str, n: int = 15) -> str:
        k = self.restarts.get(name, 0)
        f = self.out / "logs" / (f"{name}.log" if not k else f"{name}.{k}.log")
        return "\n".join(f.read_text(errors="replace").splitlines()[-n:]) if f.exists() else ""

    def published(self) -> dict[str, int]:
        """Messages per topic published by the nodes (sum over nodes and restarts)."""
        tot: dict[str, int] = {}
        for f in (self.out / "counts").glob("*.json"):
            if f.stem in ("recorder", "plant_timing"):
                continue
            for k, v in json.loads(f.read_text()).items():
                tot[k] = tot.get(k, 0) + v
        return tot


# wall time the launcher listens for another flight before it starts its own: longer than one
# period of Fast DDS's participant announcements (3 s by default), so a flight whose answer to
# our first announcements is lost is still heard once. At 3.0 s a second flight in a busy domain
# was let through once (fresh-clone CI, 2026-12-17).
DISCOVERY_S = 4.0
#                     (stops at the first one found; 1 s missed a running flight on a loaded machine)


class FlightConflictError(ValueError):
    """Another flight already runs in the chosen domain and namespace."""


class FlightMonitor:
    """A small node in the launcher's process: flight time from the frame ticks (for progress)."""

    def __init__(self, domain_id: int, namespace: str = ""):
        import rclpy
        from f16_nodes.node_util import LATCHED_QOS, network_safe_env, relative
        from f16_nodes.topics import FRAME, TRIM, msg_class, ns_of, values_of

        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        network_safe_env()
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        self.node = rclpy.create_node("sil_monitor", context=self.ctx, namespace=namespace or None)
        self.t_s, self.duration_s, self.warm = -1.0, None, 0.0

        def on_trim(m):
            d = values_of(m)
            self.duration_s, self.warm = d["duration_s"], d["warmup_s"]

        self.node.create_subscription(msg_class(TRIM), relative(TRIM), on_trim, LATCHED_QOS)
        self.node.create_subscription(
            msg_class(FRAME),
            relative(FRAME),
            lambda m: setattr(self, "t_s", ns_of(m.header.stamp) * 1e-9 - self.warm),
            10,
        )
        from rclpy.executors import SingleThreadedExecutor

        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)

    def spin(self, timeout_s: float) -> None:
        self.ex.spin_once(timeout_sec=timeout_s)

    def flight_in_progress(self, discovery_s: float = DISCOVERY_S) -> str:
        """After ``discovery_s`` of discovery: '' or who already flies in this domain and
        namespace (a node publishing its /plant/frame or /clock)."""
        from f16_nodes.node_util import relative
        from f16_nodes.topics import CLOCK, FRAME

        end = time.monotonic() + discovery_s
        while time.monotonic() < end:
            self.spin(0.05)
            for topic in (FRAME, CLOCK):
                pubs = self.node.get_publishers_info_by_topic(relative(topic))
                if pubs:
                    return f"{pubs[0].node_namespace.rstrip('/')}/{pubs[0].node_name} publishes {topic}"
        return ""

    def close(self) -> None:
        import rclpy

        self.ex.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        if self.ctx.ok():
            rclpy.shutdown(context=self.ctx)


def fly(launch: SilLaunch, *, timeout_s: float = 900.0, progress: bool = True, hook=None) -> dict:
    """Start the graph, wait for the end of the flight (the plant exits), stop it; returns
    {'wall_s': flight wall time, 'exit': codes, 'error': text or ''}."""
    from tqdm import tqdm

    mon = FlightMonitor(launch.domain_id, launch.namespace)
    launch.start()      # the processes import (about 5 s on 2 cores) while the domain is searched
    busy = mon.flight_in_progress()
    if busy:
        mon.close()
        launch.abandon()                    # before any of them created a node
        raise FlightConflictError(
            f"domain {launch.domain_id}, namespace '{launch.namespace or '/'}' already has a flight "
            f"({busy}); choose another --domain-id or --namespace"
        )
    from f16_bringup.lifecycle import BringupError, LifecycleBringup

    launch.release()
    bringup = LifecycleBringup(mon.node, list(launch.specs))
    bar = tqdm(
        total=None,
        unit="sim s",
        desc=f"SIL {launch.scenario}",
        disable=not progress,
        bar_format="{desc}: {n:.1f}/{total} sim s [{elapsed}<{remaining}] {postfix}",
    )
    t0, t_start, error = time.monotonic(), None, ""
    try:
        while True:
            mon.spin(0.05)
            try:
                bringup.poll()
            except BringupError as e:
                error = f"{e}:\n{launch.log_tail(e.node)}" if e.node in launch.specs else str(e)
                break
            if mon.duration_s is not None and bar.total is None:
                bar.total = mon.duration_s
            if mon.t_s >= 0:
                t_start = t_start or time.monotonic()
                bar.n = max(0.0, mon.t_s)
                bar.refresh()
            if hook is not None:
                hook(launch, mon)
            ex = launch.exited()
            if "plant" in ex:
                if ex["plant"] != 0:
                    error = f"plant exited with {ex['plant']}:\n{launch.log_tail('plant')}"
                break
            bad = {n: c for n, c in ex.items() if n != "plant" and not (c == -signal.SIGKILL and hook)}
            if bad:
                n = next(iter(bad))
                error = f"{n} exited with {bad[n]} before the end of the flight:\n{launch.log_tail(n)}"
                break
            if time.monotonic() - t0 > timeout_s:
                error = f"no end of flight after {timeout_s} s of wall time (flight time {mon.t_s:.2f} s)"
                break
    finally:
        t_end = time.monotonic()
        bar.close()
        mon.close()
        time.sleep(0.5)  # the last messages reach the recorder
        codes = launch.stop()
    return {"wall_s": t_end - (t_start or t0), "exit": codes, "error": error}


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="f16-sil", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "scenario",
        nargs="?",
        default="sil_default",
        help="shipped scenario name or file (default: %(default)s)",
    )
    ap.add_argument("--out", type=Path, default=None, help="output directory (default: out/sil/<scenario>)")
    ap.add_argument(
        "--mode",
        choices=("lockstep", "realtime"),
        default="lockstep",
        help="plant timing (default: %(default)s)",
    )
    ap.add_argument(
        "--sensor-qos",
        choices=("reliable", "best_effort"),
        default="reliable",
        help="QoS of the /sensors/* streams; best_effort (the sensor-data profile) in realtime mode only "
        "(default: %(default)s)",
    )
    ap.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID 1..101 (default: random)")
    ap.add_argument(
        "--namespace",
        default="",
        help="ROS namespace of the whole graph, /clock included (default: the root); two flights "
        "under two namespaces share a domain without mixing",
    )
    ap.add_argument(
        "--bringup", type=Path, default=None,
        help="bring-up description (default: f16_bringup's config/bringup.yaml)"
    )
    ap.add_argument("--schedule", type=Path, default=None, help="gain schedule YAML for the controller")
    ap.add_argument("--no-record", action="store_true", help="no recorder, no bag, no report (for timing)")
    ap.add_argument("--no-pin", action="store_true",
                    help="real-time mode: leave every node on any CPU (default: the plant and the recorder "
                    "on one CPU, the flight computer's nodes on the others)")
    ap.add_argument(
        "--timeout-s", type=float, default=900.0, help="wall-time limit of the flight (default: %(default)s)"
    )
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def _preflight(sc, schedule: Path | None) -> None:
    """Refuse, before any node starts, what a node would refuse later: a gain schedule that does
    not load and an initial condition the aircraft cannot trim (InputError, exit 2)."""
    from f16_fcs.schedule import DEFAULT_SCHEDULE, load_schedule
    from f16_plant.params import nominal
    from f16_plant.trim import trim

    load_schedule(schedule or DEFAULT_SCHEDULE)
    trim(nominal().with_weight_factor(sc.weight_factor).with_xcg(sc.xcg), altitude_m=sc.altitude_m,
         airspeed_mps=sc.airspeed_mps, gamma_rad=sc.gamma_rad)


@cli_entry("f16-sil")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from f16_sim.scenario import ScenarioError, load_scenario

    try:
        if not (math.isfinite(args.timeout_s) and args.timeout_s > 0):
            raise ValueError(f"--timeout-s must be a positive number of seconds, got {args.timeout_s}")
        sc = load_scenario(args.scenario)
        _preflight(sc, args.schedule)
        params = {"controller": {"schedule_file": str(args.schedule.resolve())}} if args.schedule else {}
        launch = SilLaunch(
            args.scenario,
            args.out or Path("out/sil") / sc.name,
            domain_id=args.domain_id,
            mode=args.mode,
            record=not args.no_record,
            bringup=args.bringup,
            params=params,
            namespace=args.namespace,
            sensor_qos=args.sensor_qos,
            pin=not args.no_pin,
        )
    except (ScenarioError, ValueError) as e:
        print(f"f16-sil: {e}", file=sys.stderr)
        return 2
    print(
        f"f16-sil: {sc.name} ({sc.description}); {len(launch.specs)} processes, domain {launch.domain_id}, "
        f"{args.mode}; output {launch.out}/"
    )
    try:
        res = fly(launch, timeout_s=args.timeout_s, progress=not args.quiet)
    except FlightConflictError as e:
        print(f"f16-sil: {e}", file=sys.stderr)
        return 2
    if res["error"]:
        print(f"f16-sil: {res['error']}", file=sys.stderr)
        return 1
    rtf = sc.duration_s / res["wall_s"]
    print(
        f"flight done: {sc.duration_s:.1f} s sim in {res['wall_s']:.1f} s wall (real-time factor {rtf:.2f})"
    )
    if args.no_record:
        return 0
    from f16_bringup.report import write_report

    stats_file = launch.out / "counts" / "plant_timing.json"
    plant_stats = json.loads(stats_file.read_text()) if stats_file.exists() else None
    summary = write_report(launch.bag, sc, launch.out, published=launch.published(), wall_s=res["wall_s"],
                           plant_stats=plant_stats)
    print(summary["text"])
    for p in summary["problems"]:
        print(f"f16-sil: {p}", file=sys.stderr)
    return 0 if summary["counts_match"] and not summary["problems"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
