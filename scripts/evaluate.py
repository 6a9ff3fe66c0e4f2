#!/usr/bin/env python
"""``edt-gym evaluate``: a campaign over paired random starts (see ``edt-gym evaluate -h``)."""

import sys

from edt_gym.cli import main

if __name__ == "__main__":
    sys.exit(main(["evaluate", *sys.argv[1:]]))
