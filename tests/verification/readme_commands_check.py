#!/usr/bin/env python3
"""README as a newcomer reads it (CTest `readme_commands`, label product).

1. Every command in README's code blocks is either run here or listed in LONG below with the
   reason it is not: the ones that take more than a minute, and the two commands at the top
   (the second is this suite). A command in neither fails the test, and so does an entry of
   LONG that README no longer shows.
2. The others run in README's order from the repository's root, each in `bash -c` with the
   `export` lines before it, as a user would type them. Asserted: exit status 0 within
   TIMEOUT_S = 180 s each (README promises under a minute; the margin is for a loaded
   machine). Each command's time is printed.
3. README points at nothing outside the repository: no `../`, and every repository path it
   names in backquotes (docs/, xml_cases/, tools/, ...) exists.

  tests/verification/readme_commands_check.py

Needs tools/setup.sh --tests (the commands use build/release/talus, ParaView and Xvfb). The
commands write under out/ (ignored by git). In the test suite this runs in the standalone
clone of tools/test.sh, so it checks that a fresh clone can run them.
"""
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TIMEOUT_S = 180

LONG = {
    "./tools/setup.sh && ./tools/run_case.sh slope45_earth_rock": "the main job, about 3 min",
    "./tools/setup.sh --tests && ./tools/test.sh": "the test suite itself",
    "./tools/run_case.sh dambreak2d": "2-3 min",
    "./tools/run_case.sh tcase1_granular_collapse": "about 5 min",
    "python3 -m talus_tools.tcases.tcase1 out/tcase1_granular_collapse --png out/tcase1.png":
        "needs the 5-minute T-Case 1 run before it",
    "python3 -m talus_tools.srf_sweep xml_cases/tcase2_cohesive_slope.xml --bisect 0.8 1.0 --outdir out/srf":
        "a bisection of several 10-s runs, about 10 min",
    "python3 bench/hard_cases.py --quick": "about 2 min; CTest hard_cases_quick runs it",
    "python3 bench/run_all.py": "the benchmark table, about 15 min",
    "cmake --preset release && cmake --build --preset release && ctest --preset release":
        "the release suite, which tools/test.sh runs",
    "cmake --preset debug && cmake --build --preset debug && ctest --preset debug":
        "the sanitizer suite, which tools/test.sh runs",
    "ctest --preset release -L long": "the full-resolution validations, about 20 min",
}


def readme_commands(text):
    """(command without its trailing comment, the line as written) for every line of every
    fenced code block."""
    out, inside = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            inside = not inside
            continue
        if inside and line.strip():
            out.append((re.sub(r"\s+#\s.*$", "", line).strip(), line.strip()))
    return out


def repo_paths(text):
    """Repository paths README names in backquotes: tokens under the top-level folders."""
    tops = ("docs/", "xml_cases/", "tools/", "tests/", "bench/", "src/", "reference/", ".ci/")
    for token in re.findall(r"`([^`\s]+)`", text):
        token = token.rstrip(".,:;")
        if token.startswith(tops) and not any(c in token for c in "*<>{}") and "NNNN" not in token:
            yield token


def main():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    failures = []
    if "../" in text:
        failures.append("README names a path outside the repository (../)")
    for p in sorted(set(repo_paths(text))):
        if not os.path.exists(os.path.join(ROOT, p)):
            failures.append(f"README names {p}, which the repository does not have")

    commands = readme_commands(text)
    shown = {c for c, _ in commands}
    for c in LONG:
        if c not in shown:
            failures.append(f"LONG lists a command README no longer shows: {c}")
    exports = []
    for cmd, line in commands:
        if cmd in LONG:
            print(f"skip ({LONG[cmd]}): {cmd}")
            continue
        if cmd.startswith("export "):
            exports.append(cmd)
            print(f"env: {cmd}")
            continue
        script = "set -e\n" + "\n".join(exports + [line])
        t0 = time.monotonic()
        try:
            p = subprocess.run(["bash", "-c", script], cwd=ROOT, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               timeout=TIMEOUT_S)
            rc, out = p.returncode, p.stdout
        except subprocess.TimeoutExpired as e:
            rc = "timeout"
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        dt = time.monotonic() - t0
        ok = rc == 0
        print(f"{'ok  ' if ok else 'FAIL'} {dt:6.1f} s  {cmd}")
        if not ok:
            tail = "\n      ".join(out.strip().splitlines()[-8:])
            failures.append(f"{cmd}: exit {rc} after {dt:.0f} s:\n      {tail}")
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print(f"README: {len(commands)} command lines, {len(commands) - len(LONG)} run here, all passed")


if __name__ == "__main__":
    main()
