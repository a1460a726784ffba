"""What the slope checks (tcase2_check, tcase2_softening_check, two_layer_check) share: Bishop's
factor of safety from `talus fos --json`, their command line (TALUS_EXE [--keep DIR]) and their
PASS/FAIL lines (Checks)."""
import argparse
import json
import os
import subprocess
import tempfile


def talus_fos(talus, xml, out, nslices=None):
    """`talus fos XML --json OUT/fos.json` (with --nslices when given): (path, parsed JSON)."""
    os.makedirs(out, exist_ok=True)
    js = os.path.join(out, "fos.json")
    cmd = [talus, "fos", xml, "--json", js] + (["--nslices", str(nslices)] if nslices else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(js) as f:
        return js, json.load(f)


def check_cli(doc, prefix):
    """The arguments of a check (TALUS_EXE, --keep DIR) and its work directory, made."""
    ap = argparse.ArgumentParser(description=doc.split("\n")[0])
    ap.add_argument("talus")
    ap.add_argument("--keep", help="work in this directory and keep it")
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    return args, work


class Checks:
    """check(cond, text) prints a PASS or FAIL line; check.ok stays True until one fails."""

    def __init__(self):
        self.ok = True

    def __call__(self, cond, text):
        print(("PASS " if cond else "FAIL ") + text, flush=True)
        self.ok = self.ok and bool(cond)
