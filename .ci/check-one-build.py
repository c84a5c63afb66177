#!/usr/bin/env python3
"""Checks that the README's two commands share one build of every dependency.

`cargo run -p motion-blur` resolves the features of each dependency for that
one package; `cargo test --workspace` resolves them for every package and its
dev-dependencies. Where the two differ for a crate (a test-only crate turns on
one more feature of it), cargo builds that crate twice, and everything above
it: once, num-traits' `default` (from plotters, under the report tool) rebuilt
approx, glam, common and every chapter, about 30 s of a 2-core first build.

The fix for a failure is the one the workspace Cargo.toml uses throughout:
ask for the same features in the normal build, with a comment saying why.
The same holds between `cargo test --workspace` and a learner's
`cargo test -p whitted` (or any member): neither may rebuild what the other
built. This check runs `cargo tree` only (no build): a few seconds.

Features are not the only cause. A profile setting for one package can also
split its build: `[profile.test.package.common]` looked as if it set only
common's unit tests, but `cargo test` built common's library with it too, and
every chapter above it, a second time. So, run after `cargo test --workspace`
with `--after-tests`, the check also asks cargo to build the first command
and each member's tests, and fails if any of them compiles anything: the
test build must already hold all of it.
"""
import json
import subprocess
import sys

MEMBERS = ["common", "whitted", "soft-shadows", "rough-reflection", "depth-of-field",
           "motion-blur", "reference-tests", "tools"]


def feature_sets(*args):
    """Maps each package ("name vX.Y.Z") to the set of feature lists it is built with."""
    out = subprocess.run(
        ["cargo", "tree", "--prefix", "none", "-f", "{p}|{f}", *args],
        check=True, capture_output=True, text=True,
    ).stdout
    sets = {}
    for line in filter(None, out.splitlines()):
        package, _, features = line.removesuffix(" (*)").partition("|")
        if package.split()[0] in MEMBERS:
            continue
        # Drop a path or registry suffix so that one crate has one key.
        package = " ".join(package.split()[:2])
        sets.setdefault(package, set()).add(features)
    return sets


def compiled_units(*args):
    """The units a cargo build command compiles rather than finds fresh."""
    out = subprocess.run(
        ["cargo", *args, "--message-format", "json"],
        check=True, capture_output=True, text=True,
    ).stdout
    units = []
    for line in out.splitlines():
        message = json.loads(line)
        if message.get("reason") == "compiler-artifact" and not message["fresh"]:
            units.append(f"{message['target']['name']} ({', '.join(message['target']['kind'])})")
    return units


if "--after-tests" in sys.argv[1:]:
    commands = [["build", "-p", "motion-blur"]]
    commands += [["test", "--no-run", "-p", member] for member in MEMBERS]
    failed = False
    for command in commands:
        units = compiled_units(*command)
        if units:
            failed = True
            print(f"after `cargo test --workspace`, `cargo {' '.join(command)}` compiled again: "
                  f"{', '.join(units)}", file=sys.stderr)
    if failed:
        sys.exit(1)
    print(f"one build: after `cargo test --workspace`, `cargo build -p motion-blur` and "
          f"`cargo test --no-run -p` of each of the {len(MEMBERS)} members compile nothing")
    sys.exit(0)

workspace_tests = feature_sets("--workspace", "-e", "normal,build,dev")
builds = {"cargo run -p motion-blur": feature_sets("-p", "motion-blur", "-e", "normal,build")}
for member in MEMBERS:
    builds[f"cargo test -p {member}"] = feature_sets("-p", member, "-e", "normal,build,dev")

failed = False
for command, sets in builds.items():
    differ = [p for p in sorted(sets) if sets[p] != workspace_tests.get(p, set())]
    if differ:
        failed = True
        print(f"`{command}` and `cargo test --workspace` build these crates (and all above "
              "them) with different features, so each rebuilds them:", file=sys.stderr)
        for package in differ:
            print(f"  {package}: {sorted(sets[package])} against "
                  f"{sorted(workspace_tests.get(package, set()))}", file=sys.stderr)
if failed:
    sys.exit(1)
print(f"one build: `cargo run -p motion-blur`, `cargo test -p` of each of the {len(MEMBERS)} "
      "members and `cargo test --workspace` ask for the same features of every dependency")
