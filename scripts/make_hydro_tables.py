"""Regenerate micro/hydro/data/two_sphere_tables.npz (a few minutes on one core).

    python scripts/make_hydro_tables.py [--out FILE] [--panels 10] [--degree 12] [--h 0.005]
        [--reuse OLD.npz]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from micro.hydro import _generate  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(_generate.DEFAULT_PATH))
    ap.add_argument("--panels", type=int, default=10)
    ap.add_argument("--degree", type=int, default=12)
    ap.add_argument("--h", type=float, default=0.005)
    ap.add_argument("--reuse", default=None, help="reuse the solver samples of this table")
    a = ap.parse_args(argv)
    meta = _generate.generate(a.out, n_panels=a.panels, degree=a.degree, h=a.h, reuse=a.reuse)
    print(json.dumps(meta, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
