"""``python -m closures``: see :mod:`closures.cli`."""

import sys

from closures.cli import main

sys.exit(main())
