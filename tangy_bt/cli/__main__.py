"""``python -m tangy_bt.cli``: the same as the ``tangy`` command."""

import sys

from tangy_bt.cli.main import main

sys.exit(main())
