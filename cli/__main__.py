"""``python -m hapticsym.cli`` runs the ``hapticsym`` command line."""

import sys

from hapticsym.cli import main

sys.exit(main())
