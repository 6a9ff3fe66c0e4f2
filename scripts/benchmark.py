#!/usr/bin/env python
"""``edt-gym benchmark``: speed figures by section (see ``edt-gym benchmark -h``)."""

import sys

from edt_gym.cli import main

if __name__ == "__main__":
    sys.exit(main(["benchmark", *sys.argv[1:]]))
