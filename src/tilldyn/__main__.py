"""``python -m tilldyn``: the same as the ``tilldyn`` command."""

import sys

from tilldyn.cli import main

sys.exit(main())
