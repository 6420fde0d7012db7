"""``python -m autograder``: the same as the ``kinegrade`` command."""

import sys

from .cli import main

sys.exit(main())
