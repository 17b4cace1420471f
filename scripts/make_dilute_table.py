"""Regenerate the shipped dilute closure tables closures/data/dilute_kappa{,_nohi}.h5.

Usage: python scripts/make_dilute_table.py [--out-dir closures/data] [--quick]
(equivalent to ``python -m micro dilute table``).
"""

from __future__ import annotations

import argparse
import sys

from micro.dilute.table import write_tables


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out-dir", default="closures/data")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    for p in write_tables(args.out_dir, quick=args.quick):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
