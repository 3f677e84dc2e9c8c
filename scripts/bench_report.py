#!/usr/bin/python3
"""The report step of `ompl_kino_ro bench` (docs/benchmark.md).

    /usr/bin/python3 scripts/bench_report.py DIR [--statistics /usr/bin/ompl_benchmark_statistics]
                                                 [--db DIR/benchmark.db] [--no-figures] [--no-db]

Builds ONE SQLite database from every DIR/*.log with ompl_benchmark_statistics (an existing one is
replaced), then writes DIR/report.md (our numbers beside the paper's tables) and the PNG figures.
Logs of several shards (or suites) copied into one folder give one merged database and report.

Exit status: 0 done; 1 an error (no logs, the statistics script failed, an unreadable database);
3 a tool is missing (the statistics script, or matplotlib/numpy: then the report has no figures).
"""
import argparse
import glob
import json
import math
import os
import platform
import sqlite3
import subprocess
import sys

# Paper Table "Front-end comparison results" (tab:front_end_data); F./C./W. = our forest/cave/corridor.
# Per row: time ms, length m, duration s, cost/100 (= our J/rho), success %; each (F, C, W).
PAPER_FRONTEND = [
    ("kRRT*-w/ (Row 1)", "kRRTstar_RO", [(46.5, 1444.5, 2075.6), (66.9, 66.8, 64.9), (19.4, 19.5, 18.9),
                                         (24.31, 24.88, 23.45), (100.0, 84.33, 96.67)]),
    ("kRRT*-w/o (Row 2)", "kRRTstar_noRO", [(60.6, 1678.6, 2548.7), (67.9, 67.5, 65.3), (20.0, 19.8, 18.4),
                                            (24.78, 24.70, 22.76), (99.33, 75.67, 74.33)]),
    ("kFMT*-w/ (Row 3)", "kFMTstar_RO", [(1610.4, 1127.9, 1888.6), (64.8, 67.3, 65.0), (17.8, 20.5, 19.1),
                                (22.28, 26.83, 24.82), (81.67, 96.33, 44.00)]),
    ("kFMT*-w/o (Row 4)", "kFMTstar_noRO", [(1524.9, 1127.0, 1885.1), (65.0, 67.5, 65.2), (17.6, 20.3, 19.1),
                                 (21.52, 25.40, 23.80), (89.00, 94.67, 32.67)]),
    ("kA* (Row 5)", "kAstar", [(6979.9, 89802.0, 37624.0), (64.1, 71.6, 64.1), (13.1, 16.1, 13.4),
                           (14.16, 18.71, 14.58), (100.0, 81.00, 98.33)]),
]
# Paper Table "Back-end comparison results" (tab:back-end): time ms, iterations, length m,
# jerk integral m^2/s^5, success %; each (F, C, W).
PAPER_BACKEND = [
    ("Proposed", "Proposed", [(0.27, 0.84, 0.79), (2.0, 5.1, 7.9), (64.1, 71.7, 66.8), (132.1, 187.9, 171.5),
                              (97.33, 94.00, 89.33)]),
    ("Base 1", [("Base 1", "Base1"), ("Base 1, w to 100 (reference sweep)", "Base1_ref")],
     [(0.47, 1.16, 0.69), (8.1, 10.9, 10.9), (64.3, 72.9, 67.4), (215.3, 584.8, 437.2), (94.67, 76.67, 55.33)]),
    ("Base 2", "Base2", [(0.58, 1.71, 1.04), (2.9, 3.2, 3.5), (64.9, 72.9, 67.8), (171.5, 331.8, 237.4),
                         (97.00, 88.33, 95.67)]),
    ("Base 3", "Base3", [(12.1, 20.1, 13.0), (8.2, 8.1, 8.9), (65.0, 72.4, 66.9), (573.7, 721.6, 930.4),
                         (62.33, 92.67, 21.33)]),
]
# The paper's text: Base 3 "requires a distance field computed a prior (about 150ms in the test cases)".
PAPER_DISTANCE_FIELD_MS = {"Base 3": "~150"}
SCENE_COLUMN = {"forest": 0, "cave": 1, "corridor": 2}  # paper F. / C. / W.
FRONTEND_PLANNERS = ["kRRTstar_RO", "kRRTstar_noRO", "kFMTstar_RO", "kFMTstar_noRO", "RRT", "SST", "KPIECE1", "EST",
                     "PDST", "pipeline_RRTstar",
                     "pipeline_InformedRRTstar", "pipeline_BITstar", "kAstar"]
BACKEND_PLANNERS = ["Proposed", "Base1", "Base1_ref", "Base2", "Base3"]


def fmt(v, digits=1):
    if v is None or (isinstance(v, float) and (math.isnan(v) or math.isinf(v))):
        return "—"
    return f"{v:.{digits}f}"


def mean(xs):
    xs = [x for x in xs if x is not None]
    return sum(xs) / len(xs) if xs else None


def median(xs):
    xs = sorted(x for x in xs if x is not None)
    if not xs:
        return None
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def machine():
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{os.cpu_count()} logical cores, {model}"


def build_db(out_dir, db, statistics, python):
    logs = sorted(glob.glob(os.path.join(out_dir, "*.log")))
    if not logs:
        print(f"bench_report: no .log files in {out_dir}", file=sys.stderr)
        sys.exit(1)
    if not os.path.isfile(statistics):
        print(f"bench_report: {statistics} not found (ompl_benchmark_statistics): no database, no report",
              file=sys.stderr)
        sys.exit(3)
    if os.path.exists(db):
        os.remove(db)
    proc = subprocess.run([python, statistics] + logs + ["-d", db], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(out_dir, "statistics.out"), "w") as f:
        f.write(proc.stdout)
    if proc.returncode != 0 or not os.path.isfile(db):
        print(f"bench_report: ompl_benchmark_statistics failed (exit {proc.returncode}); see "
              f"{os.path.join(out_dir, 'statistics.out')}", file=sys.stderr)
        sys.exit(1)
    print(f"bench_report: {len(logs)} log(s) -> {db}")
    return logs


def columns(conn, table):
    return {row[1] for row in conn.execute(f"PRAGMA table_info({table})")}


def load_runs(conn, suite):
    """Rows of one suite: dicts with experiment scene/seed/rho, planner name and every run column."""
    ecols = columns(conn, "experiments")
    if "suite" not in ecols:
        return []
    rcols = sorted(columns(conn, "runs"))
    sel = ", ".join(f"r.\"{c}\"" for c in rcols)
    q = (f"SELECT e.scene, e.scene_seed, e.rho, e.timelimit, p.name, {sel} FROM runs r "
         f"JOIN experiments e ON r.experimentid = e.id "
         f"JOIN plannerConfigs p ON r.plannerid = p.id WHERE e.suite = ?")
    out = []
    for row in conn.execute(q, (suite,)):
        d = dict(zip(["scene", "seed", "rho", "budget_s", "planner"] + rcols, row))
        d["planner"] = d["planner"].replace("control_", "", 1).replace("geometric_", "", 1)
        out.append(d)
    return out


def scenes_of(runs):
    order = ["forest", "cave", "corridor", "walls"]
    present = {r["scene"] for r in runs}
    return [s for s in order if s in present] + sorted(present - set(order))


def rate(xs):
    xs = [x for x in xs]
    return 100.0 * sum(1 for x in xs if x) / len(xs) if xs else None


def save_figure(plt, fig, figs, out_dir, name, caption):
    """Writes `fig` to out_dir/name, closes it and lists it (with its caption) for the report."""
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)
    figs.append((name, caption))


def time_ms(run, key):
    """A run's time property `key` (seconds; negative or missing = never reached) in ms, else None."""
    v = run.get(key)
    return 1e3 * v if v is not None and v >= 0 else None


def frontend_section(runs, figs, plt, out_dir):
    lines = ["## Front-end (`--suite frontend`)", "",
             "One experiment per scene and trial seed (the seed draws the obstacles and the start/goal offset; the paper "
             "varied start and goal on fixed maps), one "
             "run per planner. *Time to exact* is the headline: the time until the first solution that passed the "
             "independent check against the problem (kRRT\\*'s `first exact solution time`; kFMT\\*, kA\\*, control::RRT, "
             "KPIECE1, EST and PDST stop at their first solution and check it, so their run time; the geometric "
             "pipelines run their geometric planner for 80 % of the budget, then spline, refine and check, so their run "
             "time; control::SST runs to the limit and has no "
             "first-solution time, so its run time is shown in brackets). *Search* is kRRT\\*'s time to its first "
             "solution before that check (`first solution time`). The paper's *Planning Time* is the "
             "time to a solution (its code has no separate check). Exact = OMPL exact solution; validated = it also passed the independent "
             "re-validation (exact limits, FCL every 1 ms, end states). Length, duration, cost/ρ (= paper "
             "Cost/100) and ∫|j|² are means over validated runs. Approximate = OMPL approximate solution (the goal "
             "region not reached; the goal distance is OMPL's `solution difference` in the state metric).", ""]
    budgets = {}
    for r in runs:
        budgets.setdefault(r["planner"], set()).add(r.get("budget_s"))
    lines += ["Budgets (the experiment's time limit per run, wall clock; planner parameters such as kA\\*'s "
              "`max_cpu_time` are in each log's planner configuration): " + "; ".join(
        f"{p} {', '.join(fmt(b, 1) + ' s' for b in sorted(x for x in bs if x is not None))}"
        for p, bs in sorted(budgets.items())) + ".", ""]
    hdr = ("| scene | method | n | time to exact median ms | time to exact mean ms | search median ms | exact % "
           "| validated % | length m | duration s | cost/ρ | ∫\\|j\\|² | min clearance m "
           "| approximate % (mean goal distance) |")
    sep = "|" + "---|" * 14
    for scene in scenes_of(runs):
        lines += [f"### {scene}", "", hdr, sep]
        col = SCENE_COLUMN.get(scene)
        for planner in FRONTEND_PLANNERS + sorted({r["planner"] for r in runs} - set(FRONTEND_PLANNERS)):
            rs = [r for r in runs if r["scene"] == scene and r["planner"] == planner]
            if not rs:
                continue
            search = "—"
            if planner.startswith("kRRTstar"):
                t = [time_ms(r, "first_exact_solution_time") for r in rs]
                tmed, tmean = fmt(median(t)), fmt(mean(t))
                search = fmt(median([time_ms(r, "first_solution_time") for r in rs]))
            elif planner == "SST":
                t = [1e3 * r["time"] for r in rs if r.get("solved")]
                tmed, tmean = f"({fmt(median(t))})", f"({fmt(mean(t))})"
            else:
                t = [1e3 * r["time"] for r in rs if r.get("solved")]
                tmed, tmean = fmt(median(t)), fmt(mean(t))
            ok = [r for r in rs if r.get("validated")]
            lines.append(
                f"| {scene} | ours {planner} | {len(rs)} | {tmed} | {tmean} | {search} "
                f"| {fmt(rate([r.get('solved') for r in rs]))} "
                f"| {fmt(rate([r.get('validated') for r in rs]))} | {fmt(mean([r.get('trajectory_length') for r in ok]))} "
                f"| {fmt(mean([r.get('trajectory_duration') for r in ok]))} "
                f"| {fmt(mean([r.get('cost_over_rho') for r in ok]), 2)} "
                f"| {fmt(mean([r.get('jerk_integral') for r in ok]))} "
                f"| {fmt(mean([r.get('min_clearance') for r in ok]), 3)} "
                f"| {fmt(rate([r.get('approximate_solution') for r in rs]))} "
                f"({fmt(mean([r.get('solution_difference') for r in rs if r.get('approximate_solution')]), 2)}) |")
            for label, ours, vals in PAPER_FRONTEND:
                if ours == planner and col is not None:
                    lines.append(f"| {scene} | paper {label} | 300 | — | {vals[0][col]} | — | — | {vals[4][col]} "
                                 f"| {vals[1][col]} | {vals[2][col]} | {vals[3][col]} | — | — | — |")
        if col is not None:
            for label, ours, vals in PAPER_FRONTEND:
                if ours is None:
                    lines.append(f"| {scene} | paper {label} | 300 | — | {vals[0][col]} | — | — | {vals[4][col]} "
                                 f"| {vals[1][col]} | {vals[2][col]} | {vals[3][col]} | — | — | — |")
                    lines.append(f"| {scene} | ours {label.split(' ')[0]} | not implemented | | | | | | | | | | | |")
        lines.append("")
    if plt is not None and runs:
        scenes = scenes_of(runs)
        planners = [p for p in FRONTEND_PLANNERS if any(r["planner"] == p for r in runs)]
        fig, ax = plt.subplots(figsize=(7, 3.5))
        width = 0.8 / max(1, len(planners))
        for i, p in enumerate(planners):
            vals = [rate([r.get("validated") for r in runs if r["scene"] == s and r["planner"] == p]) or 0.0
                    for s in scenes]
            ax.bar([j + i * width for j in range(len(scenes))], vals, width, label=p)
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(scenes))])
        ax.set_xticklabels(scenes)
        ax.set_ylabel("validated success %")
        ax.set_ylim(0, 105)
        ax.legend(fontsize=8)
        ax.set_title("Front-end: validated success rate")
        save_figure(plt, fig, figs, out_dir, "frontend_success.png", "Front-end validated success rate per scene")
        fig, axes = plt.subplots(1, len(scenes), figsize=(3.5 * len(scenes), 3.5), squeeze=False)
        for ax, s in zip(axes[0], scenes):
            data, labels = [], []
            for p in planners:
                rs = [r for r in runs if r["scene"] == s and r["planner"] == p]
                if p.startswith("kRRTstar"):
                    t = [v for v in (time_ms(r, "first_exact_solution_time") for r in rs) if v is not None]
                else:
                    t = [1e3 * r["time"] for r in rs if r.get("solved")]
                data.append(t if t else [float("nan")])
                labels.append(p.replace("kRRTstar_", "kRRT*\n"))
            ax.boxplot(data)
            ax.set_xticks(range(1, len(labels) + 1))
            ax.set_xticklabels(labels, fontsize=7)
            if any(v > 0 for d in data for v in d):  # a log axis needs a positive time (NaN compares False)
                ax.set_yscale("log")
            ax.set_title(s)
            ax.set_ylabel("time to exact solution (ms)")
        save_figure(plt, fig, figs, out_dir, "frontend_time.png",
                    "Front-end time to the first exact solution (solved runs; SST: run time)")
    return lines


def best_known_costs(runs, out_dir):
    """DIR/best_known_costs.json and a report table: per frontend scene and trial seed, the kinodynamic
    A*'s validated cost/ρ (the reference cost) and the cheapest validated cost/ρ of any planner."""
    entries = []
    for scene in scenes_of(runs):
        for seed in sorted({r["seed"] for r in runs if r["scene"] == scene}):
            rs = [r for r in runs if r["scene"] == scene and r["seed"] == seed]
            ka = [r for r in rs if r["planner"] == "kAstar"]
            ok = [r for r in rs if r.get("validated") and r.get("cost_over_rho") is not None]
            best = min(ok, key=lambda r: r["cost_over_rho"]) if ok else None
            e = {"scene": scene, "seed": seed, "kastar_cost_over_rho": None, "kastar_status": "not run",
                 "kastar_time_s": None, "kastar_cpu_time_s": None, "best_cost_over_rho": best["cost_over_rho"] if best else None,
                 "best_planner": best["planner"] if best else None}
            if ka:
                k = ka[0]
                e["kastar_time_s"] = k.get("time")
                e["kastar_cpu_time_s"] = k.get("solve_cpu_time")
                if k.get("validated"):
                    e["kastar_status"] = "validated"
                    e["kastar_cost_over_rho"] = k.get("cost_over_rho")
                elif k.get("solved"):
                    e["kastar_status"] = "exact, not validated"
                elif k.get("exhausted"):
                    e["kastar_status"] = "no solution (search space exhausted)"
                else:
                    e["kastar_status"] = "no solution in the budget"
            entries.append(e)
    if not entries:
        return []
    with open(os.path.join(out_dir, "best_known_costs.json"), "w") as f:
        json.dump({"cost": "J/rho (= the paper's Cost/100)", "reference_planner": "kAstar",
                   "note": "kastar_cost_over_rho: the kinodynamic A*'s validated cost, the best-known cost "
                           "reference; best_cost_over_rho: the cheapest validated cost of any frontend planner "
                           "in the same experiment", "trials": entries}, f, indent=1)
    lines = ["### Kinodynamic A* against the paper's kA* (issue 11 targets)", "",
             "Medians over the trials (a trial without a validated solution counts as failed for the success "
             "rate; cost/ρ and times over validated trials; kA* runs until its search finishes, so its time is its "
             "run time; CPU = the solving thread's CPU time, which on a loaded machine is much less than the wall "
             "time). Target: median cost/ρ <= 1.1 x the paper's and median time <= 1/10 of the paper's.", "",
             "| scene | trials | validated % | median cost/ρ | paper cost/100 | ratio | median time ms | median CPU ms "
             "| paper ms | time ratio (CPU) |", "|---|---|---|---|---|---|---|---|---|---|"]
    paper_ka = next(vals for label, ours, vals in PAPER_FRONTEND if ours == "kAstar")
    for scene in scenes_of(runs):
        es = [e for e in entries if e["scene"] == scene and e["kastar_status"] != "not run"]
        col = SCENE_COLUMN.get(scene)
        if not es:
            continue
        costs = [e["kastar_cost_over_rho"] for e in es if e["kastar_status"] == "validated"]
        times = [1e3 * e["kastar_time_s"] for e in es if e["kastar_status"] == "validated"]
        cpus = [1e3 * e["kastar_cpu_time_s"] for e in es
                if e["kastar_status"] == "validated" and e["kastar_cpu_time_s"] is not None]
        pc = paper_ka[3][col] if col is not None else None
        pt = paper_ka[0][col] if col is not None else None
        mc, mt, mcpu = median(costs), median(times), median(cpus)
        lines.append(f"| {scene} | {len(es)} | {fmt(100.0 * len(costs) / len(es))} | {fmt(mc, 2)} | {fmt(pc, 2)} "
                     f"| {fmt(mc / pc if mc is not None and pc else None, 3)} | {fmt(mt)} | {fmt(mcpu)} | {fmt(pt)} "
                     f"| {fmt(mt / pt if mt is not None and pt else None, 3)} "
                     f"({fmt(mcpu / pt if mcpu is not None and pt else None, 3)}) |")
    lines += ["", "### Best-known cost per trial (`best_known_costs.json`)", "",
             "| scene | seed | kA* cost/ρ | kA* status | kA* time s | kA* CPU s | best cost/ρ | by |",
             "|---|---|---|---|---|---|---|---|"]
    for e in entries:
        lines.append(f"| {e['scene']} | {e['seed']} | {fmt(e['kastar_cost_over_rho'], 3)} | {e['kastar_status']} "
                     f"| {fmt(e['kastar_time_s'], 2)} | {fmt(e['kastar_cpu_time_s'], 2)} | {fmt(e['best_cost_over_rho'], 3)} | {e['best_planner'] or '—'} |")
    return lines + [""]


def backend_section(runs, skipped, figs, plt, out_dir):
    lines = ["## Back-end (`--suite backend`)", "",
             "Per scene and trial seed the front-end (kRRT\\* with RO, `--time`) plans once; the refiners then "
             "refine that same trajectory as OMPL planners (`adapters::RefinerPlanner`). Time is the refiner's own "
             "wall time (`refine time`; CPU = the refining thread's CPU time, `refine cpu time`, less exposed to "
             "preemption on a loaded machine); success = refiner success and the independent re-validation passed "
             "(only then is the solution exact). Iterations = QP solves (Base 3: NLopt objective evaluations). "
             "Length and ∫|j|² are means over successes. Distance field = the build time of the distance field a "
             "refiner needs before it can run (Base 3; built once per world, not part of its refine time), median "
             "over the trials.", ""]
    if skipped:
        lines += [f"Trials without a validated front-end trajectory (not refined): {len(skipped)} — " +
                  ", ".join(sorted(skipped)), ""]
    hdr = ("| scene | method | n | time median ms | time mean ms | CPU mean ms | iterations | length m | ∫\\|j\\|² "
           "| success % | distance field ms |")
    sep = "|" + "---|" * 11
    for scene in scenes_of(runs):
        col = SCENE_COLUMN.get(scene)
        lines += [f"### {scene}", ""]
        fe = {}
        for r in runs:
            if r["scene"] == scene:
                fe[r["seed"]] = (r.get("input_length"), r.get("input_jerk_integral"))
        lines += [f"Front-end inputs: {len(fe)}, mean length {fmt(mean([v[0] for v in fe.values()]))} m, "
                  f"mean ∫|j|² {fmt(mean([v[1] for v in fe.values()]))}.", "", hdr, sep]
        for label, ours, vals in PAPER_BACKEND:
            # ours: a planner name, None (not implemented) or [(label, name), ...] (variants; a
            # variant after the first is listed only if the database has runs of it).
            variants = ours if isinstance(ours, list) else ([(label, ours)] if ours is not None else [])
            for k, (vlabel, name) in enumerate(variants):
                rs = [r for r in runs if r["scene"] == scene and r["planner"] == name]
                if k > 0 and not rs:
                    continue
                ok = [r for r in rs if r.get("solved") and r.get("validated")]
                t = [1e3 * r["refine_time"] for r in rs if r.get("refine_time") is not None]
                cpu = [1e3 * r["refine_cpu_time"] for r in rs if r.get("refine_cpu_time") is not None]
                df = [1e3 * r["distance_field_time"] for r in rs if r.get("distance_field_time")]
                lines.append(f"| {scene} | ours {vlabel} | {len(rs)} | {fmt(median(t), 2)} | {fmt(mean(t), 2)} "
                             f"| {fmt(mean(cpu), 2) if cpu else '—'} | {fmt(mean([r.get('iterations') for r in rs]))} "
                             f"| {fmt(mean([r.get('trajectory_length') for r in ok]))} "
                             f"| {fmt(mean([r.get('jerk_integral') for r in ok]))} "
                             f"| {fmt(rate([r.get('solved') and r.get('validated') for r in rs]))} "
                             f"| {fmt(median(df)) if df else '—'} |")
            if not variants:
                lines.append(f"| {scene} | ours {label} | not implemented | | | | | | | | |")
            if col is not None:
                lines.append(f"| {scene} | paper {label} | 300 | — | {vals[0][col]} | — | {vals[1][col]} | {vals[2][col]} "
                             f"| {vals[3][col]} | {vals[4][col]} | {PAPER_DISTANCE_FIELD_MS.get(label, '—')} |")
        lines.append("")
    if plt is not None and runs:
        scenes = scenes_of(runs)
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
        width = 0.8 / len(BACKEND_PLANNERS)
        for i, p in enumerate(BACKEND_PLANNERS):
            vals = [rate([r.get("solved") and r.get("validated") for r in runs
                          if r["scene"] == s and r["planner"] == p]) or 0.0 for s in scenes]
            axes[0].bar([j + i * width for j in range(len(scenes))], vals, width, label=p)
        axes[0].set_xticks([j + 0.4 - width / 2 for j in range(len(scenes))])
        axes[0].set_xticklabels(scenes)
        axes[0].set_ylim(0, 105)
        axes[0].set_ylabel("success %")
        axes[0].legend(fontsize=8)
        data, labels = [], []
        for s in scenes:
            for p in BACKEND_PLANNERS:
                t = [1e3 * r["refine_time"] for r in runs if r["scene"] == s and r["planner"] == p and
                     r.get("refine_time") is not None]
                data.append(t if t else [float("nan")])
                labels.append(f"{s[:4]}\n{p}")
        axes[1].boxplot(data)
        axes[1].set_xticks(range(1, len(labels) + 1))
        axes[1].set_xticklabels(labels, fontsize=6)
        axes[1].set_yscale("log")
        axes[1].set_ylabel("refine time (ms)")
        fig.suptitle("Back-end refiners on the same front-end trajectories")
        save_figure(plt, fig, figs, out_dir, "backend.png", "Back-end success rate and refine time")
    return lines


def convergence_section(conn, runs, figs, plt, np, out_dir):
    lines = ["## Convergence (`--suite convergence`)", "",
             "The walls scene (the paper's 30 × 30 × 3 m box split by two walls with gaps), kRRT\\* with and "
             "without RO, one run per planner and trial seed for `--time` s; Benchmark samples the `best cost` "
             "progress property every `--progress-period` s. Shown: the median over runs of the best J/ρ so far "
             "(a run without a solution yet counts as +∞, so the median is defined once half the runs have "
             "one), and the share of runs with a solution. The paper shows this study as a figure only "
             "(Fig. \"kRRT* w/ RO has a higher convergence rate\", 100 trials of 10 s): no numbers to put beside ours.", ""]
    pcols = columns(conn, "progress")
    if "best_cost" not in pcols:
        return lines + ["No progress data in the database.", ""]
    series = {}
    for runid, planner, rho, t, cost in conn.execute(
            "SELECT pr.runid, p.name, e.rho, pr.time, pr.best_cost FROM progress pr JOIN runs r ON pr.runid = r.id "
            "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
            "WHERE e.suite = 'convergence' ORDER BY pr.runid, pr.time"):
        planner = planner.replace("control_", "", 1)
        c = cost / rho if cost is not None and rho else None
        if c is not None and (math.isinf(c) or c > 1e12):
            c = None
        series.setdefault(planner, {}).setdefault(runid, []).append((t, c))
    if not series:
        return lines + ["No convergence runs in the database.", ""]
    tmax = max(t for runs_ in series.values() for s in runs_.values() for t, _ in s)
    checkpoints = [t for t in (0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 60) if t <= tmax + 1e-9]

    def value_at(samples, t):
        v = None
        for ts, c in samples:
            if ts > t + 1e-9:
                break
            if c is not None:
                v = c
        return v

    def median_at(runs_, t):
        vals = [value_at(s, t) for s in runs_.values()]
        vals = sorted(float("inf") if v is None else v for v in vals)
        n = len(vals)
        m = vals[n // 2] if n % 2 else 0.5 * (vals[n // 2 - 1] + vals[n // 2])
        return None if math.isinf(m) else m, 100.0 * sum(1 for v in vals if not math.isinf(v)) / n

    lines += ["| method | runs | " + " | ".join(f"t = {t:g} s" for t in checkpoints) + " |",
              "|" + "---|" * (2 + len(checkpoints))]
    for planner in sorted(series):
        cells = []
        for t in checkpoints:
            m, share = median_at(series[planner], t)
            cells.append(f"{fmt(m, 2)} ({share:.0f} %)")
        lines.append(f"| {planner} | {len(series[planner])} | " + " | ".join(cells) + " |")
    final = [r for r in runs]
    lines += ["", "Cells: median J/ρ (share of runs solved). Final validated success: " +
              ", ".join(f"{p} {fmt(rate([r.get('validated') for r in final if r['planner'] == p]))} %"
                        for p in sorted({r['planner'] for r in final})), ""]
    if plt is not None and np is not None:
        fig, ax = plt.subplots(figsize=(6.5, 3.8))
        grid = np.linspace(0, tmax, 200)
        for planner in sorted(series):
            med = [median_at(series[planner], t)[0] for t in grid]
            ax.plot(grid, [np.nan if m is None else m for m in med], label=f"{planner} (median)")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("best cost J/ρ")
        ax.set_title("Convergence in the walls scene")
        ax.legend()
        save_figure(plt, fig, figs, out_dir, "convergence.png", "Median best J/ρ over time")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--statistics", default="/usr/bin/ompl_benchmark_statistics")
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--db", default=None)
    ap.add_argument("--no-db", action="store_true", help="use the existing database")
    ap.add_argument("--no-figures", action="store_true")
    a = ap.parse_args()
    out_dir = a.dir
    db = a.db or os.path.join(out_dir, "benchmark.db")
    status = 0
    if a.no_db:
        logs = sorted(glob.glob(os.path.join(out_dir, "*.log")))
    else:
        logs = build_db(out_dir, db, a.statistics, a.python)
    plt = np = None
    if not a.no_figures:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt  # noqa: F811
            import numpy as np  # noqa: F811
        except ImportError as e:
            print(f"bench_report: {e}: the report has no figures (use /usr/bin/python3)", file=sys.stderr)
            plt = np = None
            status = 3
    try:
        conn = sqlite3.connect(db)
        exps = conn.execute("SELECT COUNT(*), MIN(version), MIN(hostname) FROM experiments").fetchone()
    except sqlite3.Error as e:
        print(f"bench_report: cannot read {db}: {e}", file=sys.stderr)
        sys.exit(1)
    suites = []
    if "suite" in columns(conn, "experiments"):
        suites = [s for (s,) in conn.execute("SELECT DISTINCT suite FROM experiments ORDER BY suite")]
    skipped = [os.path.basename(p)[:-len(".skipped")] for p in glob.glob(os.path.join(out_dir, "*.skipped"))]
    figs = []
    lines = ["# Benchmark report", "",
             f"Database `{os.path.basename(db)}` built by ompl_benchmark_statistics from {len(logs)} log(s): "
             f"{exps[0]} experiment(s), {exps[1]}, host {exps[2]}.", "",
             f"Machine: {machine()} (`nproc` = {os.cpu_count()}). The paper's numbers were measured on a "
             "3.4 GHz Intel i7-6700 with 300 trials per scene; ours are from the runs listed here, so compare "
             "trends, not digits. Paper ρ = 100 and Cost/100 = J/ρ; ours uses ρ = 50 and reports J/ρ.", ""]
    for suite in ["frontend", "backend", "convergence"]:
        if suite not in suites and not (suite == "backend" and skipped and any(s.startswith("backend") for s in skipped)):
            continue
        runs = load_runs(conn, suite)
        if suite == "frontend":
            lines += frontend_section(runs, figs, plt, out_dir)
            lines += best_known_costs(runs, out_dir)
        elif suite == "backend":
            lines += backend_section(runs, [s for s in skipped if s.startswith("backend")], figs, plt, out_dir)
        else:
            lines += convergence_section(conn, runs, figs, plt, np, out_dir)
    if figs:
        lines += ["## Figures", ""] + [f"![{cap}]({name})" for name, cap in figs] + [""]
    lines += ["Open the database in Planner Arena (plannerarena.org, or `pip3 install plannerarena`) for every "
              "other column; see docs/benchmark.md.", ""]
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print(f"bench_report: wrote {os.path.join(out_dir, 'report.md')}" +
          (f" and {len(figs)} figure(s)" if figs else ""))
    sys.exit(status)


if __name__ == "__main__":
    main()
