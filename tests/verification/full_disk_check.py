#!/usr/bin/env python3
"""A full disk stops a run cleanly (docs/validation.md, "Reliability checks").

  full_disk_check.py TALUS_EXE

Mounts a 3 MB tmpfs (needs root; exits 77, "skipped" for CTest, where mounting is not
allowed), generates the dam break at dp = 0.02 m into it (case.h5 is 0.67 MB, a snapshot
0.42 MB) and runs it until the disk fills. Asserts:
  - talus run exits with status 1 and prints exactly one line on stderr, which says the disk
    may be full;
  - every parts/part_NNNN.h5 left is complete (opens, has its time) and parts.xmf lists exactly
    those snapshots; no .tmp file is left behind (the partial snapshot is removed, which also
    gives its space back);
  - run.log ends with the FAILED line and the count of intact snapshots;
  - the run resumes from the last intact snapshot once it has room (copied to a normal
    directory, `talus run --resume` to 0.2 s exits 0).
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py

from talus_tools import snapshots
from talus_tools.case_xml import set_attr
from talus_tools.paths import XML_CASES

SKIP = 77


def main():
    talus = sys.argv[1]
    mnt = tempfile.mkdtemp(prefix="talus_fulldisk_")
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=3M", "tmpfs", mnt],
                                           capture_output=True).returncode != 0:
        print("SKIP: cannot mount a small tmpfs here (needs root)")
        os.rmdir(mnt)
        return SKIP
    ok = True

    def check(cond, text):
        nonlocal ok
        print(("PASS " if cond else "FAIL ") + text, flush=True)
        ok = ok and bool(cond)

    work = tempfile.mkdtemp(prefix="talus_fulldisk_work_")
    try:
        xml = open(os.path.join(XML_CASES, "dambreak2d.xml")).read()
        xml = set_attr(xml, "constants", "dp", "0.02")
        case = os.path.join(work, "db.xml")
        open(case, "w").write(xml)
        out = os.path.join(mnt, "db")
        subprocess.run([talus, "gencase", case, out], check=True, stdout=subprocess.DEVNULL)
        r = subprocess.run([talus, "run", out, "--quiet", "--tmax", "1.5"], capture_output=True, text=True)
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(r.returncode == 1, "run on a full disk exits 1 (got %d)" % r.returncode)
        check(len(lines) == 1 and "disk full" in lines[0], "one stderr line naming the full disk: %r" % lines)
        parts = snapshots.paths(out, required=False)
        times = []
        for p in parts:
            try:
                with h5py.File(p, "r") as f:
                    times.append(float(f.attrs["time"]))
            except Exception as e:  # noqa: BLE001 - any failure to read is the finding
                check(False, "%s is readable (%s)" % (p, e))
        check(len(parts) >= 2 and len(times) == len(parts),
              "%d snapshots left, all readable (times %s)" % (len(parts), times))
        tmps = glob.glob(os.path.join(out, "**", "*.tmp"), recursive=True)
        check(not tmps, "no .tmp left behind: %s" % tmps)
        xmf = open(os.path.join(out, "parts.xmf")).read()
        listed = sorted(set(re.findall(r"part_\d{4}\.h5", xmf)))
        check(listed == [os.path.basename(p) for p in parts], "parts.xmf lists exactly the intact snapshots")
        log = open(os.path.join(out, "run.log")).read().strip().splitlines()
        check(any(l.startswith("FAILED:") for l in log[-3:]) and "intact: %d" % len(parts) in log[-1],
              "run.log ends with FAILED and the intact count: %r" % log[-2:])
        resumed = os.path.join(work, "db")
        shutil.copytree(out, resumed)
        r2 = subprocess.run([talus, "run", resumed, "--resume", "--quiet", "--tmax", "0.2"],
                            capture_output=True, text=True)
        check(r2.returncode == 0, "resumes with room and reaches 0.2 s (exit %d, %s)" % (r2.returncode, r2.stderr.strip()))
    finally:
        subprocess.run(["umount", mnt])
        os.rmdir(mnt)
        shutil.rmtree(work, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
