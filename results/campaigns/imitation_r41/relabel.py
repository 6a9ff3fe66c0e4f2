"""Round 41's data (PROTOCOL.md): round 40's two rounds of samples with their labels in
the tilt_wide frame, from the repository root:

    python results/campaigns/imitation_r41/relabel.py     # writes runs/imitation/dagger41/

generalist39 is moved to the tilt_wide frame (agents.imitation.widen_residual_frame, its
flight unchanged wherever its residual is at least -1) as runs/imitation/dagger41/base-wide;
each anchor sample is labelled by it, each teacher sample by hinge 40 through V0Teacher
(the paper's system's 50 km drop), whose reversals that frame holds. Then

    python scripts/imitate.py --teachers paper40 --keep equatorial25 polar \
        --base runs/imitation/dagger41/base-wide --rounds 2 --from-round 1 --fit-only \
        --anchor-weight 0.5 --name dagger41
"""
import time
from pathlib import Path

from agents.imitation import HINGE40_SPEC, V0Teacher, relabel_round, widen_residual_frame
from agents.policy import TrainedAgent
from campaigns.designs import paper_system_designs

ROUND40 = Path("runs/imitation/dagger40")
OUT = Path("runs/imitation/dagger41")

if __name__ == "__main__":
    t0 = time.perf_counter()
    base = widen_residual_frame("results/agents/generalist39", OUT / "base-wide")
    drops = {d["goal_drop"] for d in paper_system_designs(16, 2060)}
    assert drops == {50.0e3}, drops
    teacher = V0Teacher(TrainedAgent.load(HINGE40_SPEC), drops.pop())
    for r in (0, 1):
        relabel_round(ROUND40 / f"round_{r}.npz", OUT / f"round_{r}.npz", base,
                      lambda o: teacher.predict(o[:, :21])[0], "tilt_wide")
        print(f"round {r} relabelled, {time.perf_counter() - t0:.0f} s", flush=True)
