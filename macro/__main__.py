"""``python -m macro``: see :mod:`macro.cli`."""

import sys

from macro.cli import main

sys.exit(main())
