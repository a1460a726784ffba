"""study_cases.csv, the list of the slope study's cases that tools/study_cases.py writes beside
them (case, scheme, angle_deg, height_m, rocks, blending_ratio, pitch_m, seed; older lists lack
seed). The study's scripts read it through read()."""
import csv
import os

from talus_tools.errors import ReadError

REQUIRED = ("case", "scheme", "angle_deg")

# The study's three rock schemes as its figures name and colour them.
SCHEME_NAME = {"N": "no rocks", "S": "small rocks (0.2 m)", "H": "huge rocks (0.4 m)"}
COLOUR = {"N": "C0", "S": "C1", "H": "C2"}


def read(cases_dir):
    """The rows of CASES_DIR/study_cases.csv as dicts, in the file's order. A missing file, or one
    without the columns case, scheme and angle_deg, raises ReadError naming it."""
    path = os.path.join(cases_dir, "study_cases.csv")
    if not os.path.exists(path):
        raise ReadError(f"{path}: missing (write the cases with tools/study_cases.py)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or any(k not in rows[0] for k in REQUIRED):
        raise ReadError(f"{path}: not a study case list (columns {', '.join(REQUIRED)})")
    return rows
