"""campaigns.flights: the shipped generalist's flight per design, checked against the specs
the committed held-out campaigns flew (round 31's, and round 34's for the polar class)."""

import json
from dataclasses import asdict

import pytest

from campaigns.designs import heldout_designs
from campaigns.flights import SHIPPED_GENERALIST, generalist_flight
from edt_gym.cli import DEFAULT_AGENTS, REPO
from edt_gym.params import TetherSystem

RESULTS = REPO / "results" / "campaigns"


def flown_spec(folder) -> str:
    """The one policy of a committed campaign, its agent path cut to the shipped one."""
    (policy,) = json.loads((folder / "campaign.json").read_text())["policies"]
    head, _, _ = policy.rpartition(":")
    return f"{head}:{SHIPPED_GENERALIST}"


def test_the_flight_per_held_out_design_is_what_its_shipping_campaigns_flew():
    """Strong-current designs (04, 05, 08, 10) and the polar class (07) need no limit; the
    rest take strategy 2's fastest stable chi, as the held-out campaigns were flown with
    it, and without it the error names limit_deg and its range."""
    for design in heldout_designs():
        n = design["name"][-2:]
        flown = flown_spec(RESULTS / "imitation_r31" / "heldout" / f"heldout_s0_d31_{n}")
        if n == "07":
            flown = flown_spec(RESULTS / "caps_r34" / "heldout" / "heldout_s0_cap35_07")
            assert flown.startswith("cap:35:shield:45:")
        if n in ("04", "05", "07", "08", "10"):
            assert generalist_flight(design) == flown
            continue
        limit = float(flown.split(":")[3])
        assert generalist_flight(design, limit) == flown
        with pytest.raises(ValueError, match=r"limit_deg is needed .*\[8, 45\] deg"):
            generalist_flight(design)


def test_the_papers_system_flies_the_default_campaigns_spec_and_bad_input_is_named():
    """The paper's system (C_u I_max 0.88) flies behind 45 as the default campaign does; a
    limit outside the training range and a design without an inclination are errors."""
    paper = {**asdict(TetherSystem()), "inclination_deg": 65.0}
    assert generalist_flight(paper) in DEFAULT_AGENTS
    off_paper = {**paper, "sub_mass": 5.0}
    assert generalist_flight(off_paper, 20) == f"equator:45:shield:20:{SHIPPED_GENERALIST}"
    with pytest.raises(ValueError, match=r"limit_deg = 60 is outside .* \[8.0, 45.0\]"):
        generalist_flight(off_paper, 60)
    with pytest.raises(ValueError, match="design lacks inclination_deg"):
        generalist_flight(asdict(TetherSystem()))
