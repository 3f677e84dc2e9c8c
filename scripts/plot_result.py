#!/usr/bin/python3
"""Draws a scene (top view and side view) with planned trajectories and an optional flight log.

usage: plot_result.py --scene SCENE.json --result RESULT.json [--result OTHER.json ...]
                      [--flight FLIGHT_LOG.csv] --out PICTURE.png

Run it with /usr/bin/python3 (Debian's, which has matplotlib and numpy).
"""
import argparse
import csv
import json
import os
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402


def sample_trajectory(result, dt=0.02):
    pts = []
    for seg in result["trajectory"]["segments"]:
        T = seg["duration"]
        c = seg["coefficients"]
        n = max(2, int(math.ceil(T / dt)) + 1)
        for k in range(n):
            t = T * k / (n - 1)
            pts.append([sum(ci * t**i for i, ci in enumerate(c[axis])) for axis in range(3)])
    return pts


def z_extent(ob):
    c = ob["center"]
    if ob["type"] == "box":
        half = ob["size"][2] / 2
    elif ob["type"] == "cylinder":
        half = ob["height"] / 2
    else:
        half = ob["radius"]
    return c[2] - half, c[2] + half


def draw_obstacles(ax, scene, view):
    z0, z1 = scene["bounds"]["min"][2], scene["bounds"]["max"][2]
    for ob in scene.get("obstacles", []):
        c = ob["center"]
        lo, hi = z_extent(ob)
        if view == "xy" and (hi <= z0 or lo >= z1):
            continue  # a floor or ceiling slab (floor_ceiling) would hide the whole top view
        if ob["type"] == "box":
            sx, sy, sz = ob["size"]
            if view == "xy":
                yaw = ob.get("yaw", 0.0)
                cy, sy_ = math.cos(yaw), math.sin(yaw)
                corners = []
                for dx, dy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                    x, y = dx * sx / 2, dy * sy / 2
                    corners.append((c[0] + cy * x - sy_ * y, c[1] + sy_ * x + cy * y))
                ax.add_patch(Polygon(corners, closed=True, color="0.45", lw=0))
            else:
                ax.add_patch(Polygon([(c[1] - sy / 2, c[2] - sz / 2), (c[1] + sy / 2, c[2] - sz / 2),
                                      (c[1] + sy / 2, c[2] + sz / 2), (c[1] - sy / 2, c[2] + sz / 2)],
                                     closed=True, color="0.45", alpha=0.08, lw=0))
        elif ob["type"] in ("cylinder", "sphere"):
            r = ob["radius"]
            if view == "xy":
                ax.add_patch(Circle((c[0], c[1]), r, color="0.45", lw=0))
            else:
                h = ob.get("height", 2 * r) / 2
                ax.add_patch(Polygon([(c[1] - r, c[2] - h), (c[1] + r, c[2] - h), (c[1] + r, c[2] + h),
                                      (c[1] - r, c[2] + h)], closed=True, color="0.45", alpha=0.08, lw=0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", required=True)
    ap.add_argument("--result", action="append", default=[])
    ap.add_argument("--flight")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()

    with open(args.scene) as f:
        scene = json.load(f)
    lo, hi = scene["bounds"]["min"], scene["bounds"]["max"]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 8), gridspec_kw={"width_ratios": [1, 1.3]})
    for a, view in ((ax, "xy"), (ax2, "yz")):
        draw_obstacles(a, scene, view)
    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for i, path in enumerate(args.result):
        with open(path) as f:
            res = json.load(f)
        if not res.get("trajectory", {}).get("segments"):
            continue
        pts = sample_trajectory(res)
        label = f'{res.get("planner", "?")} ({res.get("status", "?")})'
        m = res.get("metrics", {})
        if "cost_over_rho" in m:
            label += f', cost/rho {m["cost_over_rho"]:.2f}'
        col = colors[i % len(colors)]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color=col, lw=1.6, label=label)
        ax2.plot([p[1] for p in pts], [p[2] for p in pts], color=col, lw=1.2)
    if args.flight:
        with open(args.flight) as f:
            rows = list(csv.DictReader(f))
        if rows and "x_m" in rows[0]:
            ax.plot([float(r["x_m"]) for r in rows], [float(r["y_m"]) for r in rows], "k--", lw=0.8, label="flown")
            ax2.plot([float(r["y_m"]) for r in rows], [float(r["z_m"]) for r in rows], "k--", lw=0.8)
        # The flight's closest approach, from the summary.json beside the log (fly writes both).
        summary_path = os.path.join(os.path.dirname(args.flight), "summary.json")
        if os.path.exists(summary_path):
            with open(summary_path) as f:
                fl = json.load(f)
            c = fl.get("closest_approach_position")
            if c and fl.get("min_clearance_m") is not None:
                label = (f'closest approach {fl["min_clearance_m"]:.3f} m at t = {fl["closest_approach_t_s"]:.2f} s'
                         + (" (contact)" if fl.get("contact") else ""))
                ax.plot(c[0], c[1], "mx", ms=10, mew=2, label=label)
                ax2.plot(c[1], c[2], "mx", ms=10, mew=2)
    if "start" in scene:
        ax.plot(scene["start"][0], scene["start"][1], "go", ms=8, label="start")
        ax.plot(scene["goal"][0], scene["goal"][1], "r*", ms=12, label="goal")
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f'{scene.get("name", "scene")} (seed {scene.get("seed", "?")}): top view')
    ax.legend(loc="upper left", fontsize=7)
    ax2.set_xlim(lo[1], hi[1])
    ax2.set_ylim(lo[2], hi[2])
    ax2.set_xlabel("y [m]")
    ax2.set_ylabel("z [m]")
    ax2.set_title("side view (obstacles faint)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    sys.exit(main())
