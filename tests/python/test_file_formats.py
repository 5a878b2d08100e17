"""The file formats page is enough to write the files it describes: its three examples (a task,
an overlay, a variant) are written at the paths their first lines name, in a copy of robots/,
validated, and analysed, and what they give is checked against numbers from outside armcap —
closed forms, the vendor's URDF read by hand, the catalog's datasheet masses."""

import json
import math
import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import ROOT, cli_json

PAGE = ROOT / "docs" / "file-formats.md"


def examples():
    """{path: text} for every ```json block of the page whose first line is `// robots/...`."""
    blocks = re.findall(r"```json\n(// (robots/\S+)\n.*?)```", PAGE.read_text(), re.S)
    return {path: text for text, path in blocks}


@pytest.fixture
def written(tmp_path):
    """A copy of robots/ with the page's examples written into it; returns its parent."""
    shutil.copytree(ROOT / "robots", tmp_path / "robots")
    for path, text in examples().items():
        (tmp_path / path).write_text(text)
    return tmp_path


def test_the_page_has_its_three_examples_and_the_bundled_ones_are_the_files():
    found = examples()
    assert set(found) == {"robots/tasks/so101_lift_and_hold.json", "robots/my_so101.json",
                          "robots/so101_xm430.json"}
    for path, text in found.items():
        bundled = ROOT / path
        if bundled.exists():  # the page shows the file itself, under its path's comment
            assert text.split("\n", 1)[1] == bundled.read_text(), path


def test_each_example_validates_without_an_error(written):
    for path in examples():
        doc = cli_json("validate", path, cwd=written)
        assert [f["errors"] for f in doc["files"]] == [[]], path


def test_a_hold_lasts_its_hold_time(written):
    # Each lift is its slowest joint's trapezoid: shoulder_lift's 40° at 60°/s and 300°/s²
    # reaches its speed (40° > 60²/300 = 12°), so it takes 40/60 + 60/300 s; the hold adds 1 s.
    motion = cli_json("trajectory", "robots/tasks/so101_lift_and_hold.json", cwd=written)
    lift = 40 / 60 + 60 / 300
    assert motion["duration"] == pytest.approx(2 * lift + 1.0, rel=1e-12)


def rotation(rpy):
    """URDF's rpy: Rz(yaw)·Ry(pitch)·Rx(roll)."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_the_so101_tip_frames_z_points_out_of_the_gripper():
    # Read from the URDF by hand: gripper_frame_link sits at `xyz` in gripper_link, the frame of
    # the wrist roll joint; its z axis, seen from the wrist, points the way the tip lies.
    urdf = ET.parse(ROOT / "robots" / "urdf" / "so101_new_calib.urdf")
    joint = next(j for j in urdf.iter("joint") if j.get("name") == "gripper_frame_joint")
    origin = joint.find("origin")
    xyz = np.array([float(v) for v in origin.get("xyz").split()])
    z = rotation([float(v) for v in origin.get("rpy").split()]) @ np.array([0, 0, 1])
    assert z @ xyz / np.linalg.norm(xyz) > 0.99
    # The page's figure: the wrist 98 mm behind the tip along its z.
    assert -(rotation([float(v) for v in origin.get("rpy").split()]).T @ xyz)[2] == \
        pytest.approx(-0.0981, abs=1e-4)


def catalog_mass(name):
    text = re.sub(r"^\s*//.*$", "", (ROOT / "robots" / "actuators.json").read_text(), flags=re.M)
    entry = next(a for a in json.loads(text)["actuators"] if a["name"] == name)
    value, unit = entry["mass"].split()
    return float(value) * {"g": 1e-3, "kg": 1.0}[unit]


def test_the_variant_weighs_its_swapped_servos(written):
    # Two STS3215s (the CAD's) swapped for two XM430-W350s: the moving arm is heavier by twice
    # the difference of the datasheets' masses, and the overlay of its own servos is unchanged.
    swap = catalog_mass("XM430-W350") - catalog_mass("STS3215-C018")
    variant = cli_json("spec", "robots/so101_xm430.json", "--poses", "200", cwd=written)
    original = cli_json("spec", "robots/so101_12v.json", "--poses", "200", cwd=written)
    assert variant["mass_kg"] == pytest.approx(original["mass_kg"] + 2 * swap,
                                                      rel=1e-12)
    mine = cli_json("spec", "robots/my_so101.json", "--poses", "200", cwd=written)
    assert mine["mass_kg"] == original["mass_kg"]


def test_the_overlays_supply_judges_the_task(written):
    # The bench supply's 5 A is what power holds the bus to, along the page's own task.
    power = cli_json("power", "robots/my_so101.json", "robots/tasks/so101_lift_and_hold.json",
                     cwd=written)
    assert power["supply"]["current_limit_A"] == 5.0
    assert power["bus"]["within_limit"] == (power["bus"]["current_peak_A"] <= 5.0)
