"""Physical constants of the model (MODEL.md section 1). SI units throughout."""

MU_EARTH = 3.986004418e14  # [m^3/s^2] gravitational parameter
R_EARTH = 6378.137e3  # [m] equatorial radius (J2 and altitude reference)
J2 = 1.08262668e-3  # [-] second zonal harmonic
OMEGA_EARTH = 7.2921159e-5  # [rad/s] Earth rotation rate
IGRF_REFERENCE_RADIUS = 6371.2e3  # [m]
DIPOLE_MOMENT_PAPER = 8.0e15  # [T m^3] mu_m of eq. (20)
SECONDS_PER_DAY = 86400.0
