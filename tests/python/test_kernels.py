"""Robot's kernels: the numbers of the program's fk, jacobian and dynamics commands, one state
or a batch of them, from any array NumPy can read, with clear errors for the wrong shape."""

import threading

import numpy as np
import pytest

from conftest import cli_json

ARMS = [
    ("robots/sainsmart_s5.json", None),
    ("robots/so101.json", None),
    ("robots/urdf/so101_new_calib.urdf", "gripper_frame_link"),
    ("robots/mjcf/so_arm100.xml", "Fixed_Jaw"),
    ("robots/puma560.json", None),
]


def chain(tip):
    return ["--tip", tip] if tip else []


def random_states(robot, count, seed):
    rng = np.random.default_rng(seed)
    lo, hi = robot.limits[:, 0], robot.limits[:, 1]
    q = lo + (hi - lo) * rng.random((count, robot.dof))
    return q, rng.normal(size=(count, robot.dof)), rng.normal(size=(count, robot.dof))


def text(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.mark.parametrize("path,tip", ARMS)
def test_kernels_are_the_commands_numbers(armcap, path, tip):
    robot = armcap.load_robot(path, tip=tip)
    q, qd, qdd = (s[0] for s in random_states(robot, 1, 5))
    fk = cli_json("fk", path, *chain(tip), "--q", text(q))
    assert robot.fk(q).tolist() == fk["transform"]
    jac = cli_json("jacobian", path, *chain(tip), "--q", text(q))
    assert robot.jacobian(q).tolist() == jac["jacobian"]
    dyn = cli_json("dynamics", path, *chain(tip), "--q", text(q), "--qd", text(qd), "--qdd",
                   text(qdd), "--payload", "0.3", "--payload-com", "0.01,0,0.02")
    payload = (0.3, [0.01, 0, 0.02])
    assert robot.rnea(q, qd, qdd, payload=payload).tolist() == dyn["tau"]
    assert robot.mass_matrix(q, payload=payload).tolist() == dyn["mass_matrix"]
    assert robot.gravity(q, payload=payload).tolist() == dyn["gravity"]
    assert robot.motor_torque(q, qd, qdd, payload=payload).tolist() == dyn["motor_torque"]
    assert robot.dof == len(dyn["tau"])


@pytest.mark.parametrize("path,tip", ARMS)
def test_a_batch_is_its_states_one_by_one(armcap, path, tip):
    robot = armcap.load_robot(path, tip=tip)
    q, qd, qdd = random_states(robot, 40, 11)
    batches = {
        "fk": robot.fk(q), "jacobian": robot.jacobian(q), "mass_matrix": robot.mass_matrix(q),
        "gravity": robot.gravity(q, payload=0.1), "rnea": robot.rnea(q, qd, qdd, payload=0.1),
        "motor_torque": robot.motor_torque(q, qd, qdd),
    }
    n = robot.dof
    assert batches["fk"].shape == (40, 4, 4) and batches["jacobian"].shape == (40, 6, n)
    assert batches["mass_matrix"].shape == (40, n, n) and batches["rnea"].shape == (40, n)
    for k in range(40):
        assert np.array_equal(batches["fk"][k], robot.fk(q[k]))
        assert np.array_equal(batches["jacobian"][k], robot.jacobian(q[k]))
        assert np.array_equal(batches["mass_matrix"][k], robot.mass_matrix(q[k]))
        assert np.array_equal(batches["gravity"][k], robot.gravity(q[k], payload=0.1))
        assert np.array_equal(batches["rnea"][k], robot.rnea(q[k], qd[k], qdd[k], payload=0.1))
        assert np.array_equal(batches["motor_torque"][k],
                              robot.motor_torque(q[k], qd[k], qdd[k]))


def test_any_array_numpy_reads(armcap, sainsmart):
    q, qd, qdd = random_states(sainsmart, 6, 3)
    expected = sainsmart.rnea(q, qd, qdd)
    assert np.array_equal(sainsmart.rnea(q.tolist(), qd.tolist(), qdd.tolist()), expected)
    assert np.array_equal(sainsmart.rnea(np.asfortranarray(q), qd, qdd), expected)
    assert np.array_equal(sainsmart.rnea(q[:, ::-1][:, ::-1], qd, qdd), expected)  # strided
    assert np.array_equal(sainsmart.rnea(tuple(q[0]), qd[0], qdd[0]), expected[0])
    as_float32 = sainsmart.gravity(q.astype(np.float32))
    assert np.array_equal(as_float32, sainsmart.gravity(q.astype(np.float32).astype(np.float64)))
    # The inputs are read, never written.
    before = q.copy()
    sainsmart.rnea(q, qd, qdd)
    assert np.array_equal(q, before)


def test_batches_run_beside_each_other(armcap, so101):
    q, qd, qdd = random_states(so101, 20000, 17)
    expected = so101.rnea(q, qd, qdd)
    results = [None] * 4

    def run(i):
        results[i] = so101.rnea(q, qd, qdd)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, expected) for r in results)


@pytest.mark.parametrize("call,pointer,words", [
    (lambda r: r.fk([0, 0, 0]), "q", "has shape (3,): needs (4,) or (N, 4)"),
    (lambda r: r.fk(np.zeros((2, 5))), "q", "has shape (2, 5)"),
    (lambda r: r.fk(np.zeros((2, 2, 4))), "q", "has shape (2, 2, 4)"),
    (lambda r: r.rnea(np.zeros((3, 4)), np.zeros((2, 4)), np.zeros((3, 4))), "qd", "must match"),
    (lambda r: r.rnea([0, 0, 0, 0], np.zeros((1, 4)), [0, 0, 0, 0]), "qd", "must match"),
    (lambda r: r.gravity(["a", "b", "c", "d"]), "q", "an array of numbers"),
    (lambda r: r.gravity([0, float("nan"), 0, 0]), "q", "not a finite number"),
    (lambda r: r.rnea([0] * 4, [0] * 4, [0] * 4, payload=-1), "payload", "from 0 to 10^4 kg"),
    (lambda r: r.rnea([0] * 4, [0] * 4, [0] * 4, payload=(1, [0, 0])), "payload", "3 numbers"),
    (lambda r: r.rnea([0] * 4, [0] * 4, [0] * 4, payload="1 kg"), "payload", "a mass (kg)"),
])
def test_wrong_inputs_name_the_argument(armcap, sainsmart, call, pointer, words):
    with pytest.raises(armcap.InputError) as caught:
        call(sainsmart)
    assert caught.value.pointer == pointer and caught.value.file is None
    assert words in str(caught.value)


def test_what_a_robot_says_of_itself(armcap):
    so101 = armcap.load_robot("robots/so101.json")
    assert so101.dof == 5 and so101.name == "SO-101 follower arm"
    assert so101.joint_names == ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex",
                                 "wrist_roll"]
    assert so101.joint_types == ["revolute"] * 5
    assert so101.limits.shape == (5, 2) and np.all(so101.limits[:, 0] < so101.limits[:, 1])
    assert so101.actuators == ["STS3215-C001"] * 5
    assert so101.file == "robots/so101.json" and so101.catalog is None
    text = repr(so101)
    for words in ("SO-101 follower arm", "5 joints", "STS3215-C001 ×5", "robots/so101.json"):
        assert words in text
    task = armcap.load_task("robots/tasks/so101_pick_place.json", so101)
    assert task.file == "robots/tasks/so101_pick_place.json" and "so101_pick_place" in repr(task)
