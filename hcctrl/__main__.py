"""Allow ``python -m hcctrl``."""

from hcctrl.cli import main

raise SystemExit(main())
