"""Where the repository's folders are, seen from the package (installed in place: tools/setup.sh)."""
import os

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
XML_CASES = os.path.join(REPO, "xml_cases")
REFERENCE = os.path.join(REPO, "reference")
DEFAULT_TALUS = os.path.join(REPO, "build", "release", "talus")
