#!/usr/bin/env python3
"""The naming rule of docs/architecture.md for public data members, checked with clang-tidy.

Public data members (struct fields, public: fields of classes) are snake_case, a unit suffix may
keep its capitals (force_N, flux_mWb); .clang-tidy at the root holds the rule. Every header of
app/ and every public (include/) and private (src/) header of the other libraries is
parsed with its library's flags from compile_commands.json: one generated translation unit per
library, so the whole check costs about one compile per library, not one per header.

Exit 0 when no member breaks the rule, 1 when some do (each named with file:line), 2 when the
check itself cannot run (no compile database, clang-tidy missing, a header that does not parse).
"""
import argparse
import collections
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile


def library_root(path):
    """The folder owning a header: the part before its last include/ or src/ component."""
    parts = path.split(os.sep)
    for i in range(len(parts) - 1, -1, -1):
        if parts[i] in ("include", "src"):
            return os.sep.join(parts[:i])
    return os.path.dirname(path)


def headers_to_check(source):
    found = []
    for top, dirs, files in os.walk(source):
        rel_top = os.path.relpath(top, source)
        if rel_top.split(os.sep)[0] in ("build", "tests", ".git") or rel_top.startswith("build"):
            dirs[:] = []
            continue
        for f in files:
            if not f.endswith(".h"):
                continue
            rel = os.path.normpath(os.path.join(rel_top, f))
            if rel.startswith("app" + os.sep) or any(
                    (os.sep + d + os.sep) in (os.sep + rel) for d in ("include", "src")):
                found.append(os.path.join(source, rel))
    return sorted(found)


def compile_flags(entry):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    keep, i = [], 1  # (flag, value) units, so that merging keeps the pairs together
    while i < len(args):
        a = args[i]
        if a in ("-I", "-isystem", "-D", "-include") and i + 1 < len(args):
            keep.append((a, args[i + 1]))
            i += 2
            continue
        if a.startswith(("-I", "-D", "-std=", "-isystem", "-fPIC")):
            keep.append((a,))
        i += 1
    return keep


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clang-tidy", default="clang-tidy-14")
    ap.add_argument("--source", required=True, help="repository root (holds .clang-tidy)")
    ap.add_argument("--build", required=True, help="build folder with compile_commands.json")
    ap.add_argument("--headers", nargs="*", help="check only these headers (the test's fixture)")
    opt = ap.parse_args()

    source = os.path.realpath(opt.source)
    db_path = os.path.join(opt.build, "compile_commands.json")
    try:
        with open(db_path) as f:
            db = json.load(f)
    except OSError as e:
        print(f"naming: cannot read {db_path}: {e}", file=sys.stderr)
        return 2
    entries = [e for e in db if e["file"].endswith(".cpp") and os.path.realpath(e["file"]).startswith(source)]
    if not entries:
        print(f"naming: {db_path} has no source of {source}", file=sys.stderr)
        return 2

    headers = [os.path.realpath(h) for h in opt.headers] if opt.headers else headers_to_check(source)
    groups = collections.defaultdict(list)
    for h in headers:
        groups[library_root(h)].append(h)
    # Libraries this build does not compile (the app with EVMC_BUILD_APP=OFF) have no flags to
    # parse their headers with: left out, and said so.
    built = {library_root(os.path.realpath(e["file"])) for e in entries}
    skipped = [] if opt.headers else sorted(r for r in groups if r not in built)
    for r in skipped:
        left_out = set(groups.pop(r))
        headers = [h for h in headers if h not in left_out]

    # The flags of one of the library's own sources; a folder with no source of its own (the test's
    # fixture) gets every source's include folders and definitions.
    def flags_for(root):
        for e in entries:
            if library_root(os.path.realpath(e["file"])) == root:
                return [a for unit in compile_flags(e) for a in unit]
        merged = []
        for e in entries:
            for unit in compile_flags(e):
                if unit not in merged:
                    merged.append(unit)
        return [a for unit in merged for a in unit if not a.startswith("-std=")] + ["-std=c++20"]

    config = os.path.join(source, ".clang-tidy")
    violations, broken = [], []
    pattern = re.compile(r"^(.*?):(\d+):(\d+): (warning|error): (.*)$")
    with tempfile.TemporaryDirectory(prefix="evmc-naming-") as tmp:
        for n, (root, hs) in enumerate(sorted(groups.items())):
            tu = os.path.join(tmp, f"lib{n}.cpp")
            with open(tu, "w") as f:
                f.writelines(f'#include "{h}"\n' for h in hs)
            cmd = [opt.clang_tidy, f"--config-file={config}", "--header-filter=" + re.escape(source) + "/.*",
                   "--quiet", tu, "--", "-x", "c++"] + flags_for(root)
            try:
                run = subprocess.run(cmd, capture_output=True, text=True)
            except OSError as e:
                print(f"naming: cannot run {opt.clang_tidy}: {e}", file=sys.stderr)
                return 2
            for line in run.stdout.splitlines():
                m = pattern.match(line)
                if not m:
                    continue
                where = f"{os.path.relpath(m.group(1), source)}:{m.group(2)}"
                if m.group(4) == "error":
                    broken.append(f"{where}: {m.group(5)}")
                elif "readability-identifier-naming" in m.group(5):
                    violations.append(f"{where}: {m.group(5).replace(' [readability-identifier-naming]', '')}")
            if run.returncode != 0 and not violations and not broken:
                broken.append(f"{root}: clang-tidy exited with {run.returncode}: {run.stderr.strip()[-400:]}")
    if broken:
        print("naming: the check could not parse every header:", file=sys.stderr)
        for b in broken:
            print("  " + b, file=sys.stderr)
        return 2
    for v in sorted(set(violations)):
        print(v)
    if violations:
        print(f"naming: {len(set(violations))} public data member(s) not snake_case "
              f"(docs/architecture.md, Naming); headers checked: {len(headers)}")
        return 1
    if skipped:
        print("naming: not built here, not checked: " + ", ".join(os.path.relpath(r, source) for r in skipped))
    print(f"naming: ok, {len(headers)} headers in {len(groups)} libraries")
    return 0


if __name__ == "__main__":
    sys.exit(main())
