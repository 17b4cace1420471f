"""Small helpers shared by the command lines of closures, micro and macro."""

from __future__ import annotations

import re

_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|nan)$", re.IGNORECASE)


def protect_negative_numbers(argv: list[str]) -> list[str]:
    """Let argparse read negative numbers in scientific notation as values.

    argparse only recognises ``-5`` and ``-.5`` as numbers; ``--pe -1e4`` would be taken for
    an unknown option. Prefixing such tokens with a space keeps them positional values, and
    ``float(" -1e4")`` still parses them.
    """
    return [f" {a}" if _NUMBER.match(a) else a for a in argv]
