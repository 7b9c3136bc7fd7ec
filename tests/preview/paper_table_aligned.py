#!/usr/bin/env python3
"""`evmc simulate --paper-table` in the language of the environment (--expect-wide first: the
output must hold East Asian wide characters): in every block, the columns
line up as a terminal shows them (East Asian wide characters take two columns). Cells are
separated by two or more spaces; the right-aligned columns end, and the last column starts, at the
same terminal column on every line of a block."""
import re, subprocess, sys, unicodedata

def width(s):
    return sum(2 if unicodedata.east_asian_width(c) in 'WF' else 1 for c in s)

def cells(line):
    out, pos = [], 0
    for m in re.finditer(r'\S+(?: \S+)*', line):
        out.append((width(line[:m.start()]), width(line[:m.end()])))
    return out

args = sys.argv[1:]
wide_expected = args[:1] == ['--expect-wide']
if wide_expected: args = args[1:]
text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
# In Japanese the test is about wide characters: it must see them (the translation loaded).
if wide_expected and not any(unicodedata.east_asian_width(c) in 'WF' for c in text):
    sys.exit('no wide characters in the output: was the translation loaded?\n' + text)
blocks, block = [], []
for line in text.splitlines():
    if re.search(r'\S+  +\S+  +\S+', line):
        block.append(line)
    elif block:
        blocks.append(block)
        block = []
if block: blocks.append(block)
if len(blocks) < 2:
    sys.exit('expected at least two tables, found %d:\n%s' % (len(blocks), text))
for b in blocks:
    rows = [cells(l) for l in b]
    n = len(rows[0])
    for l, r in zip(b, rows):
        if len(r) != n: sys.exit('%d cells, header has %d: %r' % (len(r), n, l))
        for k in range(1, n - 1):
            if r[k][1] != rows[0][k][1]: sys.exit('column %d ends at %d, header at %d: %r' % (k, r[k][1], rows[0][k][1], l))
        if r[n - 1][0] != rows[0][n - 1][0]: sys.exit('last column starts at %d, header at %d: %r' % (r[n - 1][0], rows[0][n - 1][0], l))
print('%d tables aligned' % len(blocks))
