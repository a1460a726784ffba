#!/usr/bin/env python3
"""The hard-case suite (docs/validation.md, "Reliability checks"): four
runs that push the solver where it breaks first, each checked by talus_tools.hard_case_checks for
no NaN, no lost particle, bounded total energy and no interpenetration beyond 5 % of dp.

  slope_huge_rocks   the study's 45 deg slope with huge (0.4 m) rocks, H45 of
                     tools/study_cases.py: 12 m of cohesive soil, 188 rocks, failing; to 5 s
  cohesive_slope     xml_cases/tcase2_cohesive_slope.xml at full strength (it fails); to 5 s
  rock_onto_pile     xml_cases/hard/rock_onto_pile.xml: a disc at 10 m/s onto three stiff
                     rocks; 0.6 s
  rock_stack         xml_cases/hard/rock_stack.xml: three stiff rocks at rest; 10 s

  bench/hard_cases.py [--out out/hard_cases] [--threads 2] [--dp 0.1] [--quick] [--only NAME,...]
                      [--talus build/release/talus]

--quick (CI, about 2 minutes on 2 cores): the slope with rocks to 1 s, the stack to 2 s and the
rock onto the pile as above. The cohesive slope is left out: CTest tcase2_cohesive_slope runs
the same case to 6 s and asserts its run, its particles and its energy bound
(tools/talus_tools/tcases/tcase2_check.py). --dp sets the slope's resolution (default 0.1 m, 21,000
particles; the study's 0.05 m has 70,000). Prints one line per check and a table with the wall time of
each case; exits 1 when a check fails.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

from talus_tools import hard_case_checks
from talus_tools.errors import ReadError
from talus_tools.paths import DEFAULT_TALUS, REPO, XML_CASES


def with_tmax(src, dst, tmax, tout=None):
    """Copy case src to dst with <execution tmax> (and tout) replaced."""
    text = open(src).read()
    text, n = re.subn(r'tmax="[^"]*"', 'tmax="%g"' % tmax, text, count=1)
    if n != 1:
        raise SystemExit("hard_cases: %s has no <execution tmax>" % src)
    if tout is not None:
        text = re.sub(r'tout="[^"]*"', 'tout="%g"' % tout, text, count=1)
    with open(dst, "w") as f:
        f.write(text)
    return dst


def cases(args, work):
    slope_t = 1.0 if args.quick else 5.0
    stack_t = 2.0 if args.quick else 10.0
    gen = os.path.join(work, "study")
    subprocess.run([sys.executable, os.path.join(REPO, "tools", "study_cases.py"), gen, "--dp", str(args.dp),
                    "--tmax", str(slope_t), "--tout", "0.25", "--angles", "45", "--schemes", "H"],
                   check=True, stdout=subprocess.DEVNULL)
    xc = XML_CASES
    # (name, case file, the snapshot groups whose energy counts: the DEM cases' idle water
    # tank, there only because a case needs a continuum, is left out)
    out = [("slope_huge_rocks", os.path.join(gen, "H45.xml"), None)]
    if not args.quick:
        out.append(("cohesive_slope", with_tmax(os.path.join(xc, "tcase2_cohesive_slope.xml"),
                                                os.path.join(work, "cohesive_slope.xml"), 5.0, 0.25), None))
    out += [("rock_onto_pile", os.path.join(xc, "hard", "rock_onto_pile.xml"), ["rock"]),
            ("rock_stack", with_tmax(os.path.join(xc, "hard", "rock_stack.xml"),
                                     os.path.join(work, "rock_stack.xml"), stack_t), ["rock"])]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(REPO, "out", "hard_cases"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--dp", type=float, default=0.1)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default="")
    ap.add_argument("--talus", default=DEFAULT_TALUS)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="cases_", dir=args.out)
    only = set(filter(None, args.only.split(",")))
    rows, failed = [], []
    for name, xml, groups in cases(args, work):
        if only and name not in only:
            continue
        run = os.path.join(args.out, name)
        subprocess.run([args.talus, "gencase", xml, run, "--force"], check=True, stdout=subprocess.DEVNULL)
        t0 = time.time()
        rc = subprocess.run([args.talus, "run", run, "--quiet", "--threads", str(args.threads)],
                            stdout=subprocess.DEVNULL).returncode
        wall = time.time() - t0
        try:
            fig = hard_case_checks.analyse(run, groups)
            res = hard_case_checks.checks(fig)
        except (hard_case_checks.CheckError, ReadError) as e:
            res = [("readable", False, str(e))]
        res.insert(0, ("exit 0", rc == 0, "talus run exit %d" % rc))
        for check, ok, text in res:
            print("%-17s %-17s %s  %s" % (name, check, "ok  " if ok else "FAIL", text), flush=True)
            if not ok:
                failed.append("%s: %s" % (name, check))
        rows.append((name, wall, all(ok for _, ok, _ in res)))
    print("\n| case | wall (s), %d threads | checks |\n|---|---|---|" % args.threads)
    for name, wall, ok in rows:
        print("| %s | %.1f | %s |" % (name, wall, "pass" if ok else "FAIL"))
    if failed:
        print("hard_cases: failed: " + "; ".join(failed), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
