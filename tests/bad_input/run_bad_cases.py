#!/usr/bin/env python3
"""Bad-input corpus: every case must be refused the way the CLI promises.

usage: run_bad_cases.py TALUS_EXE CASES_DIR

Runs `TALUS_EXE gencase CASE OUTDIR` for every CASES_DIR/*.xml, with OUTDIR a path that does
not exist yet, and checks: exit code 2, nothing on stdout, exactly one non-empty line on
stderr that names the case file and contains the case's expected text, and no OUTDIR left
behind. A case states what it expects in its first line, and optionally the line the message
must point at in its second:

    <!-- expect: 'dp': 0 is outside -->
    <!-- expect-line: 4 -->

A build without a module (TALUS_MODULES) lacks its material types: a case that names a type
the build does not list (`TALUS_EXE modules`) must then be refused at that material with
"unknown material type in this build" instead of its own expectation.

Prints PASS/FAIL per case; exits 1 if any case fails or fewer than 30 cases are found (a
corpus that silently shrank is a failure too). Python 3 standard library only.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

MIN_CASES = 30
TIMEOUT_S = 30
EXPECT_RE = re.compile(r"^\s*<!--\s*expect:\s*(.*?)\s*-->\s*$")
EXPECT_LINE_RE = re.compile(r"^\s*<!--\s*expect-line:\s*(\d+)\s*-->\s*$")


def read_expectations(path):
    """Returns (substring, line or None), or raises ValueError saying what is wrong."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    m = EXPECT_RE.match(lines[0]) if lines else None
    if not m or not m.group(1):
        raise ValueError("first line is not <!-- expect: SUBSTRING -->")
    line = None
    if len(lines) > 1:
        ml = EXPECT_LINE_RE.match(lines[1])
        if ml:
            line = int(ml.group(1))
    return m.group(1), line


def build_material_types(exe):
    """The material tags this build knows, from the line `material types: <fluid> (...) ...` of
    `talus modules`."""
    out = subprocess.run([exe, "modules"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         timeout=TIMEOUT_S).stdout.decode("utf-8", errors="replace")
    for line in out.splitlines():
        if line.startswith("material types:"):
            return set(re.findall(r"<([\w-]+)>", line))
    raise RuntimeError("%s modules: no 'material types:' line in %r" % (exe, out[:200]))


def missing_types(path, known):
    """The material tags directly inside the case's <materials> that the build lacks (none for
    a case whose XML is broken on purpose: it is refused before any material)."""
    try:
        materials = ET.parse(path).getroot().find("materials")
    except ET.ParseError:
        return set()
    return {c.tag for c in materials} - known if materials is not None else set()


def check_case(exe, path, known):
    """Returns a list of reasons the case fails (empty: it passes)."""
    try:
        expect, expect_line = read_expectations(path)
    except (OSError, ValueError) as e:
        return [str(e)]
    if missing_types(path, known):
        expect, expect_line = "unknown material type in this build", None
    tmp = tempfile.mkdtemp(prefix="talus_bad_")
    outdir = os.path.join(tmp, "out")
    try:
        try:
            p = subprocess.run([exe, "gencase", path, outdir], stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            return ["timed out after %d s" % TIMEOUT_S]
        except OSError as e:
            return ["cannot run %s: %s" % (exe, e)]
        reasons = []
        out = p.stdout.decode("utf-8", errors="replace")
        err = p.stderr.decode("utf-8", errors="replace")
        if p.returncode < 0:
            reasons.append("killed by signal %d" % -p.returncode)
        elif p.returncode != 2:
            reasons.append("exit code %d, expected 2" % p.returncode)
        if out:
            reasons.append("wrote to stdout: %r" % out[:200])
        lines = err.splitlines()
        if len(lines) != 1 or not lines[0].strip():
            reasons.append("stderr is not exactly one non-empty line: %r" % err[:400])
        else:
            msg = lines[0]
            if os.path.basename(path) not in msg:
                reasons.append("message does not name the file: %r" % msg)
            if expect not in msg:
                reasons.append("message lacks %r: %r" % (expect, msg))
            if expect_line is not None and ":%d:" % expect_line not in msg:
                reasons.append("message does not point at line %d: %r" % (expect_line, msg))
        if os.path.lexists(outdir):
            reasons.append("OUTDIR was created")
        return reasons
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: run_bad_cases.py TALUS_EXE CASES_DIR\n")
        return 2
    exe, cases_dir = argv[1], argv[2]
    cases = sorted(glob.glob(os.path.join(cases_dir, "*.xml")))
    known = build_material_types(exe)
    failed = 0
    for path in cases:
        reasons = check_case(exe, path, known)
        name = os.path.basename(path)
        if reasons:
            failed += 1
            print("FAIL %s: %s" % (name, "; ".join(reasons)))
        else:
            print("PASS %s" % name)
    print("%d cases, %d passed, %d failed" % (len(cases), len(cases) - failed, failed))
    if len(cases) < MIN_CASES:
        print("FAIL: only %d cases in %s, expected at least %d" % (len(cases), cases_dir, MIN_CASES))
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
