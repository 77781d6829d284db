"""``python -m minlp_track.cli``: the command line."""

import sys

from .parser import main

sys.exit(main())
