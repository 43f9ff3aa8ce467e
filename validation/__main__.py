"""``python -m validation``: write validation/report/index.md (see :mod:`validation.report`)."""
import sys

from .report import main

sys.exit(main())
