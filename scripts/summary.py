#!/usr/bin/python3
"""Prints the main job's summary from result.json (plan) and summary.json (flight)."""
import json
import sys


def main():
    with open(sys.argv[1]) as f:
        res = json.load(f)
    m = res.get("metrics", {})
    margin = (f'auto (clearance up to {res["clearance_target_m"]} m where the free space allows)'
              if res.get("clearance_target_m", 0) > 0 else f'{res.get("safety_margin_m", 0)} m')
    print(f'plan:   status {res.get("status")}, planner {res.get("planner")}, seed {res.get("seed")}, '
          f'margin {margin}')
    keys = [("planning_time_s", "planning time [s]"), ("first_solution_time_s", "first solution [s]"),
            ("refine_time_s", "refine time [s]"), ("cost_over_rho", "cost/rho (= paper's cost/100)"),
            ("duration_s", "duration [s]"), ("length_m", "length [m]"), ("jerk_integral", "jerk integral"),
            ("max_speed", "max |v| [m/s]"), ("max_acc", "max |a| [m/s^2]"), ("max_jerk", "max |j| [m/s^3]"),
            ("min_clearance_m", "min clearance [m]"), ("ro_calls", "RO calls"), ("ro_successes", "RO successes")]
    for k, label in keys:
        if k in m:
            v = m[k]
            print(f"  {label:32s} {v:.4g}" if isinstance(v, float) else f"  {label:32s} {v}")
    if len(sys.argv) > 2:
        with open(sys.argv[2]) as f:
            fl = json.load(f)
        print("flight:")
        for k, v in fl.items():
            if isinstance(v, (int, float)):
                print(f"  {k:32s} {v:.4g}" if isinstance(v, float) else f"  {k:32s} {v}")


if __name__ == "__main__":
    main()
