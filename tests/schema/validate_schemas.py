#!/usr/bin/env python3
"""Checks the JSON schemas in docs/schemas against what evmc reads and prints.

validate_schemas.py EVMC SOURCE_DIR

- every schema is a valid draft 2020-12 schema;
- every built-in script, shape and example project validates, and `evmc check` accepts it;
- `evmc run-script --format json` of every built-in script (and of a refused script, and of one with
  cube IDs above 511) validates against the output schema; its command words follow the bit layout
  of docs/magnets.md and its CSV output lists the same commands;
- deliberately wrong documents are rejected by the schema, and the wrong script and shape files by
  `evmc check` too (exit 2), so schema and reader agree in both directions;
- variants the docs promise are accepted (lower-case axes, directions and orientations) by both.

Debian's python3-jsonschema (4.10) and newer releases (with the `referencing` library) both work.
"""
import copy
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

try:
    import jsonschema
except ImportError:
    print("validate_schemas.py: the Python module jsonschema is missing (Debian: python3-jsonschema; tools/dev deps installs it)",
          file=sys.stderr)
    sys.exit(1)

SCHEMA_NAMES = {
    "script": "evmc-script.schema.json",
    "shape": "evmc-shape.schema.json",
    "project": "evmc-project.schema.json",
    "output": "evmc-run-script-output.schema.json",
}

failures = []


def fail(what):
    failures.append(what)
    print("FAIL: " + what)


def load_schemas(schema_dir):
    """The schemas by their file URIs: the references between them are relative file names, resolved
    as a tool that reads the files from disk resolves them."""
    store = {}
    for name in SCHEMA_NAMES.values():
        path = (schema_dir / name).resolve()
        with open(path, encoding="utf-8") as f:
            store[path.as_uri()] = json.load(f)
    return store


def make_validators(store, schema_dir):
    """One validator per schema; each validates through a $ref to the schema's URI so that every
    reference resolves against the URI of the file it stands in."""
    try:
        from referencing import Registry, Resource
        registry = Registry().with_resources((uri, Resource.from_contents(s)) for uri, s in store.items())
        make = lambda uri: jsonschema.Draft202012Validator({"$ref": uri}, registry=registry)
    except ImportError:  # jsonschema < 4.18
        make = lambda uri: jsonschema.Draft202012Validator(
            {"$ref": uri}, resolver=jsonschema.RefResolver(uri, store[uri], store=store))
    out = {}
    for key, name in SCHEMA_NAMES.items():
        uri = (schema_dir / name).resolve().as_uri()
        schema = store[uri]
        if schema.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
            fail(f"{name}: $schema is not draft 2020-12")
        try:
            jsonschema.Draft202012Validator.check_schema(schema)
        except jsonschema.exceptions.SchemaError as e:
            fail(f"{name}: not a valid schema: {e.message}")
        out[key] = make(uri)
    return out


def errors_of(validator, doc):
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def expect_valid(validators, kind, doc, what):
    errs = errors_of(validators[kind], doc)
    if errs:
        e = errs[0]
        fail(f"{what}: rejected by {SCHEMA_NAMES[kind]} at /{'/'.join(map(str, e.absolute_path))}: {e.message}")
        return False
    return True


def expect_invalid(validators, kind, doc, what):
    if not errors_of(validators[kind], doc):
        fail(f"{what}: accepted by {SCHEMA_NAMES[kind]}, but it is wrong")
        return False
    return True


def run(evmc, *args):
    env = dict(os.environ, QT_QPA_PLATFORM="none-at-all", DISPLAY="")
    return subprocess.run([evmc, *args], capture_output=True, text=True, env=env, timeout=120)


def evmc_check(evmc, tmp, doc, name):
    path = Path(tmp) / name
    path.write_text(json.dumps(doc, indent=2), encoding="utf-8")
    return run(evmc, "check", str(path)), path


def check_words(out, what):
    """The command word of every assignment, from the bit layout documented in docs/magnets.md."""
    code = {0: 0b00, 1: 0b01, -1: 0b11}
    for s in out["steps"]:
        for a in [x for ph in s["phases"] for x in ph["assignments"]] + s["release"]:
            want = None if a["cube"] > 511 else (a["cube"] << 6) | (a["magnet"] << 2) | code[a["polarity"]]
            if a["word"] != want:
                fail(f"{what}: step {s['step']} cube {a['cube']} magnet {a['magnet']}: word {a['word']}, layout gives {want}")
                return


def check_stops_at_first_refusal(out, what, refused):
    numbers = [s["step"] for s in out["steps"]]
    if numbers != list(range(1, len(numbers) + 1)):
        fail(f"{what}: steps are not numbered 1..{len(numbers)}: {numbers}")
    if refused != ("failure" in out):
        fail(f"{what}: failure object {'missing' if refused else 'unexpected'}")
    elif refused and out["failure"]["step"] != len(numbers) + 1:
        fail(f"{what}: failure.step {out['failure']['step']} does not follow the {len(numbers)} steps that ran")


def check_csv_matches_json(evmc, script_path, out, what):
    """The CSV lists the JSON's commands in order: each phase's assignments at the phase start, then the release."""
    r = run(evmc, "run-script", str(script_path), "--format", "csv")
    rows = list(csv.reader(io.StringIO(r.stdout)))
    if not rows or rows[0] != ["step", "phase", "time_s", "cube", "magnet", "polarity", "duty", "role", "word"]:
        fail(f"{what}: CSV header is {rows[:1]}")
        return
    want = []
    for s in out["steps"]:
        t = s["start_s"]
        for ph in s["phases"]:
            want += [(s["step"], ph["phase"], t, a) for a in ph["assignments"]]
            t += ph["duration_s"]
        want += [(s["step"], "Release", t, a) for a in s["release"]]
    got = rows[1:]
    if len(got) != len(want):
        fail(f"{what}: CSV has {len(got)} commands, JSON {len(want)}")
        return
    for row, (step, phase, t, a) in zip(got, want):
        expected = [str(step), phase, f"{t:.3f}", str(a["cube"]), str(a["magnet"]), str(a["polarity"]), str(a["duty"]),
                    a["role"], "" if a["word"] is None else str(a["word"])]
        if row != expected:
            fail(f"{what}: CSV row {row} differs from the JSON's {expected}")
            return


def run_script_json(evmc, path, want_code, what):
    r = run(evmc, "run-script", str(path), "--format", "json")
    if r.returncode != want_code:
        fail(f"{what}: exit code {r.returncode}, wanted {want_code}: {r.stderr.strip()}")
        return None
    try:
        return json.loads(r.stdout)
    except json.JSONDecodeError as e:
        fail(f"{what}: output is not JSON: {e}")
        return None


def main():
    if len(sys.argv) != 3:
        print("usage: validate_schemas.py EVMC SOURCE_DIR", file=sys.stderr)
        return 2
    evmc, root = sys.argv[1], Path(sys.argv[2])
    schema_dir = root / "docs" / "schemas"
    store = load_schemas(schema_dir)
    v = make_validators(store, schema_dir)
    checked = 0

    scripts = sorted((root / "resources" / "scripts").glob("*.json"))
    shapes = sorted((root / "resources" / "shapes").glob("*.json"))
    projects = sorted((root / "docs" / "examples").glob("*.evmc"))
    if not scripts or not shapes or not projects:
        fail(f"expected built-in scripts, shapes and an example project, found {len(scripts)}, {len(shapes)}, {len(projects)}")

    with tempfile.TemporaryDirectory() as tmp:
        for kind, files in (("script", scripts), ("shape", shapes), ("project", projects)):
            for f in files:
                doc = json.loads(f.read_text(encoding="utf-8"))
                expect_valid(v, kind, doc, f.name)
                checked += 1
                if kind != "project":
                    r = run(evmc, "check", str(f))
                    if r.returncode != 0:
                        fail(f"{f.name}: evmc check exits {r.returncode}: {r.stderr.strip()}")

        # Outputs: every built-in script, a refused one, and one whose cube IDs exceed the radio's 511.
        high = {"format": "evmc-script", "version": 1, "name": "beyond the radio's cube IDs",
                "cubes": [{"id": 1, "cell": [0, 0, 0]}, {"id": 600, "cell": [1, 0, 0], "orientation": "+y-x+z"}],
                "maneuvers": [{"cube": 600, "axis": "z", "direction": "ccw"}]}
        high_path = Path(tmp) / "high-ids.json"
        high_path.write_text(json.dumps(high), encoding="utf-8")
        cases = [(p, 0, False) for p in scripts + shapes[:1]] + [
            (root / "tests" / "cli" / "data" / "illegal-step.json", 1, True),
            (root / "tests" / "schema" / "data" / "rotated-timed.json", 1, True), (high_path, 0, False)]
        outputs = {}
        for path, code, refused in cases:
            what = f"run-script {path.name}"
            out = run_script_json(evmc, path, code, what)
            if out is None:
                continue
            outputs[path.name] = out
            expect_valid(v, "output", out, what)
            check_words(out, what)
            check_stops_at_first_refusal(out, what, refused)
            check_csv_matches_json(evmc, path, out, what)
            checked += 1
        kinds = {s["kind"] for o in outputs.values() for s in o["steps"]}
        if kinds != {"pivot", "traversal"}:
            fail(f"the outputs checked hold the maneuver kinds {sorted(kinds)}, not both")
        if "high-ids.json" in outputs:
            words = [a["word"] for s in outputs["high-ids.json"]["steps"] for a in s["release"]]
            if None not in words or all(w is None for w in words):
                fail(f"high-ids.json: expected null words for cube 600 and numbers for cube 1, got {words}")

        # Variants the documentation promises, accepted by the schema and by evmc alike.
        base = json.loads((root / "resources" / "scripts" / "pivot.json").read_text(encoding="utf-8"))
        accepted = []
        d = copy.deepcopy(base); d["maneuvers"][0].update(axis="z", direction="ccw"); accepted.append(("lower-case axis and direction", d))
        d = copy.deepcopy(base); d["cubes"][1]["orientation"] = "-z+y+x"; accepted.append(("lower-case orientation", d))
        d = copy.deepcopy(base); d["cubes"][1]["cell"] = [1.0, 0, 0]; accepted.append(("1.0 as a whole number", d))
        d = copy.deepcopy(base); d["timing"] = {"pivot": {"travel_s": 2}, "duty": 128}; accepted.append(("partial timing", d))
        d = copy.deepcopy(base); del d["maneuvers"]; accepted.append(("no maneuvers field", d))
        for k, (what, doc) in enumerate(accepted):
            expect_valid(v, "script", doc, what)
            r, _ = evmc_check(evmc, tmp, doc, f"accepted-{k}.json")
            if r.returncode != 0:
                fail(f"{what}: evmc check exits {r.returncode}: {r.stderr.strip()}")
            checked += 1

        # Wrong script and shape files: the schema and `evmc check` (exit 2) both refuse them.
        shape = json.loads((root / "resources" / "shapes" / "chair.json").read_text(encoding="utf-8"))
        wrong = []
        def script_with(what, change, kind="script", start=base):
            d = copy.deepcopy(start)
            change(d)
            wrong.append((what, kind, d))
        script_with("axis Q", lambda d: d["maneuvers"][0].update(axis="Q"))
        script_with("direction Cw (mixed case)", lambda d: d["maneuvers"][0].update(direction="Cw"))
        script_with("unknown field", lambda d: d.update(colour="red"))
        script_with("unknown cube field", lambda d: d["cubes"][0].update(colour="red"))
        script_with("cell 1.5", lambda d: d["cubes"][1].update(cell=[1.5, 0, 0]))
        script_with("cell of two numbers", lambda d: d["cubes"][1].update(cell=[1, 0]))
        script_with("cube ID 0", lambda d: d["cubes"][0].update(id=0))
        script_with("version 2", lambda d: d.update(version=2))
        script_with("no version", lambda d: d.pop("version"))
        script_with("no cubes", lambda d: d.update(cubes=[]))
        script_with("reflected orientation", lambda d: d["cubes"][1].update(orientation="+X+Y-Z"))
        script_with("orientation with a repeated axis", lambda d: d["cubes"][1].update(orientation="+X+X+Z"))
        script_with("duty 256", lambda d: d.update(timing={"duty": 256}))
        script_with("launch_s 61", lambda d: d.update(timing={"pivot": {"launch_s": 61}}))
        script_with("pause_s -1", lambda d: d["maneuvers"][0].update(pause_s=-1))
        script_with("maneuver without direction", lambda d: d["maneuvers"][0].pop("direction"))
        script_with("comment not a string", lambda d: d["maneuvers"][0].update(comment=3))
        script_with("shape with a maneuver", lambda d: d.update(maneuvers=[{"cube": 1, "axis": "Z", "direction": "CW"}]),
                    "shape", shape)
        script_with("shape format misspelt", lambda d: d.update(format="evmc-shapes"), "shape", shape)
        for k, (what, kind, doc) in enumerate(wrong):
            expect_invalid(v, kind, doc, what)
            r, path = evmc_check(evmc, tmp, doc, f"wrong-{k}.json")
            if r.returncode != 2:
                fail(f"{what}: evmc check exits {r.returncode}, wanted 2 (bad input)")
            checked += 1

        # Wrong projects and outputs: the schema refuses them (projects' reader: tests/app/project_test.cpp).
        if projects:
            p = json.loads(projects[0].read_text(encoding="utf-8"))
            for what, change in (("project without script", lambda d: d.pop("script")),
                                 ("project next_step -1", lambda d: d.update(next_step=-1)),
                                 ("project version 2", lambda d: d.update(version=2)),
                                 ("project with a bad embedded axis", lambda d: d["script"]["maneuvers"][0].update(axis="W"))):
                d = copy.deepcopy(p)
                change(d)
                expect_invalid(v, "project", d, what)
                checked += 1
        good = outputs.get("traversal.json")
        if good:
            def out_with(what, change):
                d = copy.deepcopy(good)
                change(d)
                expect_invalid(v, "output", d, what)
            launch = lambda d: d["steps"][0]["phases"][0]["assignments"]
            out_with("assignment without word", lambda d: launch(d)[0].pop("word"))
            out_with("null word for cube 3", lambda d: launch(d)[0].update(word=None))
            out_with("word for cube 600", lambda d: launch(d)[0].update(cube=600))
            out_with("polarity 2", lambda d: launch(d)[0].update(polarity=2))
            out_with("off magnet with a world polarity", lambda d: d["steps"][0]["release"][0].update(world_polarity=1))
            out_with("Travel switching a magnet on", lambda d: d["steps"][0]["phases"][1]["assignments"][0].update(polarity=1, world_polarity=1))
            out_with("traversal without its hold pairs", lambda d: d["steps"][0]["phases"][0].update(assignments=launch(d)[:4]))
            out_with("phases out of order", lambda d: d["steps"][0]["phases"].reverse())
            out_with("failure without reason", lambda d: d.update(failure={"step": 2, "line": 3}))
            out_with("unknown field", lambda d: d.update(extra=1))
            checked += 10

    print(f"{checked} documents checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
