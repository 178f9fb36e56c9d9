#!/usr/bin/env python3
"""`wimu paper --quick --out DIR`: checks the report and its figures (not the paper's numbers:
those are the simulation's, only their presence and form are checked here), then that a failing
step (gnuplot removed from PATH) is one line naming the step with a non-zero exit."""
import os
import re
import shutil
import subprocess
import sys

wimu, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "quick")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


r = subprocess.run([wimu, "paper", "--quick", "--out", out, "--seed", "3"], capture_output=True, text=True)
if r.returncode != 0:
    print(r.stdout, r.stderr)
    sys.exit("wimu paper --quick exited %d" % r.returncode)
report_path = os.path.join(out, "report.md")
if not os.path.isfile(report_path):
    sys.exit("no report.md")
report = open(report_path, encoding="utf-8").read()
if not report.startswith("# ") or "wimu paper --out" not in report.splitlines()[2]:
    fail("the report does not start with a title and the command that made it")

# Every table, with numeric cells: split the report into its sections.
sections = re.split(r"^## ", report, flags=re.M)
by_name = {}
for s in sections[1:]:
    m = re.match(r"(Table|Figure) (\d)", s)
    if m:
        by_name[m.group(1) + " " + m.group(2)] = s
num = re.compile(r"-?\d+\.\d+")
for t in range(1, 7):
    name = "Table %d" % t
    if name not in by_name:
        fail("no section " + name)
        continue
    rows = [l for l in by_name[name].splitlines() if l.startswith("| ") and not l.startswith("| Test |")
            and not l.startswith("| Method |")]
    data_rows = [l for l in rows if l.strip("|- ")]
    if len(data_rows) < 3:
        fail(name + ": fewer than 3 data rows")
    for l in data_rows:
        cells = [c.strip() for c in l.strip().strip("|").split("|")][1:]
        numeric = [c for c in cells if num.search(c)]
        if len(numeric) < len(cells) // 2:
            fail(name + ": a row without numbers: " + l)
        # n/a is allowed only for the surrogate sigma_u: with a = b the exact map is undefined.
        if any("nan" in c or (c.startswith("n/a") and t not in (3, 4)) for c in cells):
            fail(name + ": a row with a missing number: " + l)
    # Ours beside the paper's: both columns named.
    if "paper" not in by_name[name] or "ours" not in by_name[name]:
        fail(name + ": no paper/ours columns")

for f in (1, 4, 5, 6, 7):
    name = "Figure %d" % f
    if name not in by_name:
        fail("no section " + name)
        continue
    imgs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", by_name[name])
    if not imgs:
        fail(name + ": no image")
    for img in imgs:
        p = os.path.join(out, img)
        if not os.path.isfile(p):
            fail(name + ": missing " + img)
            continue
        data = open(p, "rb").read()
        if len(data) < 2000 or not data.startswith(b"\x89PNG\r\n\x1a\n"):
            fail(name + ": %s is not a non-empty PNG (%d bytes)" % (img, len(data)))

# A failing step: without gnuplot on PATH the first plotting step (identify --plot) fails.
env = dict(os.environ, PATH="/nonexistent")
r = subprocess.run([wimu, "paper", "--quick", "--out", os.path.join(work, "broken")], capture_output=True,
                   text=True, env=env)
lines = [l for l in r.stderr.splitlines() if l.strip()]
if r.returncode == 0:
    fail("a failing step did not give a non-zero exit")
if len(lines) != 1 or "step identify-static-" not in lines[0] or "failed" not in lines[0]:
    fail("a failing step is not one line naming the step: %r" % r.stderr)

if failures:
    sys.exit("%d failure(s)" % len(failures))
print("ok: report with tables 1-6, figures 1, 4-7; failing step reported as: " + lines[0])
