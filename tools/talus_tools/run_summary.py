"""run.json, the machine-readable summary that `talus run` writes beside run.log at the end of
each invocation (docs/case-format.md, "run.json"): the case, the build, the modules in use with
their settings and end figures, steps, simulated and wall time, particle-steps per second, the
phases' seconds, and one segment per invocation (a resumed run adds one).

  from talus_tools import run_summary
  s = run_summary.read(outdir)
  s["wall_s"], s["steps"], s["case"]["dp"], s["particles"]["removed"]
  run_summary.module(s, "fluid/wcsph")["config"]["B_Pa"]
"""
import json
import os

from talus_tools.errors import ReadError

FORMAT = 1
PHASES = ("neighbours", "prepare", "rates", "integrate", "output")


def path_of(outdir):
    return os.path.join(outdir, "run.json")


def read(outdir):
    """The summary of the run in OUTDIR (a dict, as the JSON has it). Missing, not JSON or of
    another format raises ReadError."""
    path = path_of(outdir)
    try:
        with open(path) as f:
            s = json.load(f)
    except FileNotFoundError:
        raise ReadError(f"{path}: missing (no `talus run` in this folder has ended)") from None
    except (OSError, ValueError) as e:
        raise ReadError(f"{path}: not a run summary ({e})") from None
    if not isinstance(s, dict) or s.get("format") != FORMAT:
        raise ReadError(f"{path}: not a run summary of format {FORMAT}")
    return s


def finished(s):
    """Whether the last invocation reached tmax."""
    return s["status"] == "finished"


def module(s, name):
    """The entry of module NAME ({"name", "config", "summary"}), or None if the run had none."""
    return next((m for m in s["modules"] if m["name"] == name), None)


def phase_shares(s):
    """Each phase's share of the step's wall time, in %, as run.log gives them."""
    total = sum(s["phases_s"][p] for p in PHASES) or 1e-30
    return {p: 100 * s["phases_s"][p] / total for p in PHASES}


def module_shares(s):
    """{module name: % of the phases' wall time spent in its hooks}, as run.log gives them."""
    total = sum(s["phases_s"][p] for p in PHASES) or 1e-30
    return {name: 100 * sec / total for name, sec in s["module_s"].items()}


def bytes_per_particle(s):
    """(particle columns, peak memory of the process) in bytes per particle, as run.log gives
    them (integer division by the particles at the start)."""
    n0, n1 = s["particles"]["total"], s["particles"]["at_end"]
    return (s["particle_storage_bytes"] // n0 if n0 else 0, s["peak_memory_bytes"] // n1 if n1 else 0)
