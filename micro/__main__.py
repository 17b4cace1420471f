"""``python -m micro``: see :mod:`micro.cli`."""

import sys

from micro.cli import main

sys.exit(main())
