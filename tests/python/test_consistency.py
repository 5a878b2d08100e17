"""One question, one answer: each question a user can ask armcap is asked of every command that
answers it, on every bundled robot with every bundled task (both SO-101 voltages), and the
answers are compared. Each tolerance says why it is not zero."""

import json
import pathlib

import pytest

from conftest import ROBOTS, TASKS

# 1e-6: the fastest timing reaches its limits within it (CONTRACT: max_utilization is 1 within
# 1e-6), and the payload exact method counts a torque that far above its limit as at it.
AT_LIMIT = 1e-6


def bundled_pairs():
    """(robot, task) for every bundled task: its own robot, and the SO-101's tasks on both
    voltages."""
    pairs = []
    for task in sorted(TASKS.glob("*.json")):
        robot = (TASKS / json.loads(task.read_text())["robot"]).resolve()
        robots = [robot]
        if robot.name == "so101.json":
            robots.append(ROBOTS / "so101_12v.json")
        pairs += [(str(r.relative_to(ROBOTS.parent)), str(task.relative_to(ROBOTS.parent)))
                  for r in robots]
    return pairs


PAIRS = bundled_pairs()
IDS = [f"{r.split('/')[-1]}+{t.split('/')[-1]}" for r, t in PAIRS]


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_the_fastest_timing_keeps_its_limits(armcap, robot, task):
    timing = armcap.timing(robot, task)
    # At every sample, by full inverse dynamics through the servos' friction: within the limits,
    # and on a motion limited by torque or speed, at them.
    assert timing["max_utilization"] <= 1.0 + AT_LIMIT


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_a_motion_timed_for_a_payload_carries_it(armcap, robot, task):
    timing = armcap.timing(robot, task)
    if abs(timing["max_utilization"] - 1.0) > AT_LIMIT or timing["max_utilization_at"]["limit"] != "torque":
        pytest.skip("the fastest timing is not limited by a torque: no payload limit to meet")
    payload = armcap.payload(robot, task, timing="optimal")
    # The same motion: the timing payload's duration is timing's own, to the bit.
    assert payload["duration_s"] == timing["duration_s"]
    # The payload its peak limits allow is the one it was timed for (the timing holds peak limits
    # only; a task checking RMS may be held lower by its continuous limit): timed to the limit
    # within 1e-6 of the torque, which moves the payload by 1e-6 of the torque over its effect
    # per kilogram, up to 1e-4 of the payload on the bundled arms.
    peak = payload["peak"]
    assert peak["payload_kg"] == pytest.approx(timing["payload_kg"], rel=1e-4, abs=1e-6)
    assert peak["least_kg"] <= peak["payload_kg"] * (1.0 + AT_LIMIT) + AT_LIMIT
    # Mass stepping judges each mass as exact does (within 1e-6 of a limit is at it), stepping
    # over the lighter masses that the timed motion's limits refuse: it lands on the last step of
    # its increment at or below the exact limit that governs.
    stepped = armcap.payload(robot, task, timing="optimal", method="increment")
    step, governing = stepped["increment_kg"], payload["payload_kg"]
    assert governing - step - AT_LIMIT <= stepped["payload_kg"]
    assert stepped["payload_kg"] <= governing * (1.0 + AT_LIMIT) + AT_LIMIT
    assert stepped["least_kg"] <= stepped["payload_kg"]
    # COBYLA on full evaluations, from zero payload beyond a limit too: the same limit within
    # the 1e-6 of a torque at its limit (as above, up to 1e-4 of the payload).
    optimized = armcap.payload(robot, task, timing="optimal", method="optimize")
    assert optimized["payload_kg"] == pytest.approx(governing, rel=1e-4, abs=1e-6)


ROBOT_FILES = sorted(str(p.relative_to(ROBOTS.parent)) for p in ROBOTS.glob("*.json")
                     if json.loads(p.read_text()).get("schema", "").startswith("armcap.robot"))


def hold_task(tmp_path, pose, com, robot):
    """A task holding `pose` still for a second with a point mass at `com` (payload frame)."""
    path = tmp_path / "hold.json"
    path.write_text(json.dumps({
        "schema": "armcap.task/1", "name": "hold the rated payload's worst pose",
        "robot": str((ROBOTS.parent / robot).resolve()),
        "trajectory": {"space": "joint", "profile": "cubic", "waypoints": [pose, pose],
                       "durations": [1.0], "samples_per_segment": 2},
        "payload": {"mass": 0.0, "com": com}}))
    return str(path)


@pytest.mark.parametrize("robot", ROBOT_FILES)
def test_the_rated_payload_is_what_a_hold_at_its_worst_pose_carries(armcap, tmp_path, robot):
    sheet = armcap.spec(robot)
    rated = sheet["payload"]["rated"]
    if rated["peak_kg"] is None:
        pytest.skip("no rated payload: " + sheet["payload"].get("gap", ""))
    task = hold_task(tmp_path, rated["worst_pose"], sheet["payload"]["payload_com"], robot)
    # The same servo torque at rest in both (BAM's smallest |τm| that holds): the hold carries
    # the rated payload, to the rounding of one balance (1e-9 relative).
    held = armcap.payload(robot, task)
    assert held["peak"]["payload_kg"] == pytest.approx(rated["peak_kg"], rel=1e-9)
    # With a task whose payload is that point mass, spec rates the same payload: the same
    # search over the same poses (1e-9: DIRECT and BOBYQA stop on the same iterates).
    with_task = armcap.spec(robot, task=task)
    assert with_task["payload"]["rated"]["peak_kg"] == pytest.approx(rated["peak_kg"], rel=1e-9)
    # The +z force at the rated pose holds the rated mass against gravity: g·m, to rounding
    # (where gravity is along -z: the lever bench's structure carries a vertical force).
    if sheet["force"]["max_N"] is not None and sheet["force"]["max_N"]["+z"] is not None:
        assert sheet["force"]["max_N"]["+z"] == pytest.approx(9.81 * rated["peak_kg"], rel=1e-9)


def task_variant(tmp_path, task, **changes):
    """The task file with its payload's mass (kg) or other top-level keys changed, its robot
    path kept pointing at the same file."""
    doc = json.loads((ROBOTS.parent / task).read_text())
    doc["robot"] = str((ROBOTS.parent / task).parent.joinpath(doc["robot"]).resolve())
    if "mass" in changes:
        doc.setdefault("payload", {})["mass"] = changes.pop("mass")
    doc.update(changes)
    path = tmp_path / pathlib.Path(task).name
    path.write_text(json.dumps(doc))
    return str(path)


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_the_servos_at_the_payload_limit_are_at_their_limit_in_size(armcap, tmp_path, robot, task):
    try:
        limit = armcap.payload(robot, task)
    except armcap.NoAnswer as e:
        pytest.skip(f"the task's own timing is beyond the arm: {e}")
    if limit["governs"] != "peak" or limit["limiting_joint"] is None:
        pytest.skip("the limit is not a peak torque's")
    limiting = limit["joints"][limit["limiting_joint"] - 1]
    if limiting["limit_source"] == "task":
        pytest.skip("the task sets the limit itself (its torque_limits), not the servo size judges")
    at_limit = task_variant(tmp_path, task, mass=limit["payload_kg"])
    sized = armcap.size(robot, at_limit)
    joint = sized["joints"][limit["limiting_joint"] - 1]
    # The robot's own servo carrying the payload limit: at its peak limit, within the exact
    # method's 1e-6 (a torque that far above its limit counts as at it) and the fixed point's
    # 1e-9 of the payload on a wired supply.
    assert joint["given_peak_utilization"] == pytest.approx(1.0, abs=2 * AT_LIMIT)
    # The same payload through the same motion in payload's own utilization table.
    assert max(j["peak_utilization"] for j in limit["joints"] if j["checked"]) == \
        pytest.approx(1.0, abs=2 * AT_LIMIT)


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_every_command_times_the_fastest_motion_alike(armcap, robot, task):
    timing = armcap.timing(robot, task)
    # One fastest timing, whichever command asks for it (--timing optimal): the same motion,
    # to the bit, as every command takes it from one function.
    duration = timing["duration_s"]
    assert armcap.payload(robot, task, timing="optimal")["duration_s"] == duration
    try:
        power = armcap.power(robot, task, timing="optimal")
    except armcap.InputError as e:
        pytest.skip(f"no power analysis of this arm: {e}")
    assert power["motion_s"] == duration
    rest = power["cycle_s"] - power["motion_s"]
    assert rest >= 0.0
    try:
        thermal = armcap.thermal(robot, task, timing="optimal")
    except armcap.InputError:
        thermal = None  # no servo of the arm gives thermal data
    if thermal is not None:
        assert thermal["motion_s"] == duration
        assert thermal["cycle_s"] == power["cycle_s"]


def volts(text):
    return float(str(text).split()[0])


def described_voltages():
    """Each servo family of the bundled catalog and the voltages its entries are described at."""
    families = {}
    for a in json.loads((ROBOTS / "actuators.json").read_text())["actuators"]:
        families.setdefault(a["name"].split("@")[0], []).append(volts(a["voltage"]))
    return families


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_size_judges_candidates_at_a_voltage_they_are_described_at(armcap, robot, task):
    supply = (json.loads((ROBOTS.parent / task).read_text()).get("supply")
              or json.loads((ROBOTS.parent / robot).read_text()).get("supply"))
    if not supply:
        pytest.skip("no supply: each candidate keeps its own voltage")
    voltage = volts(supply["voltage"])
    try:
        sized = armcap.size(robot, task)
    except armcap.NoAnswer as e:
        pytest.skip(f"nothing fits: {e}")
    families = described_voltages()
    for joint in sized["joints"]:
        described = families[joint["actuator"].split("@")[0]]
        # The catalog's own figures: the family is described at the supply's voltage, or on
        # both sides of it (armcap takes it linear between them), as sweep requires.
        assert min(described) - 1e-9 <= voltage <= max(described) + 1e-9, joint["actuator"]


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_the_fastest_motion_draws_what_its_wiring_can_deliver(armcap, robot, task):
    if "torque_limits" in json.loads((ROBOTS.parent / task).read_text()):
        pytest.skip("the task times the motion to its own torque limits, not the servos'")
    try:
        power = armcap.power(robot, task, timing="optimal")
    except armcap.InputError as e:
        pytest.skip(f"no power analysis of this arm: {e}")
    for joint in power["joints"]:
        # A PWM drive draws from the supply its duty (at most 1) times the motor current.
        assert joint["current_peak_A"] <= joint["motor_current_peak_A"] * (1 + 1e-9)
        # The motor current within what the lowest voltage the wiring leaves can drive through
        # the winding (V/R, the stall current there): the timing was solved at those voltages,
        # to the fixed point's 1e-9 and the exact limits' 1e-6.
        drivable = joint["voltage_min_V"] / joint["resistance_ohm"]
        assert joint["motor_current_peak_A"] <= drivable * (1 + 2 * AT_LIMIT)


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_heat_gives_one_continuous_verdict(armcap, robot, task):
    try:
        limit = armcap.payload(robot, task)
    except armcap.NoAnswer as e:
        pytest.skip(f"the task's own timing is beyond the arm: {e}")
    if limit["continuous"]["basis"] != "thermal":
        pytest.skip("no servo of the arm gives thermal data")
    # thermal's payload and payload's continuous limit: one bisection of one heat model on the
    # same motion, to the bit.
    thermal = armcap.thermal(robot, task)
    assert thermal["thermal_payload_kg"] == limit["continuous"]["payload_kg"]
    # thermal says which of the two is lower with payload's peak limit of the same motion, from
    # the same function on the same operating point: to the bit.
    assert thermal["peak_payload_kg"] == limit["peak"]["payload_kg"]
    lower = "peak" if limit["peak"]["payload_kg"] <= limit["continuous"]["payload_kg"] else "heat"
    assert thermal["lower_limit"] == lower
    # payload's table judges each servo at the payload limit on that basis: its heat beyond
    # its limit exactly when the payload is above the continuous limit (the bisection's 1e-10 of
    # the payload moves the heat by less than 1e-9 of its rise).
    heat = limit["continuous"]["payload_kg"]
    checked = [j for j in limit["joints"] if j["checked"]]
    assert all(j["continuous_basis"] == "thermal" for j in checked)
    hottest = max(j["rms_utilization"] for j in checked)
    if limit["payload_kg"] <= heat * (1 - 1e-9):
        assert hottest <= 1.0
    elif limit["payload_kg"] >= heat * (1 + 1e-9):
        assert hottest > 1.0


def test_servos_of_several_voltages_without_a_supply_are_said_so(armcap, tmp_path):
    import subprocess
    from conftest import program
    doc = json.loads((ROBOTS / "so101.json").read_text())
    doc["urdf"] = str((ROBOTS / doc["urdf"]).resolve())
    doc["actuators"]["wrist_roll"] = "XM430-W350"  # 12 V among the 7.4 V STS3215-C001s
    path = tmp_path / "mixed.json"
    path.write_text(json.dumps(doc))
    said = "described at different voltages (7.40 V: joints 1, 2, 3, 4; 12.00 V: joint 5)"
    done = subprocess.run([program(), "validate", str(path), "--catalog",
                           str(ROBOTS / "actuators.json")], capture_output=True, text=True,
                          check=False)
    assert said in done.stdout + done.stderr
    # The module's validate gives the same warning.
    files = armcap.validate([str(path)], catalog=str(ROBOTS / "actuators.json"))["files"]
    assert any(said in w for w in files[0]["warnings"])
    # Every analysis of the servos' torques says so too; a supply in the task takes every servo
    # at its voltage (here refusing the XM430, which the catalog does not describe at 7.4 V).
    task = json.loads((TASKS / "so101_pick_place.json").read_text())
    task["robot"] = str(path)
    task_path = tmp_path / "task.json"
    task_path.write_text(json.dumps(task))
    for command in ("payload", "size", "power", "timing", "spec"):
        args = [program(), command, str(path)] + ([] if command == "spec" else [str(task_path)])
        done = subprocess.run(args + ["--catalog", str(ROBOTS / "actuators.json")],
                              capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        assert said in done.stderr, command
    # Under --json, and from the module, the document carries it.
    mixed = armcap.load_robot(str(path), catalog=str(ROBOTS / "actuators.json"))
    for analysis in (armcap.payload, armcap.size, armcap.power, armcap.timing):
        doc = analysis(mixed, armcap.load_task(str(task_path), mixed))
        assert any(said in w for w in doc["warnings"]), analysis.__name__
    task["supply"] = {"voltage": "7.4 V"}
    task_path.write_text(json.dumps(task))
    done = subprocess.run([program(), "payload", str(path), str(task_path), "--catalog",
                           str(ROBOTS / "actuators.json")], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 2
    assert said not in done.stderr
    assert "a 7.40 V supply is outside the voltages \"XM430-W350\" is described at" in done.stderr


def test_both_so101_voltages_have_the_same_physics(armcap):
    # The C001 (7.4 V) and the C018 (12 V) are one servo at two voltages: each has Rhoban's
    # identified armature and gearbox friction, each its BAM file's values, and each a heat
    # network, so the two arms' continuous limits are both by heat and their comparison is about
    # the servos, not about what the catalog happens to know of each.
    catalog = {a["name"]: a for a in json.loads((ROBOTS / "actuators.json").read_text())["actuators"]}
    for name, folder in (("STS3215-C001", "feetech_sts3215_7_4V"),
                         ("STS3215-C018", "feetech_sts3215_12V")):
        entry = catalog[name]
        bam = json.loads((ROBOTS / "bam" / folder / "m1.json").read_text())
        assert entry["friction"] == {"bam": f"bam/{folder}/m1.json"}
        assert entry["armature"] == f"{bam['armature']!r} kg*m^2"
        assert "thermal" in entry
    for robot in ("robots/so101.json", "robots/so101_12v.json"):
        limit = armcap.payload(robot, "robots/tasks/so101_pick_place.json")
        assert limit["continuous"]["basis"] == "thermal"
        assert all(j["continuous_basis"] == "thermal" for j in limit["joints"])


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_one_time_scale_gives_one_duration(armcap, robot, task):
    # The fastest timing's best uniform scaling and the same factor given to payload (as the
    # report's duration table and sweep's time_scale take it): one duration, a hold keeping its
    # length in both. 1e-12: the sum of the same segment durations, in another order.
    timing = armcap.timing(robot, task)
    scale = timing["uniform_time_scale"]
    try:
        scaled = armcap.payload(robot, task, time_scale=scale)
    except armcap.NoAnswer as e:
        pytest.skip(f"the scaled motion has no payload limit: {e}")
    assert scaled["duration_s"] == pytest.approx(timing["uniform_duration_s"], rel=1e-12)


@pytest.mark.parametrize("robot,task", [p for p in PAIRS if "12v" in p[0] or "so101.json" in p[0]],
                         ids=[i for i, p in zip(IDS, PAIRS) if "12v" in p[0] or "so101.json" in p[0]])
def test_the_report_shows_what_each_command_answers(armcap, tmp_path, robot, task):
    # Each section of the report is the answer of the command it stands for, from the same
    # function on the same operating point: to the bit. The SO-101's tasks on both voltages
    # (the 12 V one wired, its servos heated by a network).
    try:
        report = armcap.report(robot, task, tmp_path)
    except armcap.NoAnswer as e:
        pytest.skip(f"no report: {e}")
    power = armcap.power(robot, task)
    for key in ("bus", "joints", "supply", "warnings", "cycle_s"):
        assert report["power"][key] == power[key], key
    try:
        expected = armcap.payload(robot, task)["payload_kg"]
    except armcap.NoAnswer as e:  # the report's section then says the same sentence
        expected = str(e)
    exact = report["payload"]["exact"]
    assert exact.get("payload_kg", exact.get("error")) == expected
    thermal = armcap.thermal(robot, task)
    assert report["thermal"]["thermal_payload_kg"] == thermal["thermal_payload_kg"]
    assert report["thermal"]["joints"] == thermal["joints"]
    assert report["fastest"]["duration_s"] == armcap.timing(robot, task)["duration_s"]
    # Its text shows the wiring power prints, where the supply is wired.
    text = (tmp_path / "report.md").read_text()
    if power["bus"].get("segments"):
        assert "| segment to | resistance |" in text
        assert "The lowest servo voltage is" in text
        for warning in power["warnings"]:
            assert warning in text


@pytest.mark.parametrize("robot", ROBOT_FILES)
def test_each_makers_payload_definition_is_what_a_hold_at_its_pose_carries(armcap, tmp_path,
                                                                           robot):
    # spec's payload under each maker's definition (anywhere, within half the reach, at full
    # reach, near the base) is held at its worst pose: a hold there carries it, by payload's
    # balance (1e-9 relative, one balance's rounding).
    sheet = armcap.spec(robot)
    definitions = {d["name"]: d for d in sheet["payload"]["definitions"]}
    assert list(definitions) == ["anywhere", "within_reach_fraction", "full_reach", "near_base"]
    assert definitions["anywhere"]["kg"] == sheet["payload"]["rated"]["peak_kg"]
    assert definitions["within_reach_fraction"]["fraction"] == 0.5
    for name, d in definitions.items():
        if d["kg"] is None:
            assert d["kg_reason"]
            continue
        task = hold_task(tmp_path, d["pose"], sheet["payload"]["payload_com"], robot)
        held = armcap.payload(robot, task)["peak"]["payload_kg"]
        assert held == pytest.approx(d["kg"], rel=1e-9), name
        # None carries less than the rated payload held anywhere: each is a worst case of fewer
        # poses (1e-9: the rated search's own stopping).
        assert d["kg"] >= definitions["anywhere"]["kg"] * (1 - 1e-9), name


@pytest.mark.parametrize("robot", ROBOT_FILES)
def test_one_reach_in_spec_and_workspace(armcap, robot):
    # spec's reach (from joint 1's axis) is the workspace's reach_from_axis over the same random
    # poses (200,000, the datasheet's sample): one definition, one function, to the bit.
    sheet = armcap.spec(robot, poses=300)
    ws = armcap.workspace(robot, random=200000)
    if sheet["reach_m"] == 0.0:
        pytest.skip("joint 1 is not revolute: no axis to measure from")
    assert ws["reach_from_axis"] == sheet["reach_m"]


@pytest.mark.parametrize("robot", sorted({r for r, _ in PAIRS}))
def test_one_sag_in_spec_and_accuracy(armcap, robot):
    # spec's sag (the arm alone at the rated payload's worst pose, lifted into it) is accuracy's
    # at that pose, and spec's held_within payload, put on the arm at its pose, sags no further
    # than its tolerance: one fixed point (servo_sag), asked through both commands.
    sheet = armcap.spec(robot, poses=300)
    sag = sheet["payload"]["sag"]
    if sag["tool_m"] is None:
        assert sag["tool_m_reason"]
        return
    at_pose = armcap.accuracy(robot, q=sag["pose"])
    assert at_pose["sag"]["lifting"]["tool_m"] == sag["tool_m"]
    held = sheet["payload"]["held_within"]
    if held["kg"] is None:
        assert "the arm alone rests" in held["kg_reason"]
        assert at_pose["sag"]["lifting"]["tool_m"] > 0.0
        return
    loaded = armcap.accuracy(robot, q=held["pose"], payload=held["kg"])
    assert loaded["sag"]["lifting"]["tool_m"] <= held["tolerance_m"]


@pytest.mark.parametrize("robot,task", PAIRS, ids=IDS)
def test_a_payload_given_is_the_task_written_with_it(armcap, tmp_path, robot, task):
    # "Can it carry 250 g": --payload on an analysis, or the mass written in the task, is one
    # question with one answer, to the bit.
    kg = 0.25
    written, original = task_variant(tmp_path, task, mass=kg), task

    def answer(analysis, task, **kwargs):
        try:
            return getattr(armcap, analysis)(robot, task, **kwargs)
        except (armcap.NoAnswer, armcap.InputError) as e:  # refused alike, naming its file
            return type(e).__name__ + ": " + str(e).replace(written, original)

    for analysis in ("size", "power", "thermal", "timing"):
        assert answer(analysis, task, payload=kg) == answer(analysis, written), analysis
    # payload's limit depends on no mass given; its utilization table is the one at that mass.
    limit = answer("payload", task)
    shown = answer("payload", task, payload=f"{kg * 1000} g")
    if isinstance(limit, str):
        assert shown == limit
        return
    assert shown["payload_kg"] == limit["payload_kg"]
    # Written in the task, the mass is where a wired supply's fixed point starts: it settles on
    # the same limit within its tolerance (kOperatingPointTolerance, 1e-9 of the payload between
    # its last two rounds); without wiring there is no fixed point, and the limit is one number.
    from_written = answer("payload", written)["payload_kg"]
    power = answer("power", task)
    if not isinstance(power, str) and power["bus"]["segments"]:
        assert from_written == pytest.approx(limit["payload_kg"], rel=1e-9)
    else:
        assert from_written == limit["payload_kg"]
    assert shown["utilization_payload_kg"] == kg
    assert shown["joints"] != limit["joints"]
