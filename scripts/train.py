#!/usr/bin/env python
"""``edt-gym train``: train a PPO or SAC agent (see ``edt-gym train -h``)."""

import sys

from edt_gym.cli import main

if __name__ == "__main__":
    sys.exit(main(["train", *sys.argv[1:]]))
