#!/usr/bin/env python3
"""Runs the gravcomp benchmarks and writes a markdown report (build/bench/results.md).

    python3 bench/report.py [--build-dir build] [--min-time 0.05] [--repetitions 10]
    python3 bench/report.py --json a.json [--json b.json]     # report on existing output only

Every executable build/bench/*_bench is run with
    --benchmark_repetitions=N --benchmark_report_aggregates_only=false
    --benchmark_out=<build>/bench/<name>.json --benchmark_out_format=json --benchmark_min_time=T
    --benchmark_enable_random_interleaving=true   (repetitions of all cases shuffled: a noisy
                                                   spell on the VM spreads over cases, not one)
Per benchmark the report gives the median and the worst (max) of the repetitions' means, in ns,
and for the compensation cases (comp/<robot>/N:<n>/<implementation>) the ratio to libgravcomp
fixed-N on the same robot. Times are CPU time per call (the thread's own CPU time, which a busy
2-core VM disturbs less than wall time), except roundtrip/* cases, which wait on other processes
and use wall time. All ratios and goals come from the one run the report was made from.

Two more kinds of benchmark are picked up by name when some program provides them:
    tick/...       a controller tick (decode -> compensation + PD -> encode), goal median < 2 us
    roundtrip/...  an LCM plant -> controller -> plant round trip, goal median < 1 ms
    hub/...        a live client's round trips through gravcomp-hub under an attack (counters
                   baseline_p50_us, baseline_max_us, p50_us, p99_us, p999_us, max_us), goal
                   median < 2 ms and worst < 20 ms
A benchmark may override the goal with a user counter "goal_ns".
Standard library only.
"""

import argparse
import glob
import json
import os
import statistics
import subprocess
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

IMPL_ORDER = ["gravcomp_fixed", "gravcomp_dynamic", "gravcomp_poses", "gravcomp_exact", "simbody", "kdl"]
IMPL_TEXT = {
    "gravcomp_fixed": "gravcomp fixed-N `compensation`",
    "gravcomp_dynamic": "gravcomp Dynamic-N `compensation`",
    "gravcomp_poses": "gravcomp fixed-N `compensationFromPoses` (poses given)",
    "gravcomp_exact": "gravcomp fixed-N `exactCompensation` (rotating base)",
    "simbody": "Simbody J^T gravity (`SimbodyArm::gravityCompensation`)",
    "kdl": "KDL `ChainDynParam::JntToGravity`",
}
SHORT = {"gravcomp_fixed": "gravcomp", "gravcomp_dynamic": "dynamic", "gravcomp_poses": "poses",
         "gravcomp_exact": "exact", "simbody": "Simbody", "kdl": "KDL"}

# Cases another program will add; goal: median below goal_ns.
PLACEHOLDERS = [
    ("tick/", "controller tick: decode -> compensation + PD -> encode", 2000.0, "median < 2 us"),
    ("roundtrip/", "LCM round trip: plant -> controller -> plant", 1e6, "median < 1 ms"),
]

# Outside reference numbers (other machines), ns per call.
REFERENCES = {
    3: {"Pinocchio computeGeneralizedGravity": 220.0, "fixed-size O(N) recursion": 45.0},
    7: {"Pinocchio computeGeneralizedGravity": 500.0, "fixed-size O(N) recursion": 120.0},
}


def fmt_ns(x):
    if x is None:
        return "-"
    if x >= 1e6:
        return f"{x / 1e6:.3g} ms" if x < 1e9 else f"{x / 1e9:.3g} s"
    if x >= 1e4:
        return f"{x:,.0f}"
    if x >= 100:
        return f"{x:.0f}"
    return f"{x:.1f}"


def fmt_time(ns):
    """A duration with its unit: 854 ns, 445 us, 1.2 ms."""
    if ns < 1e3:
        return f"{ns:.0f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.3g} us"
    return f"{ns / 1e6:.3g} ms"


def run_benchmarks(build_dir, min_time, repetitions, interleave, extra):
    bench_dir = os.path.join(build_dir, "bench")
    programs = sorted(p for p in glob.glob(os.path.join(bench_dir, "*_bench"))
                      if os.path.isfile(p) and os.access(p, os.X_OK))
    if not programs:
        sys.exit(f"report: no benchmark programs (*_bench) in {bench_dir}; build first")
    outputs = []
    for program in programs:
        out = os.path.join(bench_dir, os.path.basename(program) + ".json")
        log = os.path.join(bench_dir, os.path.basename(program) + ".log")
        cmd = [program, f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=false",
               f"--benchmark_out={out}", "--benchmark_out_format=json", f"--benchmark_min_time={min_time}"]
        if interleave:
            cmd.append("--benchmark_enable_random_interleaving=true")
        cmd += extra
        print("report: running " + " ".join(cmd), file=sys.stderr, flush=True)
        with open(log, "w") as log_file:
            result = subprocess.run(cmd, stdout=log_file, stderr=subprocess.STDOUT)
        if result.returncode != 0:
            with open(log) as log_file:
                sys.stderr.write(log_file.read()[-4000:])
            sys.exit(f"report: {program} failed with exit code {result.returncode} (log: {log}); no report written")
        outputs.append(out)
    return outputs


def load(paths):
    """name -> {"cpu": [...], "real": [...], "counters": {...}}, plus the first file's context."""
    runs, context = {}, None
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = context or {}
        for key, value in data.get("context", {}).items():
            context.setdefault(key, value)  # the first program's machine data; every program's own keys
        for b in data.get("benchmarks", []):
            if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
                continue
            name = b.get("run_name", b["name"])
            scale = UNIT_NS[b.get("time_unit", "ns")]
            entry = runs.setdefault(name, {"cpu": [], "real": [], "counters": {}})
            entry["cpu"].append(b["cpu_time"] * scale)
            entry["real"].append(b["real_time"] * scale)
            for counter in ("goal_ns", "revolute_joints", "configs", "p50_ns", "p99_ns", "p999_ns",
                            "p50_us", "p99_us", "p999_us", "max_us", "ticks", "missed", "late",
                            "baseline_p50_us", "baseline_max_us"):
                if counter in b:
                    entry["counters"][counter] = b[counter]
    return runs, context or {}


def kind_of_pool(runs):
    """The configurations per batch call, as the benchmark said."""
    counts = {e["counters"]["configs"] for n, e in runs.items() if n.startswith("batch/") and e["counters"].get("configs")}
    return "/".join(f"{c:.0f}" for c in sorted(counts)) or "?"


def stats(values):
    return statistics.median(values), max(values)


def parse_comp(name):
    """comp/<robot>/N:<n>/<impl> -> (robot, n, impl) or None."""
    parts = name.split("/")
    if len(parts) != 4 or parts[0] not in ("comp", "diag") or not parts[2].startswith("N:"):
        return None
    try:
        return parts[1], int(parts[2][2:]), parts[3]
    except ValueError:
        return None


def linear_fit(points):
    """Least squares t = a + b n; returns a, b, max relative deviation, r^2."""
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    dev = max(abs(y - (a + b * x)) / y for x, y in zip(xs, ys))
    ss_res = sum((y - (a + b * x)) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    return a, b, dev, 1 - ss_res / ss_tot if ss_tot > 0 else 1.0


def add_table_section(add, title, intro, columns, rows):
    """A "## title" section: a paragraph, then a table whose first column is left-aligned."""
    add(f"## {title}")
    add("")
    add(intro)
    add("")
    add("| " + " | ".join(columns) + " |")
    add("|---|" + "---:|" * (len(columns) - 1))
    for row in rows:
        add("| " + " | ".join(row) + " |")
    add("")


def mark(ok):
    return "**met**" if ok else "**NOT met**"


def report(runs, context, repetitions_hint):
    lines = []
    add = lines.append
    comp = {}  # (robot, n) -> impl -> (median, max, wall median, reps)
    diag = {}
    revolute = {}  # (robot, n) -> joints that need sin/cos
    batch = {}  # (robot, n) -> "<path>_<scalar>" -> median ns per configuration
    regressor = {}  # (robot, n) -> "single_double" or "<path>_double" -> median ns per hold
    for name, entry in runs.items():
        parts = name.split("/")
        if len(parts) == 4 and parts[0] in ("batch", "regressor") and parts[2].startswith("N:") and entry["counters"].get("configs"):
            target = batch if parts[0] == "batch" else regressor
            target.setdefault((parts[1], int(parts[2][2:])), {})[parts[3]] = stats(entry["cpu"])[0] / entry["counters"]["configs"]
            continue
        parsed = parse_comp(name)
        if not parsed:
            continue
        robot, n, impl = parsed
        med, worst = stats(entry["cpu"])
        target = comp if name.startswith("comp/") else diag
        target.setdefault((robot, n), {})[impl] = (med, worst, statistics.median(entry["real"]), len(entry["cpu"]))
        if "revolute_joints" in entry["counters"]:
            revolute[(robot, n)] = int(entry["counters"]["revolute_joints"])

    reps = sorted({v[3] for d in comp.values() for v in d.values()}) or [repetitions_hint]
    add("# gravcomp benchmark results")
    add("")
    add(f"Host `{context.get('host_name', '?')}`, {context.get('num_cpus', '?')} CPUs at "
        f"{context.get('mhz_per_cpu', '?')} MHz, load average at start "
        f"{', '.join(f'{x:.2f}' for x in context.get('load_avg', [])) or '?'}; "
        f"{context.get('date', '')}. libbenchmark build type: {context.get('library_build_type', '?')}.")
    if "gravcomp_agreement" in context:
        add(f"Checked before timing: {context['gravcomp_agreement']}.")
    add(f"Each case: {'/'.join(map(str, reps))} repetitions; the median and the worst (max) of the repetitions' "
        "mean CPU time per call, in ns. Ratios are medians divided by libgravcomp fixed-N's median on the same "
        "robot in this same run. Every implementation was checked against Simbody (and KDL) to 1e-9 relative on "
        "every configuration before timing; a disagreement stops the program before anything is timed.")
    add("")
    add("## Gravity compensation, per call")
    add("")
    add("N counts movable joints; (r) of them are revolute or continuous (the others prismatic: no sin/cos). "
        "The random robots are nested: the N-joint one is the first N joints of the 50-joint one.")
    add("")
    add("| robot | N (r) | implementation | median ns | max ns | median wall ns | ratio |")
    add("|---|---:|---|---:|---:|---:|---|")
    order = sorted(comp, key=lambda k: (k[1], k[0] != "raven", k[0]))
    for key in order:
        robot, n = key
        impls = comp[key]
        base = impls.get("gravcomp_fixed")
        for impl in sorted(impls, key=lambda i: IMPL_ORDER.index(i) if i in IMPL_ORDER else 99):
            med, worst, wall, _ = impls[impl]
            if impl == "gravcomp_fixed":
                ratio = "baseline"
            elif base:
                ratio = f"{SHORT.get(impl, impl)} / gravcomp = {med / base[0]:.1f}x"
            else:
                ratio = "-"
            nr = f"{n} ({revolute[key]})" if key in revolute else f"{n}"
            add(f"| {robot} | {nr} | {IMPL_TEXT.get(impl, impl)} | {fmt_ns(med)} | {fmt_ns(worst)} | {fmt_ns(wall)} | {ratio} |")
    add("")

    # --- the controller tick and the LCM round trip ---------------------------------------------
    add("## Controller tick and LCM round trip")
    add("")
    add("| case | median | max | goal | result |")
    add("|---|---:|---:|---|---|")
    goal_results = []
    for prefix, text, goal_ns, goal_text in PLACEHOLDERS:
        names = sorted(n for n in runs if n.startswith(prefix))
        if not names:
            add(f"| `{prefix}*` ({text}) | - | - | {goal_text} | not measured yet |")
            goal_results.append((f"{text}: {goal_text}", None, "not measured yet"))
            continue
        for name in names:
            entry = runs[name]
            values = entry["real"] if prefix == "roundtrip/" else entry["cpu"]
            med, worst = stats(values)
            goal = entry["counters"].get("goal_ns", goal_ns)
            ok = med < goal
            clock = "wall" if prefix == "roundtrip/" else "CPU"
            if "p50_ns" in entry["counters"]:  # a histogram of single trips: judge its median
                c = entry["counters"]
                med = c["p50_ns"]
                ok = med < goal
                add(f"| `{name}` ({clock}, single trips: p50 {fmt_time(c['p50_ns'])}, p99 {fmt_time(c['p99_ns'])}, "
                    f"p99.9 {fmt_time(c['p999_ns'])}) | {fmt_time(med)} | {fmt_time(worst)} | median < {fmt_time(goal)} | {mark(ok)} |")
            else:
                add(f"| `{name}` ({clock}) | {fmt_time(med)} | {fmt_time(worst)} | median < {fmt_time(goal)} | {mark(ok)} |")
            goal_results.append((f"`{name}` ({text}): median {fmt_time(med)}, goal < {fmt_time(goal)}", ok, ""))
    add("")

    # --- real-time jitter -----------------------------------------------------------------------
    jitter = sorted(n for n in runs if n.startswith("jitter/"))
    if jitter:
        rows = []
        for name in jitter:
            c = runs[name]["counters"]
            ticks = max(c.get("ticks", 0), 1)
            rows.append([f"`{name.split('/iterations')[0]}`", f"{c['p50_us']:.0f} us", f"{c['p99_us']:.0f} us", f"{c['p999_us']:.0f} us",
                         f"{c['max_us']:.0f} us", f"{c['missed']:.0f} of {ticks:.0f} ({100 * c['missed'] / ticks:.1f} %)", f"{c['late']:.0f}"])
        add_table_section(add, "Real-time jitter (hub, controller and plant at 1 kHz, 3 s each)",
                          "Tick-to-tick jitter is |interval - 1 ms| between the plant's tick starts; a missed deadline is a tick "
                          "whose command had not arrived when the tick ended; `--rt` is SCHED_FIFO, locked memory, one CPU each and "
                          "absolute-deadline pacing; the hog is one busy process per CPU at normal priority.",
                          ["case", "p50", "p99", "p99.9", "max", "missed deadlines", "ticks a period late"], rows)

    # --- the hub under attack -------------------------------------------------------------------
    hub_goals = []
    attacks = sorted(n for n in runs if n.startswith("hub/"))
    if attacks:
        rows = []
        for name in attacks:
            c = runs[name]["counters"]
            case = name.split('/iterations')[0]
            rows.append([f"`{case}`"] + [fmt_time(1e3 * c[k]) for k in ("baseline_p50_us", "baseline_max_us", "p50_us", "p99_us", "p999_us", "max_us")])
            hub_goals.append((f"`{case}`: live round trip under attack, median < 2 ms and worst < 20 ms: "
                              f"{fmt_time(1e3 * c['p50_us'])}, {fmt_time(1e3 * c['max_us'])}", c["p50_us"] < 2000 and c["max_us"] < 20000))
        add_table_section(add, "The hub under attack: a live client's round trips",
                          "One live client publishes a 64-byte PING every 1 ms and waits for the hub's echo: 300 round trips before "
                          "the attack, 1000 during it (the attacks of test/lcm/hub_attacks.hpp). The stress test compares the "
                          "medians with the baseline; the absolute numbers, worst case included, are here. Each case is one run, "
                          "wall time.",
                          ["attack", "baseline p50", "baseline max", "p50", "p99", "p99.9", "max"], rows)

    # --- the batch API ----------------------------------------------------------------------------
    batch_goals = []
    if batch:
        add("## compensationBatch, per configuration")
        add("")
        add(f"One call over the robot's pool ({kind_of_pool(runs)} configurations), divided by their number; every path "
            f"this CPU has (auto picks `{context.get('gravcomp_batch_path', '?')}`). Checked first against the single call "
            "on every configuration (1e-12 relative in double, 2e-4 in float). Median ns per configuration; M/s is "
            "millions of configurations per second on one core.")
        add("")
        add("| robot | N | path | double ns | double M/s | float ns | float M/s | float / double throughput | single call ns | single / batch |")
        add("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
        for key in sorted(batch, key=lambda k: (k[1], k[0] != "raven")):
            paths = sorted({label.rsplit("_", 1)[0] for label in batch[key]})
            single = comp.get(key, {}).get("gravcomp_fixed")
            for path in paths:
                d, f = batch[key].get(path + "_double"), batch[key].get(path + "_float")
                cells = [fmt_ns(d) if d else "-", f"{1e3 / d:.0f}" if d else "-", fmt_ns(f) if f else "-", f"{1e3 / f:.0f}" if f else "-",
                         f"{d / f:.2f}x" if d and f else "-", fmt_ns(single[0]) if single else "-", f"{single[0] / d:.1f}x" if single and d else "-"]
                add(f"| {key[0]} | {key[1]} | {path} | " + " | ".join(cells) + " |")
        add("")

        def best(key, scalar):
            values = [v for label, v in batch.get(key, {}).items() if label.endswith("_" + scalar)]
            return min(values) if values else None

        d7, s7 = best(("random", 7), "double"), comp.get(("random", 7), {}).get("gravcomp_fixed")
        if d7 and s7:
            batch_goals.append((f"batch per configuration <= 1/4 of a single call at random N=7 (double): {fmt_ns(d7)} vs "
                                f"{fmt_ns(s7[0])} ns = 1/{s7[0] / d7:.1f}", s7[0] / d7 >= 4))
        for robot in ("raven", "random"):
            d3 = best((robot, 3), "double")
            if d3:
                batch_goals.append((f"batch >= 50 M configurations/s per core at {robot} N=3 (double): {1e3 / d3:.0f} M/s", 1e3 / d3 >= 50))
        for key in (("random", 3), ("random", 7)):
            d, f = best(key, "double"), best(key, "float")
            if d and f:
                batch_goals.append((f"float batch >= 1.6x the double throughput at {key[0]} N={key[1]}: {d / f:.2f}x", d / f >= 1.6))

    if regressor:
        add("## regressorBatch, per hold")
        add("")
        add("The identification's n x 4n regressor Y(q, g) of every configuration of the pool: `single` is one "
            "gravityRegressor call per hold, the paths one regressorBatch call over the pool (checked first against "
            "gravityRegressor on every hold, 1e-12 relative). Median ns per hold.")
        add("")
        add("| robot | N | single ns | path | batch ns | single / batch |")
        add("|---|---:|---:|---|---:|---:|")
        for key in sorted(regressor, key=lambda k: (k[1], k[0] != "raven")):
            single = regressor[key].get("single_double")
            for label in sorted(l for l in regressor[key] if l != "single_double"):
                b = regressor[key][label]
                add(f"| {key[0]} | {key[1]} | {fmt_ns(single) if single else '-'} | {label.rsplit('_', 1)[0]} | {fmt_ns(b)} | "
                    f"{f'{single / b:.1f}x' if single else '-'} |")
        add("")

    # --- goals ------------------------------------------------------------------------------------
    add("## Goals (from this run)")
    add("")
    # The single call against the trigonometric floor and per joint.
    for robot in ("raven", "random"):
        single, floor = comp.get((robot, 3), {}).get("gravcomp_fixed"), diag.get((robot, 3), {}).get("sincos_only")
        if single and floor:
            add(f"- single call at {robot} N=3 <= 1.5x the fused-sincos floor of the same configurations: {fmt_ns(single[0])} ns vs "
                f"1.5 x {fmt_ns(floor[0])} = {fmt_ns(1.5 * floor[0])} ns — {mark(single[0] <= 1.5 * floor[0])}")
    per_joint = [(n, comp[("random", n)]["gravcomp_fixed"][0] / n) for (r, n) in sorted(comp) if r == "random" and 7 <= n <= 50
                 and "gravcomp_fixed" in comp[(r, n)]]
    if per_joint:
        worst = max(per_joint, key=lambda p: p[1])
        add(f"- single call <= 15 ns per joint at N = 7-50 (random): " + ", ".join(f"N={n} {t:.1f}" for n, t in per_joint) +
            f" ns per joint; worst N={worst[0]} — {mark(worst[1] <= 15)}")
    goal_keys = [k for k in [("raven", 3), ("random", 3), ("random", 7)] if k in comp]
    for target, factor in (("kdl", 10), ("simbody", 50)):
        for key in goal_keys:
            impls = comp[key]
            if "gravcomp_fixed" not in impls or target not in impls:
                add(f"- {SHORT[target]} / gravcomp >= {factor}x at {key[0]} N={key[1]}: not measured "
                    f"({SHORT[target]} not built)")
                continue
            ratio = impls[target][0] / impls["gravcomp_fixed"][0]
            add(f"- gravcomp fixed-N >= {factor}x faster than {SHORT[target]} at {key[0]} N={key[1]}: "
                f"{SHORT[target]} / gravcomp = {ratio:.1f}x (medians {fmt_ns(impls[target][0])} / "
                f"{fmt_ns(impls['gravcomp_fixed'][0])} ns) — {mark(ratio >= factor)}")

    # Linear growth, random robots, N >= 3.
    for impl in ("gravcomp_fixed", "gravcomp_dynamic"):
        points = sorted((n, comp[(r, n)][impl][0]) for (r, n) in comp if r == "random" and n >= 3 and impl in comp[(r, n)])
        if len(points) < 3:
            add(f"- linear cost in N ({impl}): not enough points")
            continue
        a, b, dev, r2 = linear_fit(points)
        t = dict(points)
        growth = ""
        ok = dev <= 0.25
        if 7 in t and 50 in t:
            g = t[50] / t[7]
            ok = ok and g <= 1.25 * 50 / 7
            growth = f"; t(50)/t(7) = {g:.2f} vs 50/7 = {50 / 7:.2f}"
        add(f"- cost linear in N ({SHORT[impl]}, random robots, N = {', '.join(str(p[0]) for p in points)}): "
            f"fit t = {a:.1f} ns + {b:.2f} ns x N, R^2 = {r2:.4f}, max deviation from the fit {100 * dev:.0f}%{growth} "
            f"— {mark(ok)} (criterion: every point within 25% of the line and t(50)/t(7) <= 1.25 x 50/7)")

    smooth = sorted((n, diag[(r, n)]["gravcomp_fixed_smooth_q"][0]) for (r, n) in diag
                    if r == "random" and n >= 3 and "gravcomp_fixed_smooth_q" in diag[(r, n)])
    if len(smooth) >= 3:
        a, b, dev, r2 = linear_fit(smooth)
        t = dict(smooth)
        ok = dev <= 0.25
        growth = ""
        if 7 in t and 50 in t:
            ok = ok and t[50] / t[7] <= 1.25 * 50 / 7
            growth = f"; t(50)/t(7) = {t[50] / t[7]:.2f} vs 50/7 = {50 / 7:.2f}"
        add(f"- the same on a smooth 1 kHz trajectory (gravcomp fixed-N, diagnostic `smooth q` below): fit t = {a:.1f} ns + "
            f"{b:.2f} ns x N, R^2 = {r2:.4f}, max deviation {100 * dev:.0f}%{growth} — {mark(ok)}")

    # Outside references.
    for n, refs in REFERENCES.items():
        key = ("random", n)
        if key not in comp or "gravcomp_fixed" not in comp[key]:
            continue
        ours = comp[key]["gravcomp_fixed"][0]
        raven = comp.get(("raven", n), {}).get("gravcomp_fixed")
        extra = f" (RAVEN: {fmt_ns(raven[0])} ns)" if raven else ""
        for what, ref in refs.items():
            add(f"- vs {what} ~{ref:.0f} ns at N={n} (another machine): gravcomp fixed-N {fmt_ns(ours)} ns{extra}, "
                f"{ours / ref:.2f}x the reference — {mark(ours <= ref)}")
    for text, ok, note in goal_results:
        add(f"- {text}: " + (note if ok is None else mark(ok)))
    for text, ok in batch_goals:
        add(f"- {text} — {mark(ok)}")
    for text, ok in hub_goals:
        add(f"- {text} — {mark(ok)}")
    add("")
    unmet_single = [line for line in lines if line.startswith("- single call") and "NOT met" in line]
    unmet_ratio = [text for text, ok in batch_goals if not ok and "1/4" in text]
    if unmet_single or unmet_ratio:
        add("### What limits the goals not met, and what was tried")
        add("")
        if unmet_single:
            add("- **Single call.** At N = 3 most of the call is fixed cost: the finiteness checks of q, g and tau, caching the "
                "joint placements, the call through the sine dispatch and the sine vector's latency. At larger N it is "
                "instruction throughput: Eigen's 3-vectors at SSE2 cost about 20 cycles per joint for the two recursions, plus "
                "the sines (a vector of 4 with AVX2) and the cache. Kept: sines of all joints first, vectorised, with AVX2 "
                "dispatch; cached placements; forward and backward recursions side by side. Measured slower and dropped: the "
                "polynomial inline in the recursion, zero-padded or overlapping tail vectors, explicit scalar products, a "
                "transposed rotation for the forward pass. Next: the whole recursion as raw-array AVX2 code behind the same "
                "dispatch (docs/design.md §10).")
        if unmet_ratio:
            add("- **Batch against single at N = 7.** The single call got faster in the same work, so the ratio moved. The "
                "batch kernel is bound by instruction throughput: about 47 cycles per joint per vector of 4 configurations. "
                "Computing every sine before the recursions measured 9 % slower, and 8-lane vectors on AVX2 2x slower "
                "(GCC splits them badly). The lanes are now built in registers, and the finiteness check runs inside the "
                "kernel (docs/design.md §10).")
        add("")

    # --- diagnostics ------------------------------------------------------------------------------
    if diag:
        add("## Diagnostics: what limits libgravcomp fixed-N")
        add("")
        add("Same random robots. `smooth q`: gravcomp fixed-N on a smooth 1 kHz trajectory (256 consecutive "
            "configurations of slow sinusoids) instead of the random pool, so libm's data-dependent branches "
            "repeat from call to call as in a control loop. `sincos`: only one fused sincos per joint of the "
            "random pool (the trigonometric floor of `compensation`); `sin + cos`: the same as two calls (what "
            "`forwardKinematics` and `exactCompensation` pay). Medians, ns.")
        add("")
        cols = [("gravcomp_fixed_smooth_q", "smooth q"), ("sincos_only", "sincos"), ("sin_and_cos_calls", "sin + cos")]
        add("| N (r) | gravcomp fixed-N, random pool | " + " | ".join(c[1] for c in cols) + " | sincos share |")
        add("|---|---:|" + "---:|" * len(cols) + "---:|")
        for key in sorted(diag, key=lambda k: k[1]):
            base = comp.get(key, {}).get("gravcomp_fixed")
            cells = [fmt_ns(diag[key][c][0]) if c in diag[key] else "-" for c, _ in cols]
            share = f"{100 * diag[key]['sincos_only'][0] / base[0]:.0f}%" if base and "sincos_only" in diag[key] else "-"
            nr = f"{key[1]} ({revolute[key]})" if key in revolute else f"{key[1]}"
            add(f"| {nr} | {fmt_ns(base[0]) if base else '-'} | " + " | ".join(cells) + f" | {share} |")
        add("")
        smooth = sorted((n, diag[(r, n)]["gravcomp_fixed_smooth_q"][0]) for (r, n) in diag
                        if r == "random" and "gravcomp_fixed_smooth_q" in diag[(r, n)])
        if len(smooth) >= 3:
            a, b, dev, r2 = linear_fit(smooth)
            t = dict(smooth)
            growth = f"; t(50)/t(7) = {t[50] / t[7]:.2f} vs 50/7 = {50 / 7:.2f}" if 7 in t and 50 in t else ""
            add(f"- smooth q, linear fit: t = {a:.1f} ns + {b:.2f} ns x N, R^2 = {r2:.4f}, max deviation "
                f"{100 * dev:.0f}%{growth}")
            if revolute:
                per = [f"N={n}: {t[n] / revolute[('random', n)]:.1f}" for n in sorted(t) if ("random", n) in revolute
                       and revolute[("random", n)]]
                add("- smooth q, ns per revolute joint: " + ", ".join(per))
        fixed = {n: comp[("random", n)]["gravcomp_fixed"][0] for (r, n) in comp
                 if r == "random" and "gravcomp_fixed" in comp[(r, n)]}
        if all(n in fixed for n in (3, 4, 5, 6)):
            add(f"- precompiled Chain<double, 3> and <6> (a call into libgravcomp) vs <4> and <5> instantiated "
                f"from the header in the benchmark: t(3) = {fmt_ns(fixed[3])}, t(4) = {fmt_ns(fixed[4])}, "
                f"t(5) = {fmt_ns(fixed[5])}, t(6) = {fmt_ns(fixed[6])} ns; the line through 3 and 6 predicts "
                f"{fmt_ns(fixed[3] + (fixed[6] - fixed[3]) / 3)} and {fmt_ns(fixed[3] + 2 * (fixed[6] - fixed[3]) / 3)} "
                "for 4 and 5 (but the joints differ: see (r))")
        add("")
    return "\n".join(lines) + "\n"


def run_python_bench(build_dir, python, pinocchio_python):
    """bench/python_bench.py with the build's Python (after the C++ programs: it reads their URDFs)."""
    out = os.path.join(build_dir, "bench", "python_bench.json")
    if os.path.exists(out):
        os.remove(out)
    if not python:
        return None
    cmd = [python, os.path.join(os.path.dirname(os.path.abspath(__file__)), "python_bench.py"), "--build-dir", build_dir]
    if pinocchio_python:
        cmd += ["--pinocchio-python", pinocchio_python]
    print("report: running " + " ".join(cmd), file=sys.stderr, flush=True)
    result = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit("report: python_bench.py failed: " + result.stderr[-2000:])
    return out


def python_section(path):
    """The Python package's goals, from python_bench.py's JSON (from the same run)."""
    with open(path) as f:
        data = json.load(f)
    lines = ["## Python (the package, from this run)", ""]
    add = lines.append
    add("| arm | arm.compensation | C++ call | overhead | compensation_batch, K = 100 000 | C++ batch | Pinocchio's Python |")
    add("|---|---:|---:|---:|---:|---:|---:|")
    pinocchio = data.get("pinocchio", {})
    for arm in data["arms"]:
        pin = pinocchio.get(arm["label"], {}).get("python_ns")
        add(f"| {arm['label']} | {fmt_ns(arm['python_ns'])} ns | {fmt_ns(arm['cpp_ns'])} ns | {fmt_ns(arm['overhead_ns'])} ns | "
            f"{arm['batch_python_ns']:.1f} ns/config | {arm['batch_cpp_ns']:.1f} ns/config ({arm['batch_path']}) | "
            f"{fmt_ns(pin) + ' ns' if pin else '-'} |")
    add("")
    add("Goals:")
    add("")
    for arm in data["arms"]:
        add(f"- binding overhead per arm.compensation call <= 0.5 us at {arm['label']}: {fmt_ns(arm['overhead_ns'])} ns "
            f"(Python {fmt_ns(arm['python_ns'])} ns, the C++ call {fmt_ns(arm['cpp_ns'])} ns) — {mark(arm['overhead_ns'] <= 500)}")
    for arm in data["arms"]:
        ratio = arm["batch_python_ns"] / arm["batch_cpp_ns"]
        add(f"- compensation_batch at K = 100 000 within 10% of the C++ batch at {arm['label']}: {ratio:.3f}x "
            f"({arm['batch_python_ns']:.1f} vs {arm['batch_cpp_ns']:.1f} ns per configuration) — {mark(ratio <= 1.10)}")
    if "skipped" in pinocchio:
        add(f"- at least 3x Pinocchio's Python computeGeneralizedGravity at N = 3 and 7: not measured ({pinocchio['skipped']})")
    else:
        for arm in data["arms"]:
            pin = pinocchio.get(arm["label"])
            if not pin:
                continue
            ratio = pin["python_ns"] / arm["python_ns"]
            add(f"- at least 3x faster than Pinocchio {pinocchio.get('version', '')}'s Python computeGeneralizedGravity (model.gravity "
                f"set on every call) at {arm['label']}: {ratio:.2f}x ({fmt_ns(pin['python_ns'])} vs {fmt_ns(arm['python_ns'])} ns; "
                f"they agree to {pin['agreement']:.1e}) — {mark(ratio >= 3.0)}")
    add("")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build-dir", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build"))
    parser.add_argument("--min-time", default="0.05", help="--benchmark_min_time per repetition (seconds)")
    parser.add_argument("--repetitions", type=int, default=10)
    parser.add_argument("--no-interleave", action="store_true",
                        help="run each case's repetitions back to back (default: randomly interleaved)")
    parser.add_argument("--json", action="append", help="use existing Google Benchmark JSON output; do not run")
    parser.add_argument("--output", help="markdown file (default: <build-dir>/bench/results.md)")
    parser.add_argument("--python", help="a python with the build's module importable: adds the Python section")
    parser.add_argument("--pinocchio-python", help="a python with pin installed: Pinocchio's Python in that section")
    parser.add_argument("extra", nargs="*", help="further flags for the benchmark programs (after --)")
    args = parser.parse_args()
    build_dir = os.path.normpath(args.build_dir)
    output = args.output or os.path.join(build_dir, "bench", "results.md")
    if not args.json and os.path.exists(output):
        os.remove(output)  # never leave an old report behind a failed run
    paths = args.json or run_benchmarks(build_dir, args.min_time, args.repetitions, not args.no_interleave, args.extra)
    runs, context = load(paths)
    if not runs:
        sys.exit("report: the benchmark output holds no results")
    text = report(runs, context, args.repetitions)
    python_json = run_python_bench(build_dir, args.python, args.pinocchio_python) if not args.json else \
        os.path.join(build_dir, "bench", "python_bench.json")
    if python_json and os.path.exists(python_json):
        text += "\n" + python_section(python_json)
    os.makedirs(os.path.dirname(output), exist_ok=True)
    with open(output, "w") as f:
        f.write(text)
    print(text)
    print(f"report: written to {output}", file=sys.stderr)


if __name__ == "__main__":
    main()
