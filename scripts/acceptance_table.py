#!/usr/bin/env python3
"""The README's table of the default kick and the paper's evaluation kicks on both plants.

Runs `kick simulate --json` (physics and servo plant, both balancers) for each kick and prints a
Markdown table. Usage: scripts/acceptance_table.py [path/to/kick] (default target/release/kick).
Standard library only.
"""

import json
import math
import subprocess
import sys

KICK = sys.argv[1] if len(sys.argv) > 1 else "target/release/kick"

# (label, foot, ball, direction in degrees, T, v)
KICKS = [("default", "right", (0.17, -0.10), 0, 1.2, 1.0)]
for foot, side in (("right", 1), ("left", -1)):
    for deg in (0, 25, 50, 80):
        KICKS.append(("paper", foot, (0.17, -0.10 * side), deg * side, 0.9, 1.0))
KICKS.append(("paper, fast", "right", (0.17, -0.10), 0, 0.75, 1.3))


def simulate(foot, ball, deg, duration, speed, controller, plant):
    args = [
        KICK, "simulate", "--ball", f"{ball[0]},{ball[1]}", "--direction", str(deg),
        "--duration", str(duration), "--speed", str(speed), "--foot", foot,
        "--controller", controller, "--plant", plant, "--json",
    ]
    out = subprocess.run(args, capture_output=True, text=True, check=False)
    doc = json.loads(out.stdout.splitlines()[-1])
    return doc


def changes(summary):
    parts = []
    for a in summary.get("adaptations", []):
        kind = a["kind"]
        if kind == "ankle_held_at_limit":
            parts.append(f"sole tilt {math.degrees(a['tilt']):.1f}° ({a['joint']})")
        elif kind == "speed_lowered":
            parts.append(f"v {a['to']:.2f}")
        else:
            parts.append(f"{kind.replace('_', ' ')} {a['from'] * 1e3:.0f}→{a['to'] * 1e3:.0f} mm")
    return "; ".join(parts) if parts else "—"


def main():
    print(
        "| kick | balancer | adapted | physics plant | min CoP margin | kick-foot load at lift-off "
        "| feet apart | peak torque / effort limit | ball: direction / speed | servo plant (every "
        "1 ms): verdict, min ZMP margin |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for label, foot, ball, deg, duration, speed in KICKS:
        name = (
            f"{label}: {foot}, ({ball[0]:.2f}, {ball[1]:+.2f}), {deg}°, T {duration}"
            + (f", v {speed}" if speed != 1.0 else "")
        )
        for controller in ("preview", "lqr"):
            phys = simulate(foot, ball, deg, duration, speed, controller, "physics")
            if "error" in phys:
                print(f"| {name} | {controller} | | refused: {phys['error'][:90]} | | | | | | |")
                continue
            s = phys["summary"]
            p = s["physics"]
            if p["fell"]:
                verdict = "falls"
            elif p["support_sole_lifted"]:
                verdict = "sole lifts"
            elif s["balanced"]:
                verdict = "**stays up**, balanced"
            else:
                verdict = "stays up; CoP at the edge"
            ball_out = p.get("ball")
            ball_text = (
                f"{ball_out['launch_direction']:.1f}° / "
                f"{ball_out['launch_speed']:.2f} m/s"
                if ball_out
                else "not hit"
            )
            servo = simulate(foot, ball, deg, duration, speed, controller, "servo")
            if "error" in servo:
                servo_text = "refused"
            else:
                ss = servo["summary"]
                servo_text = (
                    f"{'balanced' if ss['balanced'] else 'NOT balanced'}, "
                    f"{ss['min_margin'] * 1e3:.1f} mm"
                )
            load = p["kick_foot_load_at_lift_off"] / p["weight"]
            print(
                f"| {name} | {controller} | {changes(s)} | {verdict} | "
                f"{p['min_cop_margin'] * 1e3:.1f} mm | {load * 100:.0f} % | "
                f"{p['min_foot_clearance'] * 1e3:.1f} mm | {p['peak_torque_ratio']:.2f} | "
                f"{ball_text} | {servo_text} |"
            )


if __name__ == "__main__":
    main()
