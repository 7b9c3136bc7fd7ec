#!/usr/bin/env python3
"""An independent checker written from docs/script-format.md and docs/magnets.md alone.

docs_checker.py EVMC SCRIPT_OR_FOLDER...   (a folder stands for its *.json files)

Replays each script by the documented rules (how a maneuver resolves, which magnets each role
uses, the edge numbering, the orientation notation, the polarity conversion, the default timing)
and compares every field of `evmc run-script --format json` with its own result: the resolved
move, each phase's switch commands in order, the release, the times and the first refusal. If the
documentation and evmc ever disagree, this fails.
"""
import glob
import json
import os
import subprocess
import sys

AXES = "XYZ"


def add(*vs):
    return tuple(sum(c) for c in zip(*vs))


def scale(v, k):
    return tuple(k * c for c in v)


def cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def unit(axis, sign=1):
    return tuple(sign if k == axis else 0 for k in range(3))


# docs/magnets.md, "Edges and IDs": an edge along body axis A sits at -1/+1 along (B, C), the two
# axes after A in cyclic order; the four edges of a group go (B-, C-), (B+, C-), (B+, C+), (B-, C+).
MAGNETS = {}
for a in range(3):
    b, c = (a + 1) % 3, (a + 2) % 3
    for k, (sb, sc) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        off = [0, 0, 0]
        off[b], off[c] = sb, sc
        MAGNETS[a * 4 + k + 1] = (a, tuple(off))
BY_OFFSET = {off: (mid, a) for mid, (a, off) in MAGNETS.items()}


def parse_orientation(text):
    """docs/magnets.md, "Orientation notation": the world directions of body X, Y and Z."""
    m = [[0] * 3 for _ in range(3)]  # m[world][body]
    for body in range(3):
        sign = 1 if text[2 * body] == "+" else -1
        m[AXES.index(text[2 * body + 1].upper())][body] = sign
    return m


def apply(m, v):
    return tuple(sum(m[r][k] * v[k] for k in range(3)) for r in range(3))


def apply_inverse(m, v):
    return tuple(sum(m[k][r] * v[k] for k in range(3)) for r in range(3))


def matmul(p, q):
    return [[sum(p[r][k] * q[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def quarter_turn(axis, sign):
    """Right-hand rule about the positive axis: v -> a (a.v) + sign (a x v)."""
    a = unit(axis)
    cols = []
    for k in range(3):
        e = unit(k)
        cols.append(add(scale(a, sum(x * y for x, y in zip(a, e))), scale(cross(a, e), sign)))
    return [[cols[c][r] for c in range(3)] for r in range(3)]


def magnet_at(cell, m, centre2, world_polarity):
    """The cube's magnet on the world edge centre2 and its body polarity (docs/magnets.md, Polarity)."""
    body_offset = apply_inverse(m, add(centre2, scale(cell, -2)))
    mid, body_axis = BY_OFFSET[body_offset]
    sign = sum(apply(m, unit(body_axis)))  # +1 if the body axis maps onto the positive world axis
    return mid, world_polarity * sign


def connected(cells):
    cells = set(cells)
    if not cells:
        return True
    start = next(iter(cells))
    seen, todo = {start}, [start]
    while todo:
        c = todo.pop()
        for k in range(3):
            for s in (1, -1):
                n = add(c, unit(k, s))
                if n in cells and n not in seen:
                    seen.add(n)
                    todo.append(n)
    return len(seen) == len(cells)


def resolve(cubes, req):
    """docs/script-format.md, "How a maneuver resolves". Returns a dict, or None when refused."""
    if req["cube"] not in cubes:
        return None
    at = {cell: cid for cid, (cell, _) in cubes.items()}
    c = cubes[req["cube"]][0]
    ax = AXES.index(req["axis"].upper())
    a = unit(ax)
    ccw = req["direction"].upper() == "CCW"
    u, v = (ax + 1) % 3, (ax + 2) % 3
    dirs = [unit(u), unit(v), unit(u, -1), unit(v, -1)]
    if "pivot" in req:
        if req["pivot"] not in cubes:
            return None
        d = add(cubes[req["pivot"]][0], scale(c, -1))
        if d not in dirs:
            return None
        dirs = [d]
    candidates = [i for i in dirs if add(c, i) in at]
    for i in candidates:
        j = cross(i, a) if ccw else cross(a, i)
        traversal = add(c, i, j) in at
        if traversal:
            need = [add(c, j), add(c, scale(i, -1)), add(c, scale(i, -1), j)]
        else:
            need = [add(c, i, j), add(c, j), add(c, scale(j, 2)), add(c, i, scale(j, 2)), add(c, scale(i, -1)),
                    add(c, scale(i, -1), j)]
        if any(n in at for n in need):
            continue
        if not connected([cell for cid, (cell, _) in cubes.items() if cid != req["cube"]]):
            return None
        turn = quarter_turn(ax, 1 if ccw else -1)
        if not traversal:
            turn = matmul(turn, turn)
        return {"kind": "traversal" if traversal else "pivot", "c": c, "i": i, "j": j, "a": a,
                "pivot": at[add(c, i)], "destination": at[add(c, i, j)] if traversal else at[add(c, i)],
                "to": add(c, j) if traversal else add(c, i, j), "final": matmul(turn, cubes[req["cube"]][1])}
    return None


def expected_magnets(cubes, r, duty):
    """docs/magnets.md, "Which magnets a maneuver uses" and "Phase lists are switch commands"."""
    mover, origin, dest = r["c"], cubes[r["pivot"]], cubes[r["destination"]]
    mover_m = cubes[r["cube"]][1]
    c, i, j, a = r["c"], r["i"], r["j"], r["a"]
    p = origin[0]

    def one(cid, cell, m, centre2, wp, role):
        mid, bp = magnet_at(cell, m, centre2, wp)
        return {"cube": cid, "magnet": mid, "polarity": bp, "duty": duty, "role": role, "world_polarity": wp}

    def pair(first, second, centre2, attract, role):
        return [one(first[0], first[1], first[2], centre2, 1, role),
                one(second[0], second[1], second[2], centre2, -1 if attract else 1, role)]

    C = (r["cube"], mover, mover_m)
    P = (r["pivot"], origin[0], origin[1])
    Q = (r["destination"], dest[0], dest[1])
    launch = pair(C, P, add(scale(c, 2), i, scale(j, -1)), False, "launch")
    hinge = pair(C, P, add(scale(c, 2), i, j), True, "hinge")
    hold = []
    if r["kind"] == "traversal":
        hold = pair(P, Q, add(scale(p, 2), j, a), True, "hold") + pair(P, Q, add(scale(p, 2), j, scale(a, -1)), True, "hold")
    final_c = (r["cube"], r["to"], r["final"])
    if r["kind"] == "pivot":
        catch = pair(final_c, P, add(scale(c, 2), scale(i, 3), j), True, "catch")
    else:
        catch = pair(final_c, Q, add(scale(c, 2), i, scale(j, 3)), True, "catch")
    off = lambda lst: [dict(x, polarity=0, world_polarity=0) for x in lst]
    return [launch + hinge + hold, off(launch), catch], off(hinge + hold + catch)


def timing_of(script):
    t = {"pivot": [0.20, 1.00, 0.30], "traversal": [0.15, 0.60, 0.25]}
    given = script.get("timing", {})
    for kind in t:
        for k, name in enumerate(("launch_s", "travel_s", "catch_s")):
            if name in given.get(kind, {}):
                t[kind][k] = given[kind][name]
    return t, given.get("duty", 255)


def check(evmc, path):
    problems = []
    with open(path, encoding="utf-8") as f:
        script = json.load(f)
    env = dict(os.environ, QT_QPA_PLATFORM="none-at-all", DISPLAY="")
    run = subprocess.run([evmc, "run-script", path, "--format", "json"], capture_output=True, text=True, env=env, timeout=120)
    out = json.loads(run.stdout)
    cubes = {c["id"]: (tuple(c["cell"]), parse_orientation(c.get("orientation", "+X+Y+Z"))) for c in script["cubes"]}
    timing, duty = timing_of(script)
    t = 0.0
    refused = None
    for n, req in enumerate(script.get("maneuvers", []), start=1):
        r = resolve(cubes, req)
        if r is None:
            refused = n
            break
        r["cube"] = req["cube"]
        t += req.get("pause_s", 0)
        if n > len(out["steps"]):
            problems.append(f"step {n}: the docs' rules allow it, evmc stopped before it")
            break
        got = out["steps"][n - 1]
        want = {"step": n, "cube": req["cube"], "axis": req["axis"].upper(), "direction": req["direction"].upper(),
                "kind": r["kind"], "pivot": r["pivot"], "destination": r["destination"],
                "pivot_cell": list(add(r["c"], r["i"])), "from": list(r["c"]), "to": list(r["to"])}
        for k, v in want.items():
            if got[k] != v:
                problems.append(f"step {n}: {k} is {got[k]}, the docs give {v}")
        if abs(got["start_s"] - t) > 1e-9:
            problems.append(f"step {n}: start_s {got['start_s']}, the docs give {t}")
        phases, release = expected_magnets(cubes, r, duty)
        durations = timing[r["kind"]]
        for k, (name, ph) in enumerate(zip(("Launch", "Travel", "Catch"), phases)):
            g = got["phases"][k]
            if g["phase"] != name or abs(g["duration_s"] - durations[k]) > 1e-9:
                problems.append(f"step {n}: phase {k} is {g['phase']} {g['duration_s']} s, the docs give {name} {durations[k]} s")
            strip = [{f: x[f] for f in ("cube", "magnet", "polarity", "duty", "role", "world_polarity")} for x in g["assignments"]]
            if strip != ph:
                problems.append(f"step {n} {name}: evmc switches {strip}, the docs give {ph}")
        strip = [{f: x[f] for f in ("cube", "magnet", "polarity", "duty", "role", "world_polarity")} for x in got["release"]]
        if strip != release:
            problems.append(f"step {n} release: evmc switches {strip}, the docs give {release}")
        t += sum(durations)
        cubes[req["cube"]] = (r["to"], r["final"])
    ran = (refused - 1) if refused else len(script.get("maneuvers", []))
    if len(out["steps"]) != ran:
        problems.append(f"evmc ran {len(out['steps'])} steps, the docs' rules {ran}")
    if refused and out.get("failure", {}).get("step") != refused:
        problems.append(f"the docs refuse step {refused}, evmc's failure is {out.get('failure')}")
    if not refused and "failure" in out:
        problems.append(f"evmc refuses {out['failure']}, the docs' rules do not")
    if abs(out["duration_s"] - t) > 1e-9:
        problems.append(f"duration_s {out['duration_s']}, the docs give {t}")
    if run.returncode != (1 if refused else 0):
        problems.append(f"exit code {run.returncode}")
    return ran, problems


def main():
    if len(sys.argv) < 3:
        print("usage: docs_checker.py EVMC SCRIPT_OR_FOLDER...", file=sys.stderr)
        return 2
    paths = []
    for arg in sys.argv[2:]:
        paths += sorted(glob.glob(os.path.join(arg, "*.json"))) if os.path.isdir(arg) else [arg]
    failed = 0
    for path in paths:
        ran, problems = check(sys.argv[1], path)
        for p in problems[:5]:
            print(f"FAIL {os.path.basename(path)}: {p}")
        failed += bool(problems)
        print(f"{os.path.basename(path)}: {ran} steps compared, {len(problems)} disagreements")
    print(f"{len(paths) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
