#!/usr/bin/env python
"""``edt-gym reproduce``: the paper's Tables 3 and 4 (see ``edt-gym reproduce -h``)."""

import sys

from edt_gym.cli import main

if __name__ == "__main__":
    sys.exit(main(["reproduce", *sys.argv[1:]]))
