"""One question, one answer: each question a user can ask armcap is asked of every command that
answers it, on every bundled robot with every bundled task (both SO-101 voltages), and the
answers are compared. Each tolerance says why it is not zero."""

import json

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
