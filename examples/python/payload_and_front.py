#!/usr/bin/env python3
"""The SO-101's payload, and the Pareto front of a servo sweep, from Python.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/payload_and_front.py [OUT_DIR]

Run from the repository (the paths below are its files). Writes OUT_DIR (default
reports/python)/sainsmart_servos.jsonl, the sweep's designs, and sainsmart_servos_front.svg, the
front plotted with matplotlib.
"""

import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import armcap  # noqa: E402

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "reports/python")
out.mkdir(parents=True, exist_ok=True)

# --- the SO-101 on a 12 V supply: what it lifts along a task, and held still anywhere ----------
so101 = armcap.load_robot("robots/so101_12v.json")
print(so101)
lift = armcap.payload(so101, "robots/tasks/so101_12v_lift_hold_lower.json")
print(f"payload along the lift, hold and lower: {lift['payload_kg']:.4f} kg "
      f"(joint {lift['limiting_joint']}, {lift['limiting_joint_name']}, "
      f"at t = {lift['limiting_time_s']:.3f} s)")
rated = armcap.spec(so101, poses=5000)["payload"]["rated"]
print(f"rated payload, held still anywhere: {rated['peak_kg']:.4f} kg against the stall torques, "
      f"{rated['continuous_kg']:.4f} kg held for good")
# The kernels take NumPy arrays: the holding torques at the worst pose with that payload, N·m.
worst = np.array(rated["worst_pose"])
torques = so101.gravity(worst, payload=rated["peak_kg"])
print("holding torques there:", np.array2string(torques, precision=3, suppress_small=True), "N·m")

# --- a sweep of servos for the SainSmart S5, and its front ---------------------------------------
designs = list(armcap.sweep("robots/sweeps/sainsmart_servos.json", threads=2))
lines = out / "sainsmart_servos.jsonl"
lines.write_text("".join(json.dumps(d) + "\n" for d in designs))
where = "time_scale=1,payload=100 g"
front = armcap.pareto(lines, where=where)
print(f"{len(designs)} designs swept, {front['considered']} with {where}, "
      f"{len(front['front'])} on the front (payload up, servo mass down):")
chosen = [d for d in designs if d["design"]["time_scale"] == 1 and
          d["design"]["payload_kg"] == 0.1 and d["feasible"]]
on_front = sorted((designs[i] for i in front["front"]), key=lambda d: d["actuator_mass_kg"])
for d in on_front:
    print(f"  {1000 * d['actuator_mass_kg']:6.1f} g  {d['payload_kg']:.4f} kg  "
          f"{', '.join(d['design']['actuators'])}  shoulder ×{d['design']['links']['shoulder']}")

figure, axes = plt.subplots(figsize=(6.4, 4.2))
axes.scatter([1000 * d["actuator_mass_kg"] for d in chosen], [d["payload_kg"] for d in chosen],
             s=8, color="0.7", label=f"designs ({where})")
axes.plot([1000 * d["actuator_mass_kg"] for d in on_front], [d["payload_kg"] for d in on_front],
          "o-", color="tab:red", label="Pareto front")
axes.set_xlabel("servo mass (g)")
axes.set_ylabel("payload along the pick and place (kg)")
axes.set_title("SainSmart S5: 12 V ROBOTIS servos")
axes.legend(loc="upper left")
figure.tight_layout()
plot = out / "sainsmart_servos_front.svg"
plt.rcParams["svg.hashsalt"] = "armcap"  # the same file from the same figure
figure.savefig(plot, metadata={"Date": None})
print(f"wrote {lines} and {plot}")
