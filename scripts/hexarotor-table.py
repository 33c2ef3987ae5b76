#!/usr/bin/env python3
"""The tracking table of docs/hexarotor.md ("What it measures"): paths flown
by `uavbench rollout` from torque sequences, then tracked by `uavbench eval`
with the default vehicle (cascade control), plus env2a's steady turns.

Usage: scripts/hexarotor-table.py [UAVBENCH] > results/hexarotor/table.md
(UAVBENCH defaults to build/uavbench). Takes a few seconds.
"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile

cli = sys.argv[1] if len(sys.argv) > 1 else "build/uavbench"
work = pathlib.Path(tempfile.mkdtemp(prefix="uavbench-hexarotor-table-"))


def track(scene, torques, name, vehicle=None, mode=None):
    """Flies `torques` from the scene's start, tracks the path; the summary."""
    actions, path, out = work / f"{name}.txt", work / f"{name}.csv", work / name
    actions.write_text("\n".join(f"{t:.9f}" for t in torques) + "\n")
    subprocess.run([cli, "rollout", "--scene", scene, "--actions", str(actions), "--out", str(path)],
                   check=True, stdout=subprocess.DEVNULL)
    command = [cli, "eval", "--path", str(path), "--scene", scene, "--out", str(out)]
    if vehicle:
        command += ["--vehicle", str(vehicle)]
    if mode:
        command += ["--mode", mode]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads((out / "summary.json").read_text())


def mm(metres):
    # Below a nanometre an error is the rounding of the simulation: its
    # digits differ between CPUs (fused multiply-adds), so they are not shown.
    if metres < 1e-9:
        return "< 1e-6 mm"
    return f"{1000 * metres:.2g} mm" if metres < 1 else f"{metres:.2f} m"


def row(scene, label, summaries):
    def span(key, text):
        values = [s[key] for s in summaries]
        low, high = text(min(values)), text(max(values))
        return low if low == high else f"{low} – {high}"
    print(f"| {scene} | {label} | {span('track_rms_pos', mm)} | {span('track_max_pos', mm)} | "
          f"{span('track_rms_yaw', lambda v: f'{v:.4f} rad')} | {span('track_saturated_fraction', lambda v: f'{100 * v:.1f} %')} | "
          f"{span('track_tilt_limited_fraction', lambda v: f'{100 * v:.0f} %')} | {span('track_max_tilt_deg', lambda v: f'{v:.0f}°')} |")


steps = 200
sinusoids = [(a, w) for a in (0.1, 0.3, 0.5) for w in (0.05, 0.1, 0.3)]
bang_bang = [0.5 if (k // 10) % 2 == 0 else -0.5 for k in range(steps)]
print("Made by `scripts/hexarotor-table.py`: the default vehicle, under cascade control unless a table says otherwise.\n")
print("| scene | path | RMS pos | max pos | RMS yaw | rotor-saturated ticks | tilt-limited ticks | max tilt |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for scene in ("env1", "env2a"):
    row(scene, "zero torque", [track(scene, [0.0] * steps, f"{scene}-zero")])
    row(scene, "a sin(w k), a in {0.1, 0.3, 0.5}, w in {0.05, 0.1, 0.3} (9 paths)",
        [track(scene, [a * math.sin(w * k) for k in range(steps)], f"{scene}-sin-{a}-{w}") for a, w in sinusoids])
    row(scene, "bang-bang ±0.5, switching every 10 steps", [track(scene, bang_bang, f"{scene}-bang")])

# Fully actuated (level) flight asks the tilted rotors for the lateral force:
# only gentle paths. Each env1 sinusoid, with the peak lateral acceleration
# v1 psi_dot its path needs.
print("\nenv1, fully actuated mode: each sinusoid.\n")
print("| path | peak lateral acc. [m/s²] | RMS pos | rotor-saturated ticks | lost |")
print("| --- | --- | --- | --- | --- |")
for a, w in sinusoids:
    torques = [a * math.sin(w * k) for k in range(steps)]
    rate, peak = 0.0, 0.0
    for t in torques:
        rate += 0.1 * t
        peak = max(peak, abs(rate))
    s = track("env1", torques, f"fa-sin-{a}-{w}", mode="fully_actuated")
    print(f"| {a} sin({w} k) | {2 * peak:.2f} | {mm(s['track_rms_pos'])} | {100 * s['track_saturated_fraction']:.1f} % | "
          f"{'yes' if s['track_lost'] else 'no'} |")

# env2a steady turns: torque 0.5 until psi_dot (0.05 rad/s per step), then 0.
wide = work / "tilt80.yaml"
wide.write_text("controller: {max_tilt_deg: 80}\n")
print("\nenv2a (v1 = 8 m/s), steady turns: torque 0.5 until the yaw rate, then 0.\n")
print("| psi_dot [rad/s] | lateral acc. [m/s²] | tilt cap | RMS pos | tilt-limited ticks | rotor-saturated ticks | lost |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for rate, cap in ((1.0, 60), (1.5, 60), (2.0, 60), (2.5, 60), (3.0, 80), (4.0, 80)):
    ramp = round(rate / 0.05)
    s = track("env2a", [0.5] * ramp + [0.0] * (steps - ramp), f"turn-{rate}-{cap}", wide if cap == 80 else None)
    print(f"| {rate} | {8 * rate:g} | {cap}° | {mm(s['track_rms_pos'])} | {100 * s['track_tilt_limited_fraction']:.1f} % | "
          f"{100 * s['track_saturated_fraction']:.1f} % | {'yes' if s['track_lost'] else 'no'} |")
