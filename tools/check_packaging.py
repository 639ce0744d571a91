#!/usr/bin/python3
"""Packaging checks of the workspace, offline: rosdep keys, catkin_lint and the Noetic keys (issue 20 item 5).

Usage: check_packaging.py ROOT --junit FILE [--work DIR]

1. rosdep: every key of every package.xml (test and exec keys included) resolves on this machine's platform and
   its package is installed (`rosdep check`). The rules come from Debian's own ROS database
   (/usr/share/python3-rosdep2/debian.yaml, ROS packages) and deps/rosdep/debian-system.yaml (the system keys,
   as ros/rosdistro's base.yaml names them), through a rosdep home of its own with an empty rosdistro index, so
   that nothing is fetched.
2. catkin_lint -W1 --strict with that database: no error and no warning in any package.
3. Noetic: every key of every package.xml as ROS Noetic reads it (format-3 conditions evaluated with
   ROS_DISTRO=noetic) is in ros/rosdistro's index: released in noetic/distribution.yaml, or a system key of
   rosdep/base.yaml or python.yaml with a rule for Ubuntu focal. The index is read from deps/rosdep/noetic-index.yaml,
   an excerpt of those three files at the commits it names (the index itself needs the network).
4. Nodelet loaders: every `nodelet load` node of the packages' launch files (launch/**/*.launch) remaps /clock to
   LOADER_CLOCK, so that under sim time the loader processes do not each take every /clock message
   (docs/integration.md, "Nodelet loaders in simulation").

Writes one JUnit test case per check to FILE and prints what failed. Exit status 0 when all pass.
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
from xml.sax.saxutils import quoteattr

DEBIAN_ROS_RULES = pathlib.Path("/usr/share/python3-rosdep2/debian.yaml")
NOETIC = {"ROS_DISTRO": "noetic", "ROS_VERSION": "1", "ROS_PYTHON_VERSION": "3"}
LOADER_CLOCK = "/clock_unused_by_nodelet_loaders"


def package_dirs(root):
    """Every catkin package of the workspace (the directories that hold a package.xml), build trees excluded."""
    dirs = []
    for xml in sorted(root.rglob("package.xml")):
        rel = xml.relative_to(root)
        if rel.parts[0].startswith("."):  # .ws, .deps, .git
            continue
        dirs.append(str(xml.parent))
    return dirs


def offline_rosdep_env(root, work):
    """A rosdep home under WORK whose sources are local files only; returns the environment to run rosdep in."""
    sources = work / "sources.list.d"
    sources.mkdir(parents=True, exist_ok=True)
    system_rules = root / "deps" / "rosdep" / "debian-system.yaml"
    (sources / "10-rossini-offline.list").write_text(
        f"yaml file://{DEBIAN_ROS_RULES} debian\nyaml file://{system_rules} debian\n")
    index = work / "index-v4.yaml"
    index.write_text("%YAML 1.1\n---\ndistributions: {}\ntype: index\nversion: 4\n")
    env = dict(os.environ)
    env.update(ROSDEP_SOURCE_PATH=str(sources), ROS_HOME=str(work / "ros_home"),
               ROSDISTRO_INDEX_URL=f"file://{index}", ROS_DISTRO="debian",
               PATH="/usr/bin:/bin:" + env.get("PATH", ""))
    return env


def run(cmd, env):
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return proc.returncode, proc.stdout


def check_rosdep(root, env, pkgs):
    if not DEBIAN_ROS_RULES.exists():
        return f"{DEBIAN_ROS_RULES} is missing: install python3-rosdep2 (deps/debian-packages.txt)"
    rc, out = run(["rosdep", "update"], env)
    if rc != 0:
        return "rosdep update (local sources only) failed:\n" + out
    rc, out = run(["rosdep", "check", "--ignore-src", "--from-paths", *pkgs], env)
    if rc != 0 or "All system dependencies have been satisfied" not in out:
        return ("rosdep check: a key has no rule on this platform or its package is not installed "
                "(a system key needs a line in deps/rosdep/debian-system.yaml):\n" + out)
    return None


def check_catkin_lint(env, pkgs):
    rc, out = run(["catkin_lint", "-W1", "--strict", "--rosdistro", "debian", *pkgs], env)
    lines = [line for line in out.splitlines() if not line.startswith("catkin_lint: option")]
    if rc != 0 or not any("found 0 problems" in line for line in lines):
        return "catkin_lint -W1 --strict:\n" + "\n".join(lines)
    return None


def noetic_keys(pkgs):
    """{key: [package.xml files that use it]} of every dependency as Noetic reads it, the workspace's own excluded."""
    from catkin_pkg.package import parse_package
    parsed = [parse_package(os.path.join(d, "package.xml")) for d in pkgs]
    ours = {p.name for p in parsed}
    keys = {}
    for p, d in zip(parsed, pkgs):
        p.evaluate_conditions(NOETIC)
        deps = (p.build_depends + p.buildtool_depends + p.build_export_depends + p.buildtool_export_depends +
                p.exec_depends + p.test_depends + p.doc_depends)
        for dep in deps:
            if dep.evaluated_condition is not False and dep.name not in ours:
                keys.setdefault(dep.name, set()).add(os.path.relpath(os.path.join(d, "package.xml")))
    return keys


def check_noetic_index(root, pkgs):
    import yaml
    index_file = root / "deps" / "rosdep" / "noetic-index.yaml"
    try:
        index = yaml.safe_load(index_file.read_text())
    except (OSError, yaml.YAMLError) as e:
        return f"{index_file}: {e}"
    released = index.get("noetic_packages") or {}
    system = {k: v for k, v in (index.get("system_keys") or {}).items() if v.get("ubuntu_focal")}
    unknown = {k: sorted(files) for k, files in noetic_keys(pkgs).items() if k not in released and k not in system}
    if unknown:
        return ("keys that ros/rosdistro (%s) has neither released for Noetic nor as a system key for Ubuntu focal:\n"
                % index_file.name + "\n".join(f"  {k}: {', '.join(files)}" for k, files in sorted(unknown.items())))
    # The rules this machine's rosdep check uses for the system keys must be the index's Debian rules.
    ours = yaml.safe_load((root / "deps" / "rosdep" / "debian-system.yaml").read_text()) or {}
    differ = [f"  {k}: deps/rosdep/debian-system.yaml {v.get('debian')}, the index {system[k].get('debian_bookworm')}"
              for k, v in sorted(ours.items()) if k in system and v.get("debian") != system[k].get("debian_bookworm")]
    if differ:
        return "system keys whose Debian packages differ from ros/rosdistro's:\n" + "\n".join(differ)
    return None


def check_nodelet_loaders(pkgs):
    from xml.etree import ElementTree
    missing = []
    for d in pkgs:
        for f in sorted(pathlib.Path(d).glob("launch/**/*.launch")):
            try:
                tree = ElementTree.parse(f)
            except ElementTree.ParseError as e:
                missing.append(f"  {f}: not XML: {e}")
                continue
            for node in tree.iter("node"):
                if node.get("pkg") != "nodelet" or not (node.get("args") or "").startswith("load "):
                    continue
                if not any(r.get("from") == "/clock" and r.get("to") == LOADER_CLOCK for r in node.findall("remap")):
                    missing.append(f"  {os.path.relpath(f)}: node '{node.get('name')}' ({node.get('args')})")
    if missing:
        return f"nodelet loaders without <remap from=\"/clock\" to=\"{LOADER_CLOCK}\"/>:\n" + "\n".join(missing)
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", type=pathlib.Path)
    ap.add_argument("--junit", type=pathlib.Path, required=True)
    ap.add_argument("--work", type=pathlib.Path, help="rosdep home to use (default: a temporary directory)")
    args = ap.parse_args()
    root = args.root.resolve()
    pkgs = package_dirs(root)
    with tempfile.TemporaryDirectory(prefix="rossini_packaging_") as tmp:
        work = args.work or pathlib.Path(tmp)
        env = offline_rosdep_env(root, work)
        results = [("rosdep_keys", check_rosdep(root, env, pkgs)), ("catkin_lint", check_catkin_lint(env, pkgs)),
                   ("noetic_keys", check_noetic_index(root, pkgs)), ("nodelet_loaders", check_nodelet_loaders(pkgs))]
    cases = []
    for name, failure in results:
        if failure:
            print(f"packaging: {name} FAILED\n{failure}", file=sys.stderr)
            cases.append(f'<testcase classname="packaging" name="{name}"><failure message={quoteattr(failure)}/>'
                         f'</testcase>')
        else:
            print(f"packaging: {name} passed ({len(pkgs)} packages)")
            cases.append(f'<testcase classname="packaging" name="{name}"/>')
    failures = sum(1 for _, f in results if f)
    args.junit.parent.mkdir(parents=True, exist_ok=True)
    args.junit.write_text(f'<testsuite name="packaging" tests="{len(results)}" failures="{failures}">'
                          + "".join(cases) + "</testsuite>\n")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
