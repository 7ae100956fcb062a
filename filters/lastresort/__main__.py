"""``python -m lastresort``: the command line (lastresort.cli)."""
import sys

from .cli import main

sys.exit(main())
