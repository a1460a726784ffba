#!/usr/bin/env python3
"""Every XML file the project ships or generates is well-formed, by a strict parser (CTest
`xml_well_formed`, label unit).

Python's xml.etree.ElementTree (expat) parses:
1. every .xml, .xmf and .pvd file in the repository (xml_cases/, tests/, and any other), except
   the bad-input corpus tests/bad_input/cases/, whose malformed files are meant to be refused;
2. the 27 slope-study cases that tools/study_cases.py generates, at its default dp and in its
   quick mode;
3. what talus writes: case.xmf (gencase), parts.xmf (run) and vtk/parts.pvd (vtk), for
   xml_cases/rock_drop.xml run to 0.02 s. The .vtu files are not XML documents: VTK appends
   their arrays as raw bytes.

  tests/verification/xml_well_formed_check.py build/release/talus

The case reader refuses malformed XML itself (src/case/xml_well_formed.hpp); this check makes
sure the project never hands a user a file that other tools would refuse.
"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SKIP_DIRS = {".git", "build", "out", "__pycache__", os.path.join("tests", "bad_input", "cases")}


def shipped():
    for top, dirs, files in os.walk(ROOT):
        rel = os.path.relpath(top, ROOT)
        dirs[:] = [d for d in dirs if os.path.normpath(os.path.join(rel, d)) not in SKIP_DIRS]
        for f in files:
            if f.endswith((".xml", ".xmf", ".pvd")):
                yield os.path.join(top, f)


def check(path, bad, checked):
    try:
        ET.parse(path)
    except ET.ParseError as e:
        bad.append(f"{os.path.relpath(path, ROOT) if path.startswith(ROOT) else path}: {e}")
    checked.append(path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    talus = os.path.abspath(sys.argv[1])
    bad, checked = [], []
    for path in shipped():
        check(path, bad, checked)
    n_shipped = len(checked)
    with tempfile.TemporaryDirectory(prefix="talus_xml_") as tmp:
        for mode, extra in (("default", []), ("quick", ["--quick"])):
            d = os.path.join(tmp, mode)
            subprocess.run([sys.executable, os.path.join(ROOT, "tools", "study_cases.py"), d] + extra,
                           check=True, stdout=subprocess.DEVNULL)
            generated = sorted(f for f in os.listdir(d) if f.endswith(".xml"))
            if len(generated) != 27:
                bad.append(f"tools/study_cases.py {' '.join(extra)}: {len(generated)} cases, expected 27")
            for f in generated:
                check(os.path.join(d, f), bad, checked)
        run = os.path.join(tmp, "rock_drop")
        for cmd in ([talus, "gencase", os.path.join(ROOT, "xml_cases", "rock_drop.xml"), run],
                    [talus, "run", run, "--tmax", "0.02", "--quiet"], [talus, "vtk", run]):
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        for f in ("case.xmf", "parts.xmf", os.path.join("vtk", "parts.pvd")):
            check(os.path.join(run, f), bad, checked)
    print(f"{len(checked)} files parsed: {n_shipped} in the repository, {len(checked) - n_shipped} generated")
    if n_shipped < 12:
        bad.append(f"only {n_shipped} XML files found in the repository (expected the cases)")
    if bad:
        print("not well-formed:\n  " + "\n  ".join(bad))
        sys.exit(1)
    print("all well-formed")


if __name__ == "__main__":
    main()
