#!/usr/bin/python3
"""Prints the composition rows of ./rossini bench from a ./rossini demo datalogic output: per run, the makespan, the
real-time factor achieved, the RS4 frame -> command and tracker frame -> command latencies (median / p95 / max) and
the five processes that used the most CPU (percent of one core), as a markdown table (issue 14 item 5).

    composition_row.py METRICS_JSON
"""
import argparse
import json


def ms(latency):
    if not latency or not latency.get("n"):
        return "-"
    return "%.1f / %.1f / %.1f" % tuple(1000.0 * latency[k] for k in ("median_s", "p95_s", "max_s"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("metrics", help="metrics.json of ./rossini demo datalogic")
    with open(ap.parse_args().metrics) as f:
        m = json.load(f)
    runs = {"baseline": "baseline", "proposed": m.get("proposed", {}).get("scheduler", "penalty")}
    print("| run | makespan [s] | makespan / wall | RS4 frame -> command [ms] | tracker -> command [ms] "
          "| busiest processes [% of one core] |")
    print("|---|---|---|---|---|---|")
    for run, perf_name in runs.items():
        r = m.get(run)
        if r is None:
            continue
        perf = m.get("performance", {}).get(perf_name, {})
        cpu = sorted(perf.get("cpu_percent_of_one_core", {}).items(), key=lambda kv: -kv[1])[:5]
        print("| %s | %.1f | %s | %s | %s | %s |" % (
            run, r["makespan_s"], "%.2f" % perf["rtf_achieved"] if "rtf_achieved" in perf else "-",
            ms(r.get("latency_rs4_frame_to_command")), ms(r.get("latency_tracker_to_command")),
            ", ".join("%s %.1f" % kv for kv in cpu) or "-"))


if __name__ == "__main__":
    main()
