#!/usr/bin/env python3
"""Independent SpOC-3 evaluator, written from the rules in ../shared/benchmarks/spoc3/README.md (not
from EVMC's code): replays a decision vector in SpOC-3's own resolution order and reports the
commands, how many were skipped as illegal, and the cubes placed on target cells of their type.

    tools/spoc3_eval.py PROBLEM_DIR CHROMOSOME.txt
"""
import csv, sys
from collections import deque

def load(path):
    rows = list(csv.reader(open(path)))[1:]
    return [(int(r[0]), (int(r[1]), int(r[2]), int(r[3])), int(r[4])) for r in rows]

d = sys.argv[1]
init = load(d + '/initial.csv'); targ = load(d + '/target.csv')
pos = {i: c for i, c, t in init}; typ = {i: t for i, c, t in init}
occ = {c: i for i, c, t in init}
want = {c: t for i, c, t in targ}
vec = [int(x) for x in open(sys.argv[2]).read().replace(',', ' ').split()]
planes = {0: ((1,0,0),(0,1,0)), 1: ((0,1,0),(0,0,1)), 2: ((1,0,0),(0,0,1))}
def add(a, b, k=1): return (a[0]+k*b[0], a[1]+k*b[1], a[2]+k*b[2])
def to3(plane, v):
    r, u = planes[plane]; return (r[0]*v[0]+u[0]*v[1], r[1]*v[0]+u[1]*v[1], r[2]*v[0]+u[2]*v[1])
UP, LEFT, DOWN, RIGHT = (0,1), (-1,0), (0,-1), (1,0)
def connected_without(cube):
    c = pos[cube]
    nb = [add(c, f) for f in [(1,0,0),(-1,0,0),(0,1,0),(0,-1,0),(0,0,1),(0,0,-1)] if add(c, f) in occ]
    if len(nb) <= 1: return True
    seen = {nb[0]}; q = deque([nb[0]])
    while q:
        x = q.popleft()
        for f in [(1,0,0),(-1,0,0),(0,1,0),(0,-1,0),(0,0,1),(0,0,-1)]:
            y = add(x, f)
            if y in occ and y != c and y not in seen: seen.add(y); q.append(y)
    return len(seen) == len(occ) - 1
def try_move(cube, cmd):
    plane, cw = cmd // 2, cmd % 2 == 1
    C = pos[cube]
    def j_of(i2): return (-i2[1], i2[0]) if cw else (i2[1], -i2[0])
    order90 = [UP, LEFT, DOWN, RIGHT]
    order180 = [RIGHT, LEFT, DOWN, UP] if cw else [DOWN, UP, LEFT, RIGHT]
    emp = lambda x: x not in occ
    for i2 in order90:
        i = to3(plane, i2); j = to3(plane, j_of(i2)); P = add(C, i)
        if not emp(P) and not emp(add(P, j)) and emp(add(C, j)) and emp(add(C, i, -1)) and emp(add(add(C, i, -1), j)):
            return add(C, j)
    for i2 in order180:
        i = to3(plane, i2); j = to3(plane, j_of(i2)); P = add(C, i)
        cells = [add(P, j), add(C, j), add(C, j, 2), add(P, j, 2), add(C, i, -1), add(add(C, i, -1), j)]
        if not emp(P) and all(emp(x) for x in cells):
            return add(P, j)
    return None
skipped = 0; n = 0
k = 0
while k < len(vec) and vec[k] != -1:
    cube, cmd = vec[k], vec[k+1]; k += 2; n += 1
    dest = try_move(cube, cmd) if connected_without(cube) else None
    if dest is None: skipped += 1; continue
    del occ[pos[cube]]; pos[cube] = dest; occ[dest] = cube
placed = sum(1 for i, c in pos.items() if want.get(c) == typ[i])
print(f"commands {n}, skipped {skipped}, placed {placed} of {len(pos)}")
# The challenge's fitness from its own numbers (problem.json: max_cmds, fitness_offset), when there.
import json, os
if os.path.exists(d + '/problem.json'):
    prob = json.load(open(d + '/problem.json'))
    raw = 0.9 * placed / len(pos) + 0.1 * (1 - n / prob['max_cmds'])
    off = prob['fitness_offset']
    print(f"fitness {-(raw - off) / (1 - off):.6f}")
