"""The paper's optimal strategy (MODEL.md section 9): a Legendre-Gauss pseudospectral
reference on the frozen-orbit libration model, re-solved every orbit and tracked by
feedback in the full simulation.

One job per module:

- :mod:`~baselines.optimal.dipole`: the tilted dipole of eq. (20) (:class:`Dipole`);
- :mod:`~baselines.optimal.model`: the non-dimensional libration model, the frozen orbit
  of a horizon (:func:`horizon_context`), C_u;
- :mod:`~baselines.optimal.lg`: LG points, differentiation matrix, barycentric
  interpolation, the mesh of a horizon;
- :mod:`~baselines.optimal.ocp`: :class:`LibrationOCP` and :class:`OCPSolution`, the fast
  and the legacy solver;
- :mod:`~baselines.optimal.codegen`: the compiled-code cache;
- :mod:`~baselines.optimal.strategy`: the tracking law and :class:`OptimalStrategy`.
"""

from baselines.optimal.dipole import Dipole, dipole_field_hat
from baselines.optimal.lg import Mesh, barycentric_weights, lagrange_eval, lg_points
from baselines.optimal.model import (
    CTX_NAMES,
    N_CTX,
    control_coefficient,
    horizon_context,
    horizon_contexts,
    model_terms,
    torque_terms,
)
from baselines.optimal.ocp import (
    DEFAULT_NODES,
    SUCCESS_STATUSES,
    LibrationOCP,
    OCPSolution,
    default_intervals,
)
from baselines.optimal.strategy import (
    DEFAULT_GAINS,
    OPTIMAL_DEORBIT_WEIGHT,
    Q_MIN,
    OptimalStrategy,
    SolveRecord,
    sim_control_gain,
    sim_nondimensional_state,
    tracking_current,
)

__all__ = [
    "CTX_NAMES", "DEFAULT_GAINS", "DEFAULT_NODES", "N_CTX", "OPTIMAL_DEORBIT_WEIGHT", "Q_MIN",
    "SUCCESS_STATUSES", "Dipole", "LibrationOCP", "Mesh", "OCPSolution", "OptimalStrategy",
    "SolveRecord", "barycentric_weights", "control_coefficient", "default_intervals",
    "dipole_field_hat", "horizon_context", "horizon_contexts", "lagrange_eval", "lg_points",
    "model_terms", "sim_control_gain", "sim_nondimensional_state", "torque_terms",
    "tracking_current",
]
