#!/usr/bin/python3
"""The table printed at the end of ./rossini demo flexible: one row per scenario from its summary.json.

    flexible_table.py OUT_DIR
"""
import argparse
import json
import os

SCENARIOS = ("approach", "hinder", "very_close", "very_close_no_beta")
COLUMNS = [("scenario", 20, None), ("beta", 5, "beta_enabled"), ("done", 5, "tasks_done"), ("failed", 6, "tasks_failed"),
           ("replans", 7, "replans"), ("beta_rp", 7, "beta_replans"), ("(human)", 7, "beta_replans_human"),
           ("hor_rp", 6, "horizon_replans"), ("d_min[m]", 8, "min_distance"), ("v/vmax", 7, "max_velocity_ratio"),
           ("iso_toward", 10, "iso_fraction_near_toward"), ("iso_away", 8, "iso_fraction_near_away"),
           ("t(a<=.2)[s]", 11, "time_alpha_le_alpha_min"), ("t_stop[s]", 9, "time_protective_stop"),
           ("longest[s]", 10, "longest_task_duration")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="the output directory of ./rossini demo flexible (one directory per scenario)")
    out = ap.parse_args().out
    print("  " + " ".join(name.ljust(w) for name, w, _ in COLUMNS))
    for sc in SCENARIOS:
        with open(os.path.join(out, sc, "summary.json")) as f:
            s = json.load(f)
        vals = [sc] + [("on" if s[k] else "off") if k == "beta_enabled" else s[k] for _, _, k in COLUMNS[1:]]
        print("  " + " ".join(str(v).ljust(w) for v, (_, w, _) in zip(vals, COLUMNS)))


if __name__ == "__main__":
    main()
