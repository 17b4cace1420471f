"""Macro test set-up: scipy FiPy solvers, quiet closure fallbacks, helpers on sys.path."""

import logging
import os
import sys
from pathlib import Path

os.environ["FIPY_SOLVERS"] = "scipy"
ROOT = Path(__file__).resolve().parents[2]
for path in (ROOT, Path(__file__).resolve().parent):
    if str(path) not in sys.path:
        sys.path.insert(0, str(path))
logging.getLogger("closures").setLevel(logging.ERROR)
