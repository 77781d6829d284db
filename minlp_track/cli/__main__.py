"""``python -m minlp_track.cli``: the command line."""

import sys

from . import main

sys.exit(main())
