"""Console script ``bulkvisc``: dispatch ``bulkvisc closures|micro|macro ...``.

Each package keeps its own command line in ``<package>/__main__.py``; this module only
forwards the remaining arguments, importing the chosen package lazily so that, for example,
``bulkvisc closures list`` never imports FiPy or numba.
"""

from __future__ import annotations

import importlib
import sys

PACKAGES = ("closures", "micro", "macro")


def main(argv: list[str] | None = None) -> int:
    """Run ``bulkvisc PACKAGE ARGS...``; returns the package CLI's exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: bulkvisc {closures,micro,macro} ...\n\n"
              "Dispatches to `python -m closures|micro|macro`; see `bulkvisc PACKAGE --help`.")
        return 0 if argv else 2
    package, rest = argv[0], argv[1:]
    if package not in PACKAGES:
        print(f"bulkvisc: unknown package {package!r}; choose one of {', '.join(PACKAGES)}",
              file=sys.stderr)
        return 2
    module = importlib.import_module(f"{package}.cli")
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
