"""``python -m bt_linebot`` is the same as the ``bt-linebot`` command."""

import sys

from bt_linebot.cli import main

sys.exit(main())
