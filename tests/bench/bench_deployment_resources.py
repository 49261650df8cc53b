#!/usr/bin/env python3
"""Peak RSS and CPU share of every component during the default opening (issue 18).

Runs the real deployment, as a user would, on its own domain:
    build/bin/ajar launch deployments/sim.pbtxt --domain 73
and samples /proc of every process the launch started (its children, found by their parent pid;
each one's component is its --component argument) every --interval seconds until the launch ends
(the planner's verdict: SUCCESS ends it with 0) or --seconds have passed (then SIGINT, as Ctrl-C).
Per component: peak RSS = the kernel's high-water mark VmHWM of /proc/PID/status (the largest of its
processes, a restarted component has several), CPU = utime + stime of /proc/PID/stat (summed over its
processes, as last sampled: at most one interval of a process's last CPU is missed), given as % of one
core over the run's wall time and as its share of all components' CPU.

Usage: bench_deployment_resources.py [--seconds S] [--interval S] [--json FILE] [--source-root DIR]
                                     [--log FILE] [--ajar BINARY] [--smoke]
--smoke: exits 1 unless every component of the deployment was sampled with a peak RSS and some CPU.
Exits 1 also when the launch ended with a failure by itself (the figures are printed all the same).
Domain kBenchDeploymentResources (73) of tests/support/domains.hpp, claimed as tests claim theirs
(the same lock file), so two runs never share it.
"""
import argparse
import fcntl
import json
import os
import re
import signal
import subprocess
import sys
import time

DOMAIN = 73  # tests/support/domains.hpp kBenchDeploymentResources
CLK_TCK = os.sysconf("SC_CLK_TCK")


def claim(domain):
    f = open("/tmp/ajar_test_domain_%d.lock" % domain, "a+")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        sys.exit("bench_deployment_resources: DDS domain %d is in use by another test running now" % domain)
    return f


def children_of(parent):
    """Pids whose parent is `parent` (any thread of it may have started them)."""
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            stat = open("/proc/%s/stat" % d).read()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()
        if int(fields[1]) == parent:
            out.append(int(d))
    return out


def component_of(pid):
    try:
        args = open("/proc/%d/cmdline" % pid, "rb").read().split(b"\0")
    except OSError:
        return None
    for a, b in zip(args, args[1:]):
        if a == b"--component":
            return b.decode()
    return os.path.basename(args[0].decode()) if args and args[0] else None


def sample(pid):
    """(cpu seconds, VmHWM kB, VmRSS kB) of a live process, None once it is gone."""
    try:
        stat = open("/proc/%d/stat" % pid).read()
        status = open("/proc/%d/status" % pid).read()
    except OSError:
        return None
    fields = stat[stat.rfind(")") + 2:].split()
    cpu = (int(fields[11]) + int(fields[12])) / CLK_TCK  # utime, stime (fields 14, 15 of proc(5))
    hwm = re.search(r"^VmHWM:\s+(\d+) kB", status, re.M)
    rss = re.search(r"^VmRSS:\s+(\d+) kB", status, re.M)
    return cpu, int(hwm.group(1)) if hwm else 0, int(rss.group(1)) if rss else 0


def deployment_components(path):
    return re.findall(r'^components\s*\{\s*\n?\s*name:\s*"([^"]+)"', open(path).read(), re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=0, help="stop after this wall time (0: the launch's end)")
    ap.add_argument("--interval", type=float, default=0.2)
    ap.add_argument("--json")
    ap.add_argument("--source-root", default=os.environ.get("AJAR_SOURCE_DIR", "."))
    ap.add_argument("--log")
    ap.add_argument("--ajar", help="the ajar binary (default: SOURCE_ROOT/build/bin/ajar)")
    ap.add_argument("--smoke", action="store_true")
    o = ap.parse_args()
    root = os.path.abspath(o.source_root)
    ajar = o.ajar or os.path.join(root, "build/bin/ajar")
    deployment = os.path.join(root, "deployments/sim.pbtxt")
    if not os.access(ajar, os.X_OK):
        sys.exit("bench_deployment_resources: %s is not built (cmake --build build)" % ajar)
    lock = claim(DOMAIN)
    log = o.log or "/tmp/bench_deployment_resources_%d.log" % os.getpid()
    expected = deployment_components(deployment)
    load0 = os.getloadavg()
    print("bench_deployment_resources: %s --domain %d, %d cores, load %.2f %.2f %.2f; launch output in %s" %
          (deployment, DOMAIN, os.cpu_count(), load0[0], load0[1], load0[2], log), flush=True)
    t0 = time.monotonic()
    with open(log, "ab") as out:
        launch = subprocess.Popen([ajar, "launch", deployment, "--domain", str(DOMAIN)], stdout=out,
                                  stderr=subprocess.STDOUT, start_new_session=True)
    procs = {}  # pid -> {"name", "cpu", "hwm", "rss"}
    stopped_by_us = False
    try:
        while launch.poll() is None:
            for pid in children_of(launch.pid) + [launch.pid]:
                s = sample(pid)
                if s is None:
                    continue
                p = procs.get(pid)
                if p is None:
                    name = "ajar launch" if pid == launch.pid else component_of(pid)
                    if name is None:
                        continue
                    p = procs[pid] = {"name": name, "cpu": 0.0, "hwm": 0, "rss": 0}
                p["cpu"] = max(p["cpu"], s[0])
                p["hwm"] = max(p["hwm"], s[1])
                p["rss"] = max(p["rss"], s[2])
            if o.seconds > 0 and time.monotonic() - t0 >= o.seconds:
                stopped_by_us = True
                break
            time.sleep(o.interval)  # the sampling period
    finally:
        if launch.poll() is None:
            launch.send_signal(signal.SIGINT)
            try:
                launch.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, signal.SIGKILL)  # the launch's own group: what it started
                launch.wait()
    wall = time.monotonic() - t0
    load1 = os.getloadavg()
    by_name = {}
    for p in procs.values():
        c = by_name.setdefault(p["name"], {"cpu_s": 0.0, "peak_rss_kib": 0, "processes": 0})
        c["cpu_s"] += p["cpu"]
        c["peak_rss_kib"] = max(c["peak_rss_kib"], p["hwm"])
        c["processes"] += 1
    total = sum(c["cpu_s"] for n, c in by_name.items() if n != "ajar launch") or 1e-9
    outcome = ("stopped after %.0f s" % wall) if stopped_by_us else ("the launch ended with exit %d" % launch.returncode)
    print("%.1f s of wall time, %s; load %.2f %.2f %.2f -> %.2f %.2f %.2f" %
          (wall, outcome, load0[0], load0[1], load0[2], load1[0], load1[1], load1[2]))
    print("%-16s %14s %12s %12s %8s %10s" % ("component", "peak RSS MiB", "CPU % core", "CPU share %", "CPU s", "processes"))
    paths = []
    for name in sorted(by_name, key=lambda n: -by_name[n]["cpu_s"]):
        c = by_name[name]
        pct = 100.0 * c["cpu_s"] / wall
        share = 100.0 * c["cpu_s"] / total if name != "ajar launch" else None
        print("%-16s %14.1f %12.1f %12s %8.2f %10d" % (name, c["peak_rss_kib"] / 1024.0, pct,
                                                     "-" if share is None else "%.1f" % share, c["cpu_s"], c["processes"]))
        paths.append({"benchmark": "deployment_resources", "path": "sim.pbtxt component " + name, "unit": "MiB, % CPU",
                      "peak_rss_mib": round(c["peak_rss_kib"] / 1024.0, 1), "cpu_percent": round(pct, 1),
                      "cpu_share_percent": None if share is None else round(share, 1), "cpu_s": round(c["cpu_s"], 2),
                      "processes": c["processes"]})
    all_rss = sum(c["peak_rss_kib"] for c in by_name.values()) / 1024.0
    print("all components: %.2f CPU s per wall s (%.0f %% of the %d cores), peak RSS summed %.0f MiB" %
          (total / wall, 100.0 * total / wall / os.cpu_count(), os.cpu_count(), all_rss))
    if o.json:
        with open(o.json, "w") as f:
            json.dump({"benchmark": "deployment_resources", "wall_s": round(wall, 1), "outcome": outcome,
                       "loadavg_before": [round(x, 2) for x in load0], "loadavg_after": [round(x, 2) for x in load1],
                       "cpu_s_per_s_all": round(total / wall, 3), "peak_rss_mib_summed": round(all_rss, 1),
                       "paths": paths, "goals": []}, f, indent=1)
    lock.close()
    missing = [n for n in expected if n not in by_name or by_name[n]["peak_rss_kib"] <= 0 or by_name[n]["cpu_s"] <= 0]
    if o.smoke and missing:
        print("bench_deployment_resources --smoke: no peak RSS or no CPU sampled for %s (see %s)" %
              (", ".join(missing), log), file=sys.stderr)
        return 1
    if not stopped_by_us and launch.returncode != 0:
        print("bench_deployment_resources: the launch ended with exit %d (a failed opening or component; see %s): "
              "the figures above are of that run" % (launch.returncode, log), file=sys.stderr)
        return 1
    return 0 if by_name else 1


if __name__ == "__main__":
    sys.exit(main())
