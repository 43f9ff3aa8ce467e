"""``python -m stripcore`` = the ``stripcore`` command line."""
import sys

from .cli import main

sys.exit(main())
