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
) = range(30)
N_PARAM = 30

# Per-system control law for the compiled loop (N, N_CONTROL).
C_KIND, C_CURRENT, C_CHI, C_SWITCH_TEST = range(4)
N_CONTROL = 4
KIND_GIVEN = 0  # the current in C_CURRENT, held (Simulator.step)
KIND_CONSTANT_SWITCHED = 1  # strategy 1: I_c = I_0, energy switch
KIND_SIGNED_SWITCHED = 2  # strategy 2: I_c = |I_0| sgn(E_m), energy switch
KIND_CONSTANT = 3  # I_0 always on, no switch
TEST_LITERAL = 0
TEST_PHYSICAL = 1

# Per-system run bookkeeping carried between calls (N, N_RUN).
(
    R_TIME, R_STATUS, R_T_GOAL_OSC, R_T_GOAL_MEAN, R_T_TUMBLE, R_MAX_THETA, R_MAX_PHI,
    R_ON_TIME, R_REV_INDEX, R_REV_SUM, R_REV_TIME, R_REV_START, R_A_MEAN, R_CURRENT, R_T_END,
    R_WORK,
) = range(16)
N_RUN = 16
STATUS_RUNNING = 0
STATUS_DONE = 1  # reached the goal by both definitions, or its end time
STATUS_TUMBLED = 2
STATUS_NONFINITE = 3

# Diagnostics (N, N_DIAG).
(
    D_A, D_ALTITUDE, D_ECC, D_INC, D_RAAN, D_ARGLAT, D_BX, D_BY, D_BZ, D_EMF, D_B_THETA,
    D_B_PHI, D_LORENTZ_POWER, D_DENSITY, D_VREL, D_OMEGA_ORBIT,
) = range(16)
N_DIAG = 16

# History record columns.
H_TIME, H_A_OSC, H_A_MEAN, H_THETA, H_PHI, H_CURRENT, H_EMF = range(7)
N_HIST = 7
