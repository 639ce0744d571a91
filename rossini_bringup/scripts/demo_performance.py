#!/usr/bin/python3
"""Adds one run of ./rossini demo lab to its performance.json: wall time, sim makespan, the real-time factor
achieved and the CPU of each process in percent of one core (from launch_runner.py's --cpu file).

    demo_performance.py --performance FILE --name NAME --cpu CPU_JSON --wall S --makespan S
"""
import argparse
import json
import os


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--performance", required=True)
    ap.add_argument("--name", required=True)
    ap.add_argument("--cpu", required=True)
    ap.add_argument("--wall", type=float, required=True)
    ap.add_argument("--makespan", type=float, required=True)
    a = ap.parse_args()
    perf = {}
    if os.path.exists(a.performance):
        with open(a.performance) as f:
            perf = json.load(f)
    cpu = {}
    if os.path.exists(a.cpu):
        with open(a.cpu) as f:
            cpu = json.load(f)
    perf[a.name] = {
        "wall_s": a.wall,
        "makespan_sim_s": a.makespan,
        "rtf_achieved": round(a.makespan / a.wall, 3) if a.wall else None,
        "cpu_percent_of_one_core": {k: round(100.0 * v / a.wall, 1) for k, v in sorted(cpu.items())} if a.wall else {},
    }
    with open(a.performance, "w") as f:
        json.dump(perf, f, indent=1)


if __name__ == "__main__":
    main()
