"""``python -m hapticsym.checks`` runs the ``hapticsym`` command line."""

import sys

from hapticsym.cli import main

sys.exit(main())
