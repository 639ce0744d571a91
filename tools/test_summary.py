#!/usr/bin/python3
"""Summarise catkin's JUnit results: one row per suite, then a final line 'N passed, N failed'.

Usage: test_summary.py RESULTS_DIR [--log TEST_LOG]
Exit status 0 only when at least one test ran and none failed or was skipped. No rossini test skips on purpose: gtest
marks every test of a suite skipped when its SetUpTestSuite fails, and rostest then reports the launch a success.
"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET


def suites(results_dir):
    for path in sorted(pathlib.Path(results_dir).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as err:
            yield path, None, [("(unparsable result file)", "failed", str(err))], 0.0
            continue
        cases = []
        for case in root.iter("testcase"):
            name = f"{case.get('classname', '')}.{case.get('name', '')}".strip(".")
            failure = case.find("failure")
            if failure is None:
                failure = case.find("error")
            if failure is not None:
                cases.append((name, "failed", (failure.get("message") or failure.text or "").strip()))
            elif case.find("skipped") is not None:
                cases.append((name, "skipped", ""))
            else:
                cases.append((name, "passed", ""))
        time = sum(float(s.get("time", 0) or 0) for s in ([root] if root.tag == "testsuite" else root.iter("testsuite")))
        yield path, root, cases, time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results_dir")
    ap.add_argument("--log", help="test log to point at when something failed")
    args = ap.parse_args()

    total = {"passed": 0, "failed": 0, "skipped": 0}
    rows, failures = [], []
    for path, _root, cases, time in suites(args.results_dir):
        rel = path.relative_to(args.results_dir)
        package = rel.parts[0] if len(rel.parts) > 1 else ""
        suite = path.stem.replace("gtest-", "").replace("rostest-", "rostest:")
        if path.name.startswith("rostest-"):
            # The launch-level wrapper: its test cases are reported again, from the test nodes themselves, in
            # rosunit-*.xml; it adds information only when it failed (a node died, the time limit expired).
            cases = [c for c in cases if c[1] == "failed"]
            if not cases:
                continue
        counts = {k: sum(1 for c in cases if c[1] == k) for k in total}
        if not cases:
            counts["failed"] = 1
            failures.append((f"{package}/{suite}", "no test case ran"))
        for k in total:
            total[k] += counts[k]
        rows.append((package, suite, counts, time))
        failures += [(f"{package}/{suite}: {c[0]}", c[2]) for c in cases if c[1] == "failed"]
        failures += [(f"{package}/{suite}: {c[0]}", "skipped (its suite's set-up failed? see the test's output)")
                     for c in cases if c[1] == "skipped"]

    print()
    print(f"{'package':<22} {'suite':<44} {'pass':>5} {'fail':>5} {'skip':>5} {'time[s]':>8}")
    print("-" * 94)
    for package, suite, c, time in rows:
        mark = "  FAIL" if c["failed"] or c["skipped"] else ""
        print(f"{package:<22} {suite[:44]:<44} {c['passed']:>5} {c['failed']:>5} {c['skipped']:>5} {time:>8.1f}{mark}")
    print("-" * 94)
    if failures:
        print("\nfailures:")
        for name, msg in failures:
            first = msg.splitlines()[0][:200] if msg else ""
            print(f"  {name}\n      {first}")
        if args.log:
            print(f"\nfull output: {args.log}")
    line = f"{total['passed']} passed, {total['failed']} failed"
    if total["skipped"]:
        line += f", {total['skipped']} skipped"
    print()
    print(line)
    return 0 if total["failed"] == 0 and total["skipped"] == 0 and total["passed"] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
