"""``python -m stripcore.cli`` = the ``stripcore`` command line."""
import sys

from . import main

sys.exit(main())
