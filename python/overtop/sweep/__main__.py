"""``python -m overtop.sweep campaign.toml ...``: the same as ``overtop sweep``."""

import sys

from overtop.sweep.cli import main

sys.exit(main())
