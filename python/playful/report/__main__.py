"""python3 -m playful.report: the report's command line (playful.report.main)."""

import sys

from . import main

sys.exit(main())
