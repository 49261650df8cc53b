#!/usr/bin/env python3
"""Collects the benchmarks' outputs (tests/bench/run.sh) into one JSON and prints a table.

Usage: collect.py OUT_DIR JSON_FILE
OUT_DIR holds <benchmark>.txt (its stdout) and <benchmark>.status (its exit status) for every
benchmark that ran, and wrench.json /
wrench_rt.json (bench_wrench_latency --json, default scheduler / --rt), control_loop.json
(bench_control_loop --json) and resources.json (bench_deployment_resources.py --json), whose
"paths" and "goals" are taken as they are. Each other benchmark prints its own format (see its header comment);
the parsers below read those lines. A benchmark whose output has no line a parser knows is
listed under "unparsed" in the JSON, with its exit status, never silently dropped.
"""
import json
import os
import re
import sys
import time

NUM = r"([-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)"


def entry(bench, path, unit, **kw):
    e = {"benchmark": bench, "path": path, "unit": unit}
    e.update({k: v for k, v in kw.items() if v is not None})
    return e


def parse_camera(text):
    out = []
    for m in re.finditer(r"^(zero-copy|shm-copy|udp-copy)\s+" + NUM + r"\s+" + NUM + r"\s+" + NUM + r"\s+(\d+)/(\d+)",
                         text, re.M):
        recv, sent = int(m.group(5)), int(m.group(6))
        out.append(entry("camera_frame_latency", "camera/frame " + m.group(1), "ms", p50=float(m.group(2)),
                         p99=float(m.group(3)), max=float(m.group(4)), sent=sent, lost=sent - recv, rate_hz=30))
    return out


def parse_rate_lines(bench, what_unit, text):
    out = []
    pat = r"^(.+?)\s+" + NUM + r" " + what_unit + r"/s CPU \(" + NUM + r" (ns|us)/\w+\), +" + NUM + r" " + what_unit + r"/s wall"
    for m in re.finditer(pat, text, re.M):
        out.append(entry(bench, m.group(1).strip(), what_unit + "/s", rate_cpu=float(m.group(2)),
                         rate_wall=float(m.group(5))))
    return out


def parse_arm(text):
    out = []
    for m in re.finditer(r"^(control step.*?|IK \(0\.5 cm.*?): mean " + NUM + r" us, p50 " + NUM + r", p99 " + NUM +
                         r", max " + NUM + r" us", text, re.M):
        out.append(entry("arm_control", "arm " + m.group(1), "us", mean=float(m.group(2)), p50=float(m.group(3)),
                         p99=float(m.group(4)), max=float(m.group(5))))
    return out


def parse_sim(text):
    out = []
    for m in re.finditer(r"^\s*(\S.*?)\s*: real-time factor +" + NUM + r"\s+\((.*)\)$", text, re.M):
        out.append(entry("sim", "sim " + m.group(1).strip(), "x real time", rate=float(m.group(2)), note=m.group(3)))
    return out


def parse_trace(text):
    out = []
    rows = re.finditer(r"^(none|lz4|zstd)\s+" + NUM + r"\s+" + NUM + r"\s+" + NUM + r"\s+" + NUM + r"% \|\s+" + NUM +
                       r"\s+" + NUM + r"\s+" + NUM + r"\s+" + NUM + r"%\n\s+record: .*?replay: " + NUM +
                       r" s wall, " + NUM + r" s CPU.*?player thread " + NUM + r" s CPU = cursor " + NUM +
                       r" s \+ write " + NUM + r" s", text, re.M)
    for m in rows:
        out.append(entry("trace", "trace replay --rate 0, " + m.group(1), "s", wall=float(m.group(6)),
                         rate=float(m.group(8)), rate_unit="msg/s", received_percent=float(m.group(9)),
                         process_cpu_s=float(m.group(11)), player_cpu_s=float(m.group(12)),
                         cursor_s=float(m.group(13)), write_s=float(m.group(14)), record_mb_s=float(m.group(3))))
    return out


def parse_perception_pipeline(text):
    out = []
    for m in re.finditer(r"^(\S+)\s+(\d+)/(\d+)\s+" + NUM + r" ms\s+" + NUM + r" ms\s+" + NUM + r" ms\s+" + NUM + r" ms",
                         text, re.M):
        out.append(entry("perception_pipeline", "perception " + m.group(1), "ms CPU", p50=float(m.group(4)),
                         p90=float(m.group(5)), max=float(m.group(6)), wall_p50=float(m.group(7)),
                         found=int(m.group(2)), frames=int(m.group(3))))
    return out


def parse_perception_recognition(text):
    out = []
    for m in re.finditer(r"^(\S.*?)\s+" + NUM + r" % \((\d+)/(\d+)\)\s+" + NUM + r" %\s+" + NUM + r" ms .*?" + NUM + r" ms",
                         text, re.M):
        out.append(entry("perception_recognition", "recognition " + m.group(1).strip(), "ms CPU",
                         rate_percent=float(m.group(2)), feature_ms=float(m.group(6)), match_ms=float(m.group(7))))
    return out


PARSERS = {
    "bench_camera_frame_latency": parse_camera,
    "bench_ft_filters": lambda t: parse_rate_lines("ft_filters", "samples", t),
    "bench_tactile_features": lambda t: parse_rate_lines("tactile_features", "frames", t),
    "bench_arm_control": parse_arm,
    "bench_sim": parse_sim,
    "bench_trace": parse_trace,
    "bench_perception_pipeline": parse_perception_pipeline,
    "bench_perception_recognition": parse_perception_recognition,
}


def goals(paths, wrench):
    g = []

    def find(prefix):
        return [p for p in paths if p["path"].startswith(prefix)]

    for label, w in wrench.items():
        r = w["ratios"]
        g.append({"goal": "wrench%s: ajar within 1.2x raw Fast DDS (p50/p99)" % label,
                  "value": "udp %.2fx/%.2fx, shm %.2fx/%.2fx" % (r["ajar/fastdds udp p50"], r["ajar/fastdds udp p99"],
                                                                  r["ajar/fastdds shm p50"], r["ajar/fastdds shm p99"]),
                  "met": w["goals"]["ajar within 1.2x raw Fast DDS"]})
        g.append({"goal": "wrench%s: ajar p99 <= Cyclone's (udp)" % label, "value": "%.2fx" % r["ajar/cyclone udp p99"],
                  "met": w["goals"]["ajar p99 <= Cyclone p99"]})
    for p in find("camera/frame zero-copy"):
        g.append({"goal": "camera zero-copy p99 < 0.15 ms, no drops" + p["path"][len("camera/frame zero-copy"):], "value": "%.3f ms, %d lost" % (p["p99"], p["lost"]),
                  "met": p["p99"] < 0.15 and p["lost"] == 0})
    for p in find("perception recognition"):
        g.append({"goal": "perception (recognition) median < 30 ms, one core", "value": "%.1f ms" % p["p50"],
                  "met": p["p50"] < 30})
    replays = find("trace replay --rate 0")
    if replays:
        best = min(replays, key=lambda p: p["wall"])
        g.append({"goal": "60 s trace replay at --rate 0 < 1.2 s (fastest compression)",
                  "value": "%.2f s (%s)" % (best["wall"], best["path"].rsplit(", ", 1)[-1]), "met": best["wall"] < 1.2})
    return g


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        if abs(v) >= 1e5:
            return "%.3g" % v
        return "%.3f" % v if abs(v) < 1 else "%.1f" % v
    return str(v)


def main():
    out_dir, json_file = sys.argv[1], sys.argv[2]
    paths, unparsed, status = [], [], {}
    for f in sorted(os.listdir(out_dir)):
        if f.endswith(".status"):
            status[f[:-len(".status")]] = int(open(os.path.join(out_dir, f)).read().strip() or -1)
    wrench = {}  # "" (default scheduler) and " (SCHED_FIFO)" runs of bench_wrench_latency
    for suffix, label in (("", ""), ("_rt", " (SCHED_FIFO)")):
        wj = os.path.join(out_dir, "wrench%s.json" % suffix)
        if os.path.exists(wj):
            wrench[label] = json.load(open(wj))
            paths.extend(dict(p, benchmark="wrench_latency") for p in wrench[label]["paths"])
    # Benchmarks that write their own JSON ("paths" and "goals"): the whole deployment's.
    own_goals = []
    for f in ("control_loop.json", "control_loop_rt.json", "resources.json"):
        path = os.path.join(out_dir, f)
        if os.path.exists(path):
            d = json.load(open(path))
            paths.extend(d.get("paths", []))
            own_goals.extend(d.get("goals", []))
    for name, parse in PARSERS.items():
        f = os.path.join(out_dir, name + ".txt")
        if not os.path.exists(f):
            continue
        found = parse(open(f, errors="replace").read())
        if name == "bench_camera_frame_latency":
            rt = os.path.join(out_dir, name + "_rt.txt")
            if os.path.exists(rt):
                found += [dict(p, path=p["path"] + " (SCHED_FIFO)") for p in parse(open(rt, errors="replace").read())]
        if not found:
            unparsed.append({"benchmark": name, "exit_status": status.get(name)})
        paths.extend(found)
    load = os.getloadavg()
    doc = {
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "nproc": os.cpu_count(),
        "loadavg": [round(x, 2) for x in load],
        "exit_status": status,
        "paths": paths,
        "ratios": {k + label: v for label, w in wrench.items() for k, v in w["ratios"].items()},
        "goals": goals(paths, wrench) + own_goals,
        "unparsed": unparsed,
    }
    cam = {p["path"]: p for p in paths if p["path"].startswith("camera/frame")}
    for label in ("", " (SCHED_FIFO)"):
        z = cam.get("camera/frame zero-copy" + label, {}).get("p99")
        for k in ("shm-copy", "udp-copy"):
            if z and "camera/frame " + k + label in cam:
                doc["ratios"]["camera %s/zero-copy p99%s" % (k, label)] = round(cam["camera/frame " + k + label]["p99"] / z, 3)
    with open(json_file, "w") as f:
        json.dump(doc, f, indent=1)

    print("%-58s %9s %9s %9s %-11s %10s  %s" % ("path", "p50", "p99", "max", "unit", "rate", "more"))
    for p in paths:
        rate = p.get("rate_cpu", p.get("rate", p.get("rate_hz")))
        more = ""
        if "sent" in p:
            more = "lost %d/%d" % (p["lost"], p["sent"])
        if "reader_cpu_us_per_sample" in p:
            more += ", cpu/sample writer %.0f us reader %.0f us, rounds' p99 %.0f us" % (
                p["writer_cpu_us_per_sample"], p["reader_cpu_us_per_sample"], p.get("round_p99_median", 0))
        if p["benchmark"] == "trace":
            more = "%.2f s wall, %.2f s CPU (player %.2f s); cursor %.2f s + write %.2f s wall" % (
                p["wall"], p["process_cpu_s"], p["player_cpu_s"], p["cursor_s"], p["write_s"])
            rate = p["rate"]
        if "p90" in p:
            more = "p90 %.1f ms, found %d/%d, wall p50 %.1f ms" % (p["p90"], p["found"], p["frames"], p["wall_p50"])
        if "rate_percent" in p:
            more = "recognised %.1f %%, feature %.2f ms, match %.3f ms" % (p["rate_percent"], p["feature_ms"], p["match_ms"])
        if p["benchmark"] == "sim":
            more = p.get("note", "")
        if "rate_wall" in p:
            more = "wall %s/s" % fmt(p["rate_wall"])
        if "mean" in p:
            more = "mean %.1f us" % p["mean"]
        if p["benchmark"] == "deployment_resources":
            more = "peak RSS %.1f MiB, CPU %.1f %% of a core%s" % (
                p["peak_rss_mib"], p["cpu_percent"],
                "" if p.get("cpu_share_percent") is None else ", %.1f %% of the deployment's" % p["cpu_share_percent"])
        if p["benchmark"] == "control_loop" and "missed_percent" in p:
            more = "missed %.3f %% of %d steps (unanswered %d, late %d)" % (
                p["missed_percent"], p["world_steps"], p["unanswered"], p["late"])
        elif p["benchmark"] == "control_loop" and "p99_at_write" in p:
            more = "p99 %.2f ms with arrivals at the writes, %d chains" % (p["p99_at_write"], p["count"])
        print("%-58s %9s %9s %9s %-11s %10s  %s" % (p["path"][:58], fmt(p.get("p50")), fmt(p.get("p99")),
                                                   fmt(p.get("max")), p["unit"][:11], fmt(rate), more))
    for k, v in doc["ratios"].items():
        print("ratio %-40s %.2f" % (k, v))
    for g in doc["goals"]:
        verdict = "not measured" if g["met"] is None else "met" if g["met"] else "MISSED"
        print("goal  %-58s %-28s %s" % (g["goal"], g["value"], verdict))
    for u in unparsed:
        print("unparsed output: %s (exit status %s)" % (u["benchmark"], u["exit_status"]))
    print("%d cores, load average %.2f %.2f %.2f; %s" % (doc["nproc"], load[0], load[1], load[2], json_file))


if __name__ == "__main__":
    main()
