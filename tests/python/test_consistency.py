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
