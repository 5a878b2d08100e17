"""Every analysis through Python and through the program: the dict each function returns is the
document the command's --json prints, key for key and number for number (one builder serves
both), on the bundled arms."""

import json

import pytest

from conftest import cli_json, run_program

SAINSMART = "robots/sainsmart_s5.json"
SO101 = "robots/so101.json"
SO101_12V = "robots/so101_12v.json"
OMX = "robots/open_manipulator_x.json"
IPN = "robots/ipn_anthropomorphic_4dof.json"
TABLE8_ROW1 = "robots/tasks/cardoso_table8_link2.json"
TABLE8_ROW2 = "robots/tasks/cardoso_table8_link3.json"
PICK_PLACE = "robots/tasks/sainsmart_pick_place.json"
SO101_12V_LIFT = "robots/tasks/so101_12v_lift_hold_lower.json"
SO101_PICK_PLACE = "robots/tasks/so101_pick_place.json"

# (name, function, positional arguments, keywords, the program's arguments)
CASES = [
    ("payload paper", "payload", (SAINSMART, TABLE8_ROW1), {"method": "paper"},
     ["payload", SAINSMART, TABLE8_ROW1, "--method", "paper"]),
    ("payload increment cumulative", "payload", (SAINSMART, TABLE8_ROW2),
     {"method": "increment", "reading": "cumulative"},
     ["payload", SAINSMART, TABLE8_ROW2, "--method", "increment", "--reading", "cumulative"]),
    ("payload exact, wired 12 V", "payload", (SO101_12V, SO101_12V_LIFT), {},
     ["payload", SO101_12V, SO101_12V_LIFT]),
    ("payload exact, stretched", "payload", (SAINSMART, PICK_PLACE), {"time_scale": 1.5},
     ["payload", SAINSMART, PICK_PLACE, "--time-scale", "1.5"]),
    ("payload optimize", "payload", (SAINSMART, PICK_PLACE),
     {"method": "optimize", "scales": [0.5, 1, 2], "for_payload": "100 g"},
     ["payload", SAINSMART, PICK_PLACE, "--method", "optimize", "--scales", "0.5,1,2",
      "--for-payload", "100 g"]),
    ("payload's utilization at a payload", "payload", (SO101, SO101_PICK_PLACE),
     {"payload": "250 g"}, ["payload", SO101, SO101_PICK_PLACE, "--payload", "250 g"]),
    ("size", "size", (SAINSMART, PICK_PLACE), {}, ["size", SAINSMART, PICK_PLACE]),
    ("size with a payload", "size", (SO101, SO101_PICK_PLACE), {"payload": 0.25},
     ["size", SO101, SO101_PICK_PLACE, "--payload", "0.25"]),
    ("power with a payload", "power", (SO101, SO101_PICK_PLACE), {"payload": "250 g"},
     ["power", SO101, SO101_PICK_PLACE, "--payload", "250 g"]),
    ("size margin", "size", (SO101_12V, SO101_12V_LIFT), {"objective": "margin"},
     ["size", SO101_12V, SO101_12V_LIFT, "--objective", "margin"]),
    ("power", "power", (OMX, "robots/tasks/open_manipulator_x_battery.json"), {},
     ["power", OMX, "robots/tasks/open_manipulator_x_battery.json"]),
    ("power optimal timing", "power", (SAINSMART, PICK_PLACE), {"timing": "optimal", "grid": 200},
     ["power", SAINSMART, PICK_PLACE, "--timing", "optimal", "--grid", "200"]),
    ("thermal", "thermal", (SO101_12V, SO101_12V_LIFT), {},
     ["thermal", SO101_12V, SO101_12V_LIFT]),
    ("thermal, cycles and payload", "thermal", (SO101_12V, SO101_12V_LIFT),
     {"cycles": 50, "payload": "120 g"},
     ["thermal", SO101_12V, SO101_12V_LIFT, "--cycles", "50", "--payload", "120 g"]),
    ("thermal fit", "thermal_fit", ("tests/data/thermal/sts3215_hold.csv", "STS3215-C018"), {},
     ["thermal", "--fit", "tests/data/thermal/sts3215_hold.csv", "--actuator", "STS3215-C018"]),
    ("timing", "timing", (SAINSMART, PICK_PLACE), {}, ["timing", SAINSMART, PICK_PLACE]),
    ("timing with a payload", "timing", (SO101, "robots/tasks/so101_fast_transfer.json"),
     {"payload": 0.1, "grid": 400},
     ["timing", SO101, "robots/tasks/so101_fast_transfer.json", "--payload", "0.1", "--grid",
      "400"]),
    ("spec", "spec", (SO101,), {}, ["spec", SO101]),
    ("spec at a pose with a task", "spec", (SAINSMART,),
     {"q": "0,30 deg,90 deg,0", "task": PICK_PLACE, "poses": 3000},
     ["spec", SAINSMART, "--q", "0,30 deg,90 deg,0", "--task", PICK_PLACE, "--poses", "3000"]),
    ("spec of an MJCF arm", "spec", ("robots/mjcf/so_arm100.xml",), {"poses": 2000},
     ["spec", "robots/mjcf/so_arm100.xml", "--poses", "2000"]),
    ("dynamics", "dynamics", (SAINSMART,),
     {"q": [0, 0, 90, 0], "qd": [10, 0, 20, 0], "payload": 0.2, "deg": True},
     ["--deg", "dynamics", SAINSMART, "--q", "0,0,90,0", "--qd", "10,0,20,0", "--payload",
      "0.2"]),
    ("dynamics with a payload's place", "dynamics", (SO101,),
     {"q": [0.1, -0.5, 0.7, 0.2, 0], "qdd": [1, 1, 1, 1, 1], "payload": "150 g",
      "payload_com": "0,0,30 mm"},
     ["dynamics", SO101, "--q", "0.1,-0.5,0.7,0.2,0", "--qdd", "1,1,1,1,1", "--payload",
      "150 g", "--payload-com", "0,0,30 mm"]),
    ("trajectory", "trajectory", (TABLE8_ROW1,), {}, ["trajectory", TABLE8_ROW1]),
    ("validate", "validate", (["robots/so101.json", PICK_PLACE, "robots/actuators.json"],), {},
     ["validate", "robots/so101.json", PICK_PLACE, "robots/actuators.json"]),
    ("validate a task against a robot, strictly", "validate", (TABLE8_ROW1,),
     {"robot": SAINSMART, "strict": True},
     ["validate", TABLE8_ROW1, "--robot", SAINSMART, "--strict"]),
    ("fk with frames", "fk", (SAINSMART,), {"q": [30, 45, 150, 0], "deg": True, "frames": True},
     ["--deg", "fk", SAINSMART, "--q", "30,45,150,0", "--frames"]),
    ("fk of a URDF chain", "fk", ("robots/urdf/so101_new_calib.urdf",),
     {"q": "0.1,0.2,0.3,0.4,0.5,0"},
     ["fk", "robots/urdf/so101_new_calib.urdf", "--q", "0.1,0.2,0.3,0.4,0.5,0"]),
    ("jacobian with rates and a twist", "jacobian", (SAINSMART,),
     {"q": [0, 30, 60, 0], "deg": True, "qd": [10, 0, 0, 0], "twist": "5 cm/s,0,0"},
     ["--deg", "jacobian", SAINSMART, "--q", "0,30,60,0", "--qd", "10,0,0,0", "--twist",
      "5 cm/s,0,0"]),
    ("jacobian in the tool frame", "jacobian", (SO101,), {"q": [0.1] * 5, "frame": "tool"},
     ["jacobian", SO101, "--q", "0.1,0.1,0.1,0.1,0.1", "--frame", "tool"]),
    ("ik", "ik", (SAINSMART,), {"xyz": [10, 5, 20], "units": "cm"},
     ["ik", SAINSMART, "--xyz", "10,5,20", "--units", "cm"]),
    ("ik with a wrist pitch", "ik", (IPN,), {"xyz": "0.36,0.11,0.17", "pitch": "30 deg"},
     ["ik", IPN, "--xyz", "0.36,0.11,0.17", "--pitch", "30 deg"]),
    ("accuracy", "accuracy", (SAINSMART,), {"q": [30, 45, 150, 0], "resolution": 1, "deg": True},
     ["--deg", "accuracy", SAINSMART, "--q", "30,45,150,0", "--resolution", "1"]),
    ("simulate", "simulate", (IPN,), {"torque": [0.1, 0.3, 0.1, 0.2], "duration": 5, "dt": 1},
     ["simulate", IPN, "--torque", "0.1,0.3,0.1,0.2", "--duration", "5", "--dt", "1"]),
    ("simulate with rk4 from a pose", "simulate", (SAINSMART,),
     {"torque": "0,0.5 N*m,0,0", "q0": [0, 0.3, 1.2, 0], "integrator": "rk4", "duration": "0.2 s",
      "step": "1 ms", "stop_at_limits": True},
     ["simulate", SAINSMART, "--torque", "0,0.5 N*m,0,0", "--q0", "0,0.3,1.2,0", "--integrator",
      "rk4", "--duration", "0.2 s", "--step", "1 ms", "--stop-at-limits"]),
    ("trajectory with a robot", "trajectory", (PICK_PLACE, SAINSMART), {"time_scale": 2},
     ["trajectory", PICK_PLACE, "--robot", SAINSMART, "--time-scale", "2"]),
    ("replay under BAM's m6", "replay",
     (["robots/bench_logs/xl330/2026-01-15_10h28m17.json",
       "robots/bench_logs/xl330/2026-01-15_10h29m47.json"], "XL330-M288"),
     {"model": "robots/bam/xl330/m6.json", "vin": "logged"},
     ["replay", "robots/bench_logs/xl330/2026-01-15_10h28m17.json",
      "robots/bench_logs/xl330/2026-01-15_10h29m47.json", "--actuator", "XL330-M288",
      "--catalog", "robots/actuators.json", "--model", "robots/bam/xl330/m6.json", "--vin",
      "logged"]),
    ("accuracy with its sag", "accuracy", (SO101,), {"q": [0, 0, 0, 0, 0], "payload": "200 g"},
     ["accuracy", SO101, "--q", "0,0,0,0,0", "--payload", "200 g"]),
]


@pytest.mark.parametrize("name,function,args,kwargs,cli", CASES, ids=[c[0] for c in CASES])
def test_each_analysis_is_its_commands_json(armcap, name, function, args, kwargs, cli):
    assert getattr(armcap, function)(*args, **kwargs) == cli_json(*cli)


def test_robot_and_task_objects_answer_as_their_paths(armcap):
    robot = armcap.load_robot(SAINSMART)
    task = armcap.load_task(PICK_PLACE, robot)
    assert armcap.payload(robot, task) == armcap.payload(SAINSMART, PICK_PLACE)
    assert armcap.timing(robot, task) == cli_json("timing", SAINSMART, PICK_PLACE)


def test_workspace_is_its_commands_json_but_for_the_time_taken(armcap):
    ours = armcap.workspace(IPN, samples=10)
    theirs = cli_json("workspace", IPN, "--samples", "10")
    assert ours.pop("seconds") > 0 and theirs.pop("seconds") > 0
    assert ours == theirs
    ours = armcap.workspace(IPN, random=5000, seed=7)
    theirs = cli_json("workspace", IPN, "--random", "5000", "--seed", "7")
    ours.pop("seconds"), theirs.pop("seconds")
    assert ours == theirs


def test_files_written_are_the_programs(armcap, tmp_path):
    armcap.trajectory(TABLE8_ROW1, out=tmp_path / "py.csv")
    cli_json("trajectory", TABLE8_ROW1, "--out", tmp_path / "cli.csv")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    armcap.timing(SAINSMART, PICK_PLACE, out=str(tmp_path / "py_timing.csv"))
    cli_json("timing", SAINSMART, PICK_PLACE, "--out", tmp_path / "cli_timing.csv")
    assert (tmp_path / "py_timing.csv").read_bytes() == (tmp_path / "cli_timing.csv").read_bytes()
    armcap.thermal(SO101_12V, SO101_12V_LIFT, cycles=20, out=tmp_path / "py.csv",
                   svg=tmp_path / "py.svg")
    cli_json("thermal", SO101_12V, SO101_12V_LIFT, "--cycles", "20", "--out",
             tmp_path / "cli.csv", "--svg", tmp_path / "cli.svg")
    for ext in ("csv", "svg"):
        assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes()
    armcap.workspace(IPN, samples=6, out=[tmp_path / "py_ws.csv", tmp_path / "py_ws.svg"])
    cli_json("workspace", IPN, "--samples", "6", "--out", tmp_path / "cli_ws.csv", "--out",
             tmp_path / "cli_ws.svg")
    for ext in ("csv", "svg"):
        assert (tmp_path / f"py_ws.{ext}").read_bytes() == (tmp_path / f"cli_ws.{ext}").read_bytes()
    armcap.spec(SO101, poses=1000, markdown=tmp_path / "py.md")
    cli_json("spec", SO101, "--poses", "1000", "--markdown", tmp_path / "cli.md")
    assert (tmp_path / "py_workspace.svg").read_bytes() == \
        (tmp_path / "cli_workspace.svg").read_bytes()
    assert (tmp_path / "py.md").read_text().replace("py_workspace", "cli_workspace") == \
        (tmp_path / "cli.md").read_text()


def test_report_returns_report_json_and_writes_the_programs_folder(armcap, tmp_path):
    doc = armcap.report(SAINSMART, PICK_PLACE, tmp_path / "py")
    cli_json("report", SAINSMART, PICK_PLACE, "--out", tmp_path / "cli")
    assert doc == json.loads((tmp_path / "py" / "report.json").read_text())
    names = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "py").iterdir())
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_sweep_yields_the_programs_lines(armcap, tmp_path):
    spec = "robots/sweeps/sainsmart_servos.json"
    designs = list(armcap.sweep(spec, budget=300, shard="2/3", threads=2))
    out = tmp_path / "shard.jsonl"
    assert run_program("sweep", spec, "--budget", "300", "--shard", "2/3", "--out", out) == 0
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    assert designs == lines and len(designs) > 50
    assert len(armcap.sweep(spec, budget=300, shard="2/3")) == len(lines)
    # One thread or many, a block at a time or the whole run: the same designs in the same order.
    assert list(armcap.sweep(spec, budget=300, shard="2/3", threads=1)) == designs
    front = armcap.pareto([out], objectives="payload,mass")
    assert front == cli_json("pareto", out, "--objectives", "payload,mass")
    assert armcap.pareto(out, group_by="time_scale", all=True) == \
        cli_json("pareto", out, "--group-by", "time_scale", "--all")


def test_a_sweep_left_half_read_stops_cleanly(armcap):
    designs = armcap.sweep("robots/sweeps/sainsmart_servos.json", budget=2000)
    first = [next(designs) for _ in range(3)]
    assert [d["index"] for d in first] == sorted(d["index"] for d in first)
    del designs  # its threads end with it
