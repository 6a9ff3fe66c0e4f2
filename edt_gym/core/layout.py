"""Index layout of the flat float64 arrays the kernels take instead of objects.

One row of the parameter array per system, so a batch may mix systems, epochs and
solar indices. Module-level integers are frozen into the compiled kernels, which is
what we want for an index layout.
"""

# State vector (N, 10).
S_P, S_F, S_G, S_H, S_K, S_L, S_THETA, S_PHI, S_THETA_DOT, S_PHI_DOT = range(10)
N_STATE = 10

# Per-system parameters (N, N_PARAM).
(
    P_MASS_M, P_MASS_S, P_MASS_T, P_LENGTH, P_AREA_M, P_AREA_S, P_TETHER_DIAMETER, P_CD,
    P_MASS, P_MSTAR, P_LEVER_M, P_LEVER_S,
    P_F107, P_F107A, P_AP, P_ATMOSPHERE_ON, P_J2_ON, P_THETA_G0,
    P_EPOCH_DOY, P_EPOCH_SEC, P_EPOCH_YEAR, P_YEAR_DAYS,
    P_FIELD_FIXED, P_BFIX_X, P_BFIX_Y, P_BFIX_Z,
    P_GOAL_A, P_TUMBLE_ANGLE, P_YEARS_PER_SECOND, P_EPOCH_CALENDAR_YEAR,
    P_MAX_CURRENT, P_DEORBIT_WEIGHT, P_HINGE_LIMIT, P_RIGID,
) = range(34)
N_PARAM = 34

# Per-system control law for the compiled loop (N, N_CONTROL).
C_KIND, C_CURRENT, C_CHI, C_SWITCH_TEST = range(4)
N_CONTROL = 4
KIND_GIVEN = 0  # the current in C_CURRENT, held (Simulator.step)
KIND_CONSTANT_SWITCHED = 1  # strategy 1: I_c = I_0, energy switch
KIND_SIGNED_SWITCHED = 2  # strategy 2: I_c = |I_0| sgn(E_m), energy switch
KIND_CONSTANT = 3  # I_0 always on, no switch
KIND_SIGNED = 4  # |I_0| sgn(E_m) always on, no switch (the rigid-tether reference)
TEST_LITERAL = 0
TEST_PHYSICAL = 1

# Per-system run bookkeeping carried between calls (N, N_RUN).
(
    R_TIME, R_STATUS, R_T_GOAL_OSC, R_T_GOAL_MEAN, R_T_TUMBLE, R_MAX_THETA, R_MAX_PHI,
    R_ON_TIME, R_REV_INDEX, R_REV_SUM, R_REV_TIME, R_REV_START, R_A_MEAN, R_CURRENT, R_T_END,
    R_WORK,
    # The performance integrals over the nu clock (trapezoid rule per control period): the
    # paper's f_F in its libration and deorbit parts, and the hinge's libration excess;
    # their values when the osculating goal was first reached (NaN before); nu travelled.
    R_J_LIBRATION, R_J_DEORBIT, R_J_HINGE, R_GOAL_J_LIBRATION, R_GOAL_J_DEORBIT,
    R_GOAL_J_HINGE, R_NU,
    # The open control period's start: integrands, orbital rate and time (R_OPEN_T is NaN
    # when no period is open); R_GOAL_OPEN: the osculating goal was reached at its end.
    R_OPEN_LIBRATION, R_OPEN_DEORBIT, R_OPEN_HINGE, R_OPEN_OMEGA, R_OPEN_T, R_GOAL_OPEN,
) = range(29)
N_RUN = 29
STATUS_RUNNING = 0
STATUS_DONE = 1  # reached the goal by both definitions, or its end time
STATUS_TUMBLED = 2
STATUS_NONFINITE = 3

# Readout (N, N_OUT): the per-system quantities of the current state that consumers (the
# env, Python policies, reports) need, from one compiled call. Flags are 0.0 or 1.0.
(
    O_TIME, O_THETA, O_PHI, O_THETA_DOT, O_PHI_DOT, O_OMEGA_ORBIT, O_BX, O_BY, O_BZ, O_EMF,
    O_B_THETA, O_B_PHI, O_ARGLAT, O_A_OSC, O_A_MEAN, O_A_GOAL, O_ALTITUDE, O_RADIUS, O_VREL,
    O_ECC, O_INC, O_RAAN, O_CURRENT, O_MAX_CURRENT, O_LORENTZ_POWER, O_J_LIBRATION,
    O_J_DEORBIT, O_J_HINGE, O_NU, O_TUMBLED, O_GOAL_OSC, O_GOAL_MEAN, O_RUNNING,
) = range(33)
N_OUT = 33

# History record columns.
H_TIME, H_A_OSC, H_A_MEAN, H_THETA, H_PHI, H_CURRENT, H_EMF = range(7)
N_HIST = 7
