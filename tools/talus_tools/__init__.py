"""Talus' Python tools: one reader for each file that `talus run` writes, and the analyses that
use them. The readers:

  snapshots     parts/part_NNNN.h5 in order, and a group's datasets of one snapshot
  probes        probes.csv (and the CSV of `talus measure`)
  bodies        bodies.csv, the rigid bodies' time series
  run_summary   run.json, the run's machine-readable summary beside run.log
  study_list    study_cases.csv, the slope study's list of cases (tools/study_cases.py)
  measures_table  the slope study's measures tables (tools/study_measures.py), one row per run

and beside them case_xml (variants of a case's XML text), srf_sweep (the factor of safety by
strength reduction), footing and column_phi30 (the cases that a bench and a test share), slope_measures (the slope
study's soil measures: window probes, run-out, area slid, slip depth), and
tcases/ (T-Cases 1 and 2: their analyses, benches and checks).

`tools/setup.sh` installs the package in place (pip install -e); the tests run it from the tree
under test (PYTHONPATH=tools). Errors in what a reader is given raise ReadError, whose message
is one line naming the file.
"""
from talus_tools.errors import ReadError

__all__ = ["ReadError"]
