#!/usr/bin/python3
"""Draws a plan: the scene's top and side views with the trajectory coloured by speed (a result's
front-end trajectory, when it has one, thin beside it; further --result files in their own colours),
|v|, |a|, |j| over time against the result's limits, and for a flight the flown path and the
tracking error over time.

usage: plot_result.py [--scene SCENE.json] --result RESULT.json [--result OTHER.json ...]
                      [--flight FLIGHT_LOG.csv] --out PICTURE.png

Without --scene the views span the trajectories (no obstacles). `ompl_kino_ro plan|fly --plot FILE.png`
runs it. Run it with /usr/bin/python3 (Debian's, which has matplotlib). Exit status 3 (with the reason
on stderr) when matplotlib is missing, 1 for an unreadable input.
"""
import argparse
import csv
import json
import os
import math
import sys

EXIT_TOOL_MISSING = 3  # the status `ompl_kino_ro plan|fly --plot` reads as "no matplotlib"
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
    from matplotlib.patches import Circle, Polygon  # noqa: E402
except ImportError as e:
    print(f"plot_result.py: {e} for {sys.executable} (Debian: apt-get install python3-matplotlib, and run it "
          "with /usr/bin/python3): no picture written", file=sys.stderr)
    sys.exit(EXIT_TOOL_MISSING)


def derivative(c, order, t):
    """d^order/dt^order of sum c_i t^i (ascending powers) at t."""
    total = 0.0
    for i in range(order, len(c)):
        total += math.perm(i, order) * c[i] * t ** (i - order)
    return total


def sample_trajectory(trajectory, dt=0.02):
    """Samples (time, position, |v|, |a|, |j|) every ~dt s along a result's trajectory object."""
    out = []
    t0 = 0.0
    for seg in trajectory["segments"]:
        T = seg["duration"]
        c = seg["coefficients"]
        n = max(2, int(math.ceil(T / dt)) + 1)
        for k in range(n):
            t = T * k / (n - 1)
            norms = [math.sqrt(sum(derivative(c[axis], order, t) ** 2 for axis in range(3))) for order in (1, 2, 3)]
            out.append((t0 + t, [derivative(c[axis], 0, t) for axis in range(3)], *norms))
        t0 += T
    return out


def speed_line(ax, xs, ys, speeds, vmax, lw, ls="solid"):
    """A polyline coloured by speed (0 .. vmax m/s)."""
    points = list(zip(xs, ys))
    segments = [[points[i], points[i + 1]] for i in range(len(points) - 1)]
    lc = LineCollection(segments, cmap="viridis", norm=plt.Normalize(0.0, vmax), linewidths=lw, linestyles=ls)
    lc.set_array(speeds[:-1])
    ax.add_collection(lc)
    return lc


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
    """The obstacles as one patch collection (thousands of single patches take matplotlib minutes)."""
    z0, z1 = scene["bounds"]["min"][2], scene["bounds"]["max"][2]
    patches = []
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
                patches.append(Polygon(corners, closed=True))
            else:
                patches.append(Polygon([(c[1] - sy / 2, c[2] - sz / 2), (c[1] + sy / 2, c[2] - sz / 2),
                                        (c[1] + sy / 2, c[2] + sz / 2), (c[1] - sy / 2, c[2] + sz / 2)], closed=True))
        elif ob["type"] in ("cylinder", "sphere"):
            r = ob["radius"]
            if view == "xy":
                patches.append(Circle((c[0], c[1]), r))
            else:
                h = ob.get("height", 2 * r) / 2
                patches.append(Polygon([(c[1] - r, c[2] - h), (c[1] + r, c[2] - h), (c[1] + r, c[2] + h),
                                        (c[1] - r, c[2] + h)], closed=True))
    if patches:
        ax.add_collection(PatchCollection(patches, facecolor="0.45", edgecolor="none",
                                          alpha=None if view == "xy" else 0.08))


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_result.py: {path}: {e}", file=sys.stderr)
        sys.exit(1)


def trajectory_bounds(results, margin_m=1.0):
    """The box around every result's trajectory (with a margin), for a picture without a scene."""
    points = [p[1] for res in results if res.get("trajectory", {}).get("segments")
              for p in sample_trajectory(res["trajectory"], dt=0.1)]
    if not points:
        return [-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]
    return ([min(p[k] for p in points) - margin_m for k in range(3)],
            [max(p[k] for p in points) + margin_m for k in range(3)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene")
    ap.add_argument("--result", action="append", default=[])
    ap.add_argument("--flight")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()

    results = [read_json(path) for path in args.result]
    if args.scene:
        scene = read_json(args.scene)
    else:
        lo, hi = trajectory_bounds(results)
        scene = {"name": "no scene given", "bounds": {"min": lo, "max": hi}, "obstacles": []}
    if results and "start" in results[0] and "goal" in results[0]:  # the planned problem (--start/--goal)
        scene["start"], scene["goal"] = results[0]["start"], results[0]["goal"]
    lo, hi = scene["bounds"]["min"], scene["bounds"]["max"]
    fig = plt.figure(figsize=(13, 10))
    grid = fig.add_gridspec(2, 2, width_ratios=[1, 1.3], height_ratios=[2.2, 1])
    ax, ax2 = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    ax_lim, ax_err = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    for a, view in ((ax, "xy"), (ax2, "yz")):
        draw_obstacles(a, scene, view)
    colors = ["tab:orange", "tab:green", "tab:red", "tab:purple"]
    colorbar = None
    for i, res in enumerate(results):
        if not res.get("trajectory", {}).get("segments"):
            continue
        samples = sample_trajectory(res["trajectory"])
        xs, ys, zs = ([p[1][k] for p in samples] for k in range(3))
        label = f'{res.get("planner", "?")} ({res.get("status", "?")})'
        m = res.get("metrics", {})
        if "cost_over_rho" in m:
            label += f', cost/rho {m["cost_over_rho"]:.2f}'
        limits = res.get("limits", {})
        if i == 0:  # the main result: coloured by speed, with its limits panel
            vmax = limits.get("v_max", max(p[2] for p in samples))
            speeds = [p[2] for p in samples]
            lc = speed_line(ax, xs, ys, speeds, vmax, 2.0)
            speed_line(ax2, ys, zs, speeds, vmax, 1.6)
            ax.plot([], [], color=plt.get_cmap("viridis")(0.7), lw=2, label=label)
            colorbar = fig.colorbar(lc, ax=ax2, fraction=0.04, pad=0.02)
            colorbar.set_label("speed [m/s]")
            if res.get("front_end_trajectory", {}).get("segments"):
                fe = sample_trajectory(res["front_end_trajectory"])
                fe_speeds = [p[2] for p in fe]
                speed_line(ax, [p[1][0] for p in fe], [p[1][1] for p in fe], fe_speeds, vmax, 1.0, "dotted")
                speed_line(ax2, [p[1][1] for p in fe], [p[1][2] for p in fe], fe_speeds, vmax, 0.8, "dotted")
                ax.plot([], [], color=plt.get_cmap("viridis")(0.7), lw=1.0, ls=":",
                        label="front-end (before refinement)")
            ts = [p[0] for p in samples]
            for k, (name, key, col) in enumerate((("|v| [m/s]", "v_max", "tab:blue"), ("|a| [m/s²]", "a_max", "tab:orange"),
                                                  ("|j| [m/s³]", "j_max", "tab:green"))):
                ax_lim.plot(ts, [p[2 + k] for p in samples], color=col, lw=1.2, label=name)
                if key in limits:
                    ax_lim.axhline(limits[key], color=col, lw=0.8, ls="--")
            ax_lim.set_xlabel("t [s]")
            ax_lim.set_title("|v|, |a|, |j| against their limits (dashed)")
            ax_lim.legend(loc="upper right", fontsize=7)
        else:
            col = colors[(i - 1) % len(colors)]
            ax.plot(xs, ys, color=col, lw=1.2, label=label)
            ax2.plot(ys, zs, color=col, lw=1.0)
    if args.flight:
        with open(args.flight) as f:
            rows = list(csv.DictReader(f))
        if rows and "x_m" in rows[0]:
            ax.plot([float(r["x_m"]) for r in rows], [float(r["y_m"]) for r in rows], "k--", lw=0.8,
                    label="flown (reference: the coloured trajectory)")
            ax2.plot([float(r["y_m"]) for r in rows], [float(r["z_m"]) for r in rows], "k--", lw=0.8)
        if rows and "tracking_error_m" in rows[0]:
            ax_err.plot([float(r["t_s"]) for r in rows], [1e3 * float(r["tracking_error_m"]) for r in rows], "k", lw=1.0)
            ax_err.set_xlabel("t [s]")
            ax_err.set_ylabel("|p − p_ref| [mm]")
            ax_err.set_title("flight: tracking error")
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
    if not args.flight:
        ax_err.axis("off")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    sys.exit(main())
