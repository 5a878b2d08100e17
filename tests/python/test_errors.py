"""Bad input through Python: the program's exit 2 is armcap.InputError with the file and the
JSON Pointer (or XML element, or keyword) of the value, its exit 3 armcap.NoAnswer, and no input
crashes the interpreter: the program's bad-input cases and the fuzzer's seeds, loaded here."""

import json
import pathlib

import pytest

from conftest import ROOT, ROBOTS

BAD = ROOT / "tests" / "bad_inputs"
CASES = json.loads((BAD / "cases.json").read_text())["cases"]


def expand(arg, tmp):
    return arg.replace("{dir}", str(BAD)).replace("{robots}", str(ROBOTS)).replace("{out}", str(tmp))


def schema_of(path):
    """A JSON file's "schema" ("" for anything else: a device or a folder is not read)."""
    p = pathlib.Path(path)
    try:
        if not p.is_file():
            return ""
        return json.loads(p.read_text()).get("schema", "")
    except (ValueError, AttributeError, OSError, UnicodeDecodeError):
        return ""


def load_as_the_program_reads(armcap, path, catalog=None):
    """The loader `armcap validate` takes for a file: by its schema, else a robot."""
    schema = schema_of(path)
    if schema.startswith("armcap.task"):
        return armcap.load_task(path)
    if schema.startswith("armcap.sweep"):
        return armcap.sweep(path)
    return armcap.load_robot(path, catalog=catalog)


# The program's cases of one file refused by `validate`, a robot, task or sweep (not a catalog:
# Python reads catalogs only through a robot).
VALIDATE = [c for c in CASES
            if c["args"].startswith("validate ") and c["exit"] == 2
            and len(c["args"].split()) in (2, 4)
            and not schema_of(expand(c["args"].split()[1], "")).startswith("armcap.catalog")]


@pytest.mark.parametrize("case", VALIDATE, ids=[c["case"] for c in VALIDATE])
def test_the_programs_bad_files_are_input_errors(armcap, tmp_path, case):
    words = [expand(w, tmp_path) for w in case["args"].split()]
    catalog = words[3] if len(words) == 4 and words[2] == "--catalog" else None
    with pytest.raises(armcap.InputError) as caught:
        loaded = load_as_the_program_reads(armcap, words[1], catalog)
        # validate also takes the servos at the supply, as every analysis does.
        if isinstance(loaded, armcap.Robot):
            armcap.spec(loaded, poses=1)
        if isinstance(loaded, armcap.Task) and loaded.robot_file:
            armcap.power(loaded.robot_file, loaded)
    assert case["message"] in str(caught.value)
    error = caught.value
    assert str(error).endswith(error.message)
    if error.file:
        assert str(error).startswith(error.file)
    if error.pointer:
        assert error.pointer in str(error)


def test_an_error_names_file_and_pointer(armcap):
    with pytest.raises(armcap.InputError) as caught:
        armcap.load_robot(str(BAD / "duplicate_key.json"), catalog="robots/actuators.json")
    e = caught.value
    assert e.file == str(BAD / "duplicate_key.json") and e.pointer == "/joints/0/link/mass"
    assert e.message == 'the key "mass" appears twice'
    assert isinstance(e, ValueError)  # code that catches ValueError catches it too
    with pytest.raises(armcap.InputError) as caught:
        armcap.load_robot("robots/no_such_robot.json")
    assert caught.value.file == "robots/no_such_robot.json" and caught.value.pointer is None


@pytest.mark.parametrize("call,keyword,words", [
    (lambda a: a.payload("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                         method="guess"), "method", "must be one of exact, increment"),
    (lambda a: a.payload("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                         time_scale=1e4), "time_scale", "must be from"),
    (lambda a: a.payload("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                         timing="optimal", time_scale=2), "time_scale", ""),
    (lambda a: a.timing("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                        payload="-0.1 kg"), "payload", "must be a mass of 0 or more"),
    (lambda a: a.timing("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                        payload="12 parsecs"), "payload", ""),
    (lambda a: a.timing("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                        grid=2), "grid", "must be from 3"),
    (lambda a: a.thermal("robots/so101_12v.json", "robots/tasks/so101_12v_lift_hold_lower.json",
                         duration="-1 s"), "duration", "must be a positive time"),
    (lambda a: a.thermal("robots/so101_12v.json", "robots/tasks/so101_12v_lift_hold_lower.json",
                         cycles=True), "cycles", "takes an integer"),
    (lambda a: a.dynamics("robots/sainsmart_s5.json", q=[0, 0, 0]), "q", "needs 4"),
    (lambda a: a.dynamics("robots/sainsmart_s5.json", q={"a": 1}), "q", ""),
    (lambda a: a.workspace("robots/sainsmart_s5.json", out="points.txt"), "out", ".csv or .svg"),
    (lambda a: a.spec("robots/sainsmart_s5.json", poses=0), "poses", "must be from 1 to 200000"),
    (lambda a: list(a.sweep("robots/sweeps/sainsmart_servos.json", shard="4/3")), "shard",
     "must be K/N"),
    (lambda a: a.thermal_fit("tests/data/thermal/sts3215_hold.csv", "NO-SUCH-SERVO"), "actuator",
     "no actuator"),
    (lambda a: a.simulate("robots/ipn_anthropomorphic_4dof.json", torque=[0.1, 0.3, 0.1, 0.2],
                          rtol=1e300), "rtol", "must be between 1e-13 and 0.1"),
    (lambda a: a.simulate("robots/ipn_anthropomorphic_4dof.json", torque=[0.1, 0.3, 0.1, 0.2],
                          integrator="euler"), "integrator", "must be one of dopri5, rk4"),
    (lambda a: a.ik("robots/sainsmart_s5.json", xyz=[1, 2, 3], units="km"), "units",
     "must be one of m, cm, mm"),
    (lambda a: a.ik("robots/sainsmart_s5.json", xyz=[1, 2]), "xyz", "needs 3"),
    (lambda a: a.jacobian("robots/sainsmart_s5.json", q=[0] * 4, frame="world"), "frame",
     "must be one of base, tool"),
    (lambda a: a.accuracy("robots/sainsmart_s5.json", q=[0] * 4, resolution="1 kg"), "resolution",
     ""),
])
def test_a_bad_keyword_is_an_input_error_naming_it(armcap, call, keyword, words):
    with pytest.raises(armcap.InputError) as caught:
        call(armcap)
    assert caught.value.pointer == keyword and caught.value.file is None
    assert words in str(caught.value)


def test_a_choice_of_servos_without_a_catalog_names_it(armcap, tmp_path):
    alone = tmp_path / "ipn.json"  # no actuators.json beside it
    alone.write_text((ROBOTS / "ipn_anthropomorphic_4dof.json").read_text())
    with pytest.raises(armcap.InputError) as caught:
        armcap.size(str(alone), "robots/tasks/ipn_reach_hold.json")
    assert caught.value.pointer == "catalog" and "there is none beside the robot" in str(caught.value)
    assert armcap.size(armcap.load_robot(str(alone), catalog="robots/actuators.json"),
                       "robots/tasks/ipn_reach_hold.json")["joints"]


def test_a_question_without_answer_is_no_answer(armcap):
    with pytest.raises(armcap.NoAnswer) as caught:
        armcap.timing("robots/sainsmart_s5.json", "robots/tasks/sainsmart_pick_place.json",
                      payload="5 kg")
    assert "cannot hold" in str(caught.value) or "no timing" in str(caught.value)
    with pytest.raises(armcap.NoAnswer) as caught:
        armcap.ik("robots/sainsmart_s5.json", xyz=[1, 0, 0])
    assert "out of reach" in str(caught.value)


def test_a_bad_file_is_validates_answer_not_an_exception(armcap):
    doc = armcap.validate([str(BAD / "duplicate_key.json"), "robots/so101.json"])
    bad, good = doc["files"]
    assert not bad["ok"] and 'the key "mass" appears twice' in bad["errors"][0]
    assert good["ok"] and good["kind"] == "robot"


SEEDS = sorted(p for d in ("tests/fuzz/seeds", "tests/bad_inputs", "tests/data", "robots",
                           "robots/tasks", "robots/urdf", "robots/mjcf", "robots/sweeps")
               for p in (ROOT / d).iterdir() if p.is_file() and p.suffix != ".md")


@pytest.mark.parametrize("path", SEEDS, ids=[str(p.relative_to(ROOT)) for p in SEEDS])
def test_no_input_crashes_the_interpreter(armcap, path):
    """What the fuzzer's loaders read, read here: a loaded object or an armcap error."""
    for load in (armcap.load_robot, armcap.load_task, armcap.sweep, armcap.pareto):
        try:
            load(str(path))
        except (armcap.InputError, armcap.NoAnswer):
            pass
