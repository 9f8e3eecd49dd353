"""Repository-wide architecture rules (architecture.md): pure cores in src/, thin ROS nodes in
the ROS packages under ros_ws/src, one-way dependencies, units only in f16_plant.units."""

import re
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
CORES = ("f16_plant", "f16_design", "f16_fcs", "f16_estimator", "f16_sim")


ROS_IMPORTS = {
    "rclpy",
    "f16_interfaces",
    "nav_msgs",
    "sensor_msgs",
    "std_msgs",
    "rosgraph_msgs",
    "diagnostic_msgs",
    "rcl_interfaces",
    "builtin_interfaces",
    "lifecycle_msgs",
    "geometry_msgs",
    "rosbags",
}


def sources(pkg):
    """The modules of the core ``pkg``."""
    return sorted((SRC / pkg / pkg).rglob("*.py"))


def imports(path):
    return set(re.findall(r"^\s*(?:import|from)\s+([a-zA-Z_][\w]*)", path.read_text(), re.M))


ROS_WS = SRC.parent / "ros_ws" / "src"
NODES = ROS_WS / "f16_nodes" / "f16_nodes"


def test_cores_never_import_rclpy():
    """The cores import no ROS module and declare none (the target layout, architecture.md):
    the ROS code lives in the ROS packages under ros_ws/src, and no core has a ``ros`` package."""
    bad = [str(p) for pkg in CORES for p in sources(pkg) if imports(p) & ROS_IMPORTS]
    assert bad == []
    assert not [str(d) for pkg in CORES for d in (SRC / pkg / pkg).rglob("ros") if d.is_dir()]
    for pkg in CORES:
        xml = (SRC / pkg / "package.xml").read_text()
        declared = set(re.findall(r"<(?:exec_)?depend>\s*([\w\-]+)\s*</", xml))
        assert not declared & ROS_IMPORTS, (pkg, declared & ROS_IMPORTS)
    assert len(list(NODES.glob("*_node.py"))) == 4                      # the nodes exist


def test_rclpy_only_in_node_modules():
    """In the nodes package only the node modules and the node helpers import rclpy; the topic
    contract and the fault-injection parser stay plain Python (plus message types)."""
    ros_modules = sorted(NODES.glob("*.py"))
    with_rclpy = {p.name for p in ros_modules if "rclpy" in imports(p)}
    assert with_rclpy <= {
        "plant_node.py",
        "estimator_node.py",
        "controller_node.py",
        "scenario_node.py",
        "node_util.py",
    }, with_rclpy
    assert {"topics.py", "injection.py"} <= {p.name for p in ros_modules} - with_rclpy


THIN_NODE_LINES = 150   # the requirement (issue 13 / the issue that split the nodes: "about 150")


@pytest.mark.parametrize("name", ["plant_node", "controller_node", "estimator_node", "scenario_node"])
def test_ros_nodes_stay_thin(name):
    """Node adapters stay thin: at most 150 code lines after the imports (measured: plant 150,
    controller 138, estimator 71, scenario 63); the logic lives in the cores (the sensor link,
    the command ledger, the mode logic) and the shared node base (``FrameNode``)."""
    import ast

    text = (NODES / f"{name}.py").read_text()
    tree = ast.parse(text)
    end = max(n.end_lineno for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom)))
    body = text.splitlines()[end:]                      # after the imports
    code = [ln for ln in body if ln.strip() and not ln.strip().startswith("#")]
    assert len(code) <= THIN_NODE_LINES, (name, len(code))


def test_dependencies_point_one_way():
    """f16_design -> f16_fcs (the law and the schedule contract) and f16_plant; f16_fcs ->
    f16_plant only for the sensor-sample contract; f16_estimator -> f16_plant (aero database,
    sensor sample); f16_sim -> the flight cores, and f16_design for the campaigns' linear
    criteria (the flown schedule on the dispersed aircraft); f16_plant -> nothing of ours."""
    allowed = {
        "f16_plant": {"f16_plant"},
        "f16_fcs": {"f16_fcs", "f16_plant"},
        "f16_design": {"f16_design", "f16_fcs", "f16_plant"},
        "f16_estimator": {"f16_estimator", "f16_plant"},
        "f16_sim": {"f16_sim", "f16_plant", "f16_fcs", "f16_estimator", "f16_design"},
    }
    for pkg in CORES:
        for p in sources(pkg):
            ours = {m for m in imports(p) if m.startswith("f16_")}
            assert ours <= allowed[pkg], (p, ours - allowed[pkg])


def test_no_bare_unit_factors_outside_units_py():
    pattern = re.compile(r"0\.3048|0\.5144|57\.29|4\.448|14\.59|0\.45359|47\.88|0\.01745")
    bad = [
        str(p)
        for pkg in CORES
        for p in sources(pkg)
        if p.name != "units.py" and pattern.search(p.read_text())
    ]
    assert bad == []


def test_readme_topic_table_is_the_topic_contract():
    import pytest

    pytest.importorskip("rclpy")
    from f16_nodes.topics import topic_table_markdown

    assert topic_table_markdown() in (SRC.parent / "README.md").read_text()


def test_the_topic_table_names_the_qos_the_nodes_use():
    """Issue 12 (item 7): the QoS the table documents is the nodes' profile (reliability,
    durability, depth), for the streams, the latched trim and the best-effort sensor option."""
    import pytest

    pytest.importorskip("rclpy")
    from f16_nodes import node_util as nu
    from f16_plant.topic_contract import LATCHED_QOS_TEXT, SENSOR_QOS_TEXT, STREAM_QOS_TEXT

    def text(q) -> str:
        words = [x.name.lower().replace("_", " ") for x in (q.reliability, q.durability)]
        return f"{words[0]}, {words[1]}, depth {q.depth}"

    assert STREAM_QOS_TEXT == text(nu.STREAM_QOS)
    assert LATCHED_QOS_TEXT == text(nu.LATCHED_QOS) + " (latched)"
    assert SENSOR_QOS_TEXT.endswith("best_effort: " + text(nu.SENSOR_BEST_EFFORT_QOS))
    assert nu.SENSOR_QOS_CHOICES["reliable"] is nu.STREAM_QOS


ROSDEP_KEYS = {  # import name -> the rosdep key a package.xml declares for it
    "numpy": "python3-numpy", "scipy": "python3-scipy", "yaml": "python3-yaml",
    "matplotlib": "python3-matplotlib", "numba": "python3-numba", "tqdm": "python3-tqdm",
    "control": "python3-control", "rosbags": "python3-rosbags-pip", "threadpoolctl": "python3-threadpoolctl",
    "pydantic": "python3-pydantic", "dask": "python3-dask", "distributed": "python3-distributed",
    "pyarrow": "python3-pyarrow-pip",
}


def test_every_package_declares_what_its_code_imports():
    """Each package's package.xml has an exec_depend for every third-party or ROS module its
    (non-test) code imports (issue 12: std_msgs, tqdm, sensor_msgs, numpy, rosbags were missing),
    so ``rosdep install`` and ``colcon build`` on a normal ROS 2 machine get everything."""
    pkgs = [SRC / p for p in CORES] + [ROS_WS / "f16_bringup", ROS_WS / "f16_nodes"]
    missing = {}
    for pkg in pkgs:
        xml = (pkg / "package.xml").read_text()
        declared = set(re.findall(r"<(?:exec_)?depend>\s*([\w\-]+)\s*</", xml))
        need = set()
        for p in (pkg / pkg.name).rglob("*.py"):
            for m in imports(p):
                if m in ROSDEP_KEYS:
                    need.add(ROSDEP_KEYS[m])
                elif m in ROS_IMPORTS or (m.startswith("f16_") and m != pkg.name):
                    need.add(m)
        if need - declared:
            missing[pkg.name] = sorted(need - declared)
    assert missing == {}


# the offline libraries the flight graph does not need: python-control (with scipy.signal and
# matplotlib, about 2.4 s of import each time a process starts, measured 2026-12-23), and the
# trim's optimiser until a trim runs (scipy.optimize: 0.6-1.1 s of each node's start-up, median
# of five imports 2026-12-24: 2.1-2.4 s with it, 1.4-1.8 s without)
OFFLINE_ONLY = ("control", "matplotlib", "scipy.signal", "dask", "scipy.optimize")
GRAPH_MODULES = ("f16_nodes.plant_node", "f16_nodes.controller_node", "f16_nodes.estimator_node",
                 "f16_nodes.scenario_node", "f16_bringup.recorder_node", "f16_bringup.launcher")


def test_the_graph_processes_start_without_the_offline_libraries():
    """Each of the five node processes and the launcher imports ``f16_plant``; it used to import
    python-control through ``f16_plant.linearize`` (4.0 -> 1.8 s of import per node process on
    the 2026-12-23 machine, five of them per flight on two cores). The offline libraries load
    only where they are used."""
    import subprocess
    import sys

    pytest.importorskip("rclpy")
    code = ("import importlib, sys\n"
            f"for m in {GRAPH_MODULES!r}:\n"
            "    importlib.import_module(m)\n"
            f"print(sorted(k for k in {OFFLINE_ONLY!r} if k in sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip() == "[]", out.stdout


def console_scripts() -> list[tuple[str, str]]:
    """(command, module) of every ``console_scripts`` entry point the packages' setup.py declare."""
    root = SRC.parent
    out = []
    for setup in sorted([*SRC.glob("*/setup.py"), *(root / "ros_ws" / "src").glob("*/setup.py")]):
        out += re.findall(r'"(f16-[a-z0-9-]+) = ([a-z0-9_.]+):main"', setup.read_text())
    return out


def test_every_command_answers_help_without_the_offline_libraries():
    """``--help`` exits 0 on every command and loads neither python-control, matplotlib,
    scipy.signal nor Dask (``f16-design`` and ``f16-clear`` loaded python-control through the
    package ``__init__`` and the design config before parsing: 5.2-5.7 s against 1.7-2.1 s
    without, on the 2026-12-24 machine). Wall time is not asserted; what is loaded is."""
    import subprocess
    import sys

    scripts = console_scripts()
    assert {"f16-design", "f16-clear", "f16-scenario", "f16-sweep", "f16-sil"} <= {c for c, _ in scripts}
    code = ("import contextlib, importlib, importlib.util, io, sys\n"
            f"for cmd, mod in {scripts!r}:\n"
            "    if mod.startswith('f16_bringup') and importlib.util.find_spec('rclpy') is None:\n"
            "        continue\n"
            "    with contextlib.redirect_stdout(io.StringIO()):\n"
            "        try:\n"
            "            importlib.import_module(mod).main(['--help'])\n"
            "            rc = 'no exit'\n"
            "        except SystemExit as e:\n"
            "            rc = e.code\n"
            f"    print(cmd, rc, sorted(k for k in {OFFLINE_ONLY!r} if k in sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.strip().splitlines()
    assert len(lines) >= len(scripts) - 1, out.stdout
    for line in lines:
        assert line.endswith(" 0 []"), line
