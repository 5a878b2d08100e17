"""Every plot armcap draws, looked at as a person would, from the SVG's geometry: every text
inside the picture and clear of every other, every legend entry with its sample drawn beside
it, one style of axis label ("quantity (unit)"), and what each plot's issue was: one limit line
for the windings that share it, the RMS of a torque on both sides as its limits, the thermal
plot titled with the payload analysed, the Pareto plot's infeasible designs and front labelled."""

import json
import re
import shutil
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT, run_program

SVG = "{http://www.w3.org/2000/svg}"
SO101_12V, PICK_PLACE = "robots/so101_12v.json", "robots/tasks/so101_pick_place.json"


def texts(path):
    """(x0, y0, x1, y1, text, size, vertical) of each <text>: its box from its anchor, size
    and length (DejaVu Sans averages 0.6 of the size a character, its bold 0.62)."""
    out = []
    root = ET.parse(path).getroot()
    for t in root.iter(SVG + "text"):
        x, y, size = float(t.get("x")), float(t.get("y")), float(t.get("font-size"))
        width = (0.62 if t.get("font-weight") == "bold" else 0.6) * size * len(t.text or "")
        anchor = t.get("text-anchor", "start")
        vertical = t.get("transform", "").startswith("rotate(-90")
        if vertical:  # centred on (x, y), read bottom to top
            out.append((x - size, y - width / 2, x, y + width / 2, t.text, size, True))
            continue
        x0 = x - width / 2 if anchor == "middle" else x - width if anchor == "end" else x
        out.append((x0, y - 0.8 * size, x0 + width, y + 0.2 * size, t.text, size, False))
    return root, out


def overlap(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def look_at(path):
    """The checks every plot passes; returns its texts."""
    root, boxes = texts(path)
    width, height = float(root.get("width")), float(root.get("height"))
    for b in boxes:
        assert 0 <= b[0] and b[2] <= width and 0 <= b[1] and b[3] <= height, (path, b[4])
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not overlap(a, b), (path.name, a[4], b[4])
    # Axis labels name a quantity and its unit in parentheses, the same way on every plot.
    for b in boxes:
        if b[6] or (b[5] == 11 and "(" in (b[4] or "")):
            assert re.fullmatch(r"[^(),]+ \([^()]+\)", b[4]), (path.name, b[4])
    # Each legend entry (the column right of the frames) has its sample drawn just left of it.
    frames = [r for r in root.iter(SVG + "rect") if r.get("stroke") == "#999999"]
    right = max(float(r.get("x")) + float(r.get("width")) for r in frames) if frames else None
    samples = [(float(e.get("x2", e.get("cx", 0))), float(e.get("y1", e.get("cy", 0))))
               for e in list(root.iter(SVG + "line")) + list(root.iter(SVG + "circle"))]
    legend = [b for b in boxes if right is not None and b[0] > right and not b[6]]
    for b in legend:
        baseline = b[3] - 0.2 * b[5]
        assert any(abs(y - (baseline - 4)) < 0.5 and b[0] - 20 < x < b[0] for x, y in samples), \
            (path.name, b[4])
    return boxes


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    assert run_program("report", SO101_12V, PICK_PLACE, "--payload", "250 g", "--out", out) == 0
    return out


@pytest.mark.parametrize("plot", ["torques.svg", "operating_points.svg", "payload_duration.svg",
                                  "cycle_time.svg", "winding_temperature.svg", "bus_current.svg",
                                  "workspace.svg"])
def test_every_report_plot_reads(report, plot):
    look_at(report / plot)


def test_windings_that_share_a_limit_share_its_line(report):
    legend = [b[4] for b in look_at(report / "winding_temperature.svg") if b[4]]
    assert legend.count("limit 70.0 °C (joints 1, 2, 3, 4, 5)") == 1
    assert not any(re.fullmatch(r"limit \d+", t) for t in legend)


def test_a_torques_rms_is_drawn_on_both_sides(report):
    # The RMS is a magnitude: a pair of lines at ±RMS in every joint's panel, never one below 0.
    root = ET.parse(report / "torques.svg").getroot()
    rms = [p for p in root.iter(SVG + "polyline") if p.get("stroke") == "#9467bd"]
    assert len(rms) == 2 * 5
    for plus, minus in zip(rms[::2], rms[1::2]):
        y_plus = float(plus.get("points").split()[0].split(",")[1])
        y_minus = float(minus.get("points").split()[0].split(",")[1])
        assert y_plus <= y_minus  # +RMS above -RMS on the page


def test_the_thermal_plot_names_the_payload_analysed(tmp_path):
    plot = tmp_path / "heat.svg"
    assert run_program("thermal", SO101_12V, PICK_PLACE, "--payload", "300 g", "--cycles", "20",
                       "--svg", plot) == 0
    root = ET.parse(plot).getroot()
    title = next(t.text for t in root.iter(SVG + "text") if t.get("font-weight") == "bold")
    # The task's name says 100 g; the run carried 300 g.
    assert "100 g" in title and title.endswith("carrying 0.3000 kg")
    look_at(plot)


def test_the_pareto_plot_shows_infeasible_designs_and_labels_its_front(tmp_path):
    # The bundled sweep, its pick and place also tried at 0.3 of its time: too fast for many
    # servos, so some designs fail their checks.
    shutil.copytree(ROOT / "robots", tmp_path / "robots")
    spec = tmp_path / "robots" / "sweeps" / "sainsmart_servos.json"
    doc = json.loads(spec.read_text())
    doc["axes"].update({"time_scale": [0.3, 1], "payload": ["200 g"]})
    spec.write_text(json.dumps(doc))
    designs, plot = tmp_path / "designs.jsonl", tmp_path / "front.svg"
    assert run_program("sweep", spec, "--out", designs) == 0
    assert run_program("pareto", designs, "--svg", plot) == 0
    boxes = look_at(plot)
    root = ET.parse(plot).getroot()
    infeasible = sum(1 for line in designs.read_text().splitlines()
                     if not json.loads(line)["feasible"])
    assert infeasible > 0
    # Each infeasible design a ring over the feasible dots, counted in the legend.
    rings = [c for c in root.iter(SVG + "circle") if c.get("fill") == "none"]
    assert len(rings) == infeasible + 1  # and the legend's sample
    assert any(b[4].startswith(f"infeasible ({infeasible}") for b in boxes if b[4])
    # The front's dots carry their designs' indices where a label fits, at least one each row.
    front = {(c.get("cx"), c.get("cy")) for c in root.iter(SVG + "circle") if c.get("r") == "3.2"}
    numbers = [b for b in boxes if b[4] and b[4].isdigit()]
    assert len(front) > 1 and len(numbers) >= len({y for _, y in front})
