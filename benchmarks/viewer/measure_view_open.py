#!/usr/bin/python3
"""How long `ompl_kino_ro view` pages take to open in headless Chromium, and how big they are.

usage: /usr/bin/python3 benchmarks/viewer/measure_view_open.py PAGE.html [PAGE.html ...]
                        [--runs N] [--interleave] [--phases] [--chromium PATH] [--window WxH]

For every page, N runs of a fresh headless Chromium (software WebGL, as the browser test runs it)
that opens the page and takes a screenshot. Reported per page (medians over the runs, min-max):
- first frame: the page's own clock (performance.now(), from the start of navigation) when its
  first 3-D frame was drawn (viewer.js waits for the GPU with a 1-pixel readPixels), which includes
  reading and parsing the HTML, three.js and the data, building the scene and drawing;
- browser wall / CPU: the whole Chromium run (start, page, screenshot, exit) in wall-clock and in
  user + system CPU seconds of all its processes.
The load average is printed beside: on a shared machine the wall-clock figures grow with it.
--interleave runs the pages in turn (run 1 of every page, then run 2, ...), so that pages compared
side by side share the machine's load; --phases adds the medians of the page's timing marks (when
viewer.js started, scene built, WebGL context up, shaders compiled, first frame), in seconds.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--force-device-scale-factor=1", "--enable-logging=stderr", "--v=0"]


TICK_S = 1.0 / os.sysconf("SC_CLK_TCK")
POLL_S = 0.25


def process_table():
    """pid -> (parent pid, user + system CPU seconds) of every process."""
    table = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        table[int(entry)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) * TICK_S)
    return table


def open_once(chromium, page, window):
    """(first frame s, wall s, CPU s, obstacles). The CPU time of the whole process tree (the GPU
    process renders in software) is sampled from /proc every POLL_S: the last sample of each process
    counts, so the figure is a slight underestimate."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [chromium] + FLAGS + [f"--user-data-dir={tmp}/profile", f"--window-size={window}",
                                    f"--screenshot={tmp}/shot.png", "file://" + os.path.abspath(page)]
        t0 = time.monotonic()
        proc = subprocess.Popen(["timeout", "300"] + cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        last_cpu = {}
        while proc.poll() is None:
            table = process_table()
            tree = {proc.pid}
            changed = True
            while changed:
                changed = False
                for pid, (parent, _) in table.items():
                    if parent in tree and pid not in tree:
                        tree.add(pid)
                        changed = True
            for pid in tree:
                if pid in table:
                    last_cpu[pid] = table[pid][1]
            time.sleep(POLL_S)
        log = proc.stdout.read()
        wall, cpu = time.monotonic() - t0, sum(last_cpu.values())
    stats = None
    for line in log.splitlines():
        start = line.find('"okr-probe stats ')
        if start >= 0:
            stats = json.loads(line[start + 17:line.rfind('", source:')])
    if stats is None:
        sys.exit(f"{page}: the page did not report its first frame; browser log:\n{log}")
    return stats["first_frame_ms"] / 1000.0, wall, cpu, stats.get("obstacles", 0), stats


def summary(values):
    return f"{statistics.median(values):6.2f} ({min(values):.2f}-{max(values):.2f})"


PHASES = [("script_start_ms", "script"), ("scene_built_ms", "built"), ("context_ready_ms", "context"),
          ("shaders_compiled_ms", "shaders"), ("first_frame_ms", "frame")]


def phases(runs):
    """Medians of the page's timing marks (s from navigation start), each with its step from the last."""
    out, previous = [], 0.0
    for key, name in PHASES:
        at = statistics.median(r[4][key] for r in runs) / 1000.0
        out.append(f"{name} {at:.2f} (+{at - previous:.2f})")
        previous = at
    return "  ".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("pages", nargs="+")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--interleave", action="store_true", help="run the pages in turn")
    ap.add_argument("--phases", action="store_true", help="also print the medians of the page's timing marks")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--window", default="1200,900")
    args = ap.parse_args()
    print(f"{'page':40} {'MB':>6} {'obstacles':>9}  {'first frame s':>20}  {'browser wall s':>20}  "
          f"{'browser CPU s':>20}  load avg")
    def report(page, runs, load):
        size_mb = os.path.getsize(page) / 1e6
        print(f"{page[-40:]:40} {size_mb:6.2f} {runs[0][3]:9d}  {summary([r[0] for r in runs]):>20}  "
              f"{summary([r[1] for r in runs]):>20}  {summary([r[2] for r in runs]):>20}  {load:.1f}")
        if args.phases:
            print(f"{'':40}   marks s: {phases(runs)}")
        sys.stdout.flush()

    if args.interleave:
        runs, loads = {page: [] for page in args.pages}, []
        for _ in range(args.runs):
            for page in args.pages:
                runs[page].append(open_once(args.chromium, page, args.window))
                loads.append(os.getloadavg()[0])
        for page in args.pages:
            report(page, runs[page], statistics.median(loads))
    else:
        for page in args.pages:
            page_runs = [open_once(args.chromium, page, args.window) for _ in range(args.runs)]
            report(page, page_runs, os.getloadavg()[0])


if __name__ == "__main__":
    main()
