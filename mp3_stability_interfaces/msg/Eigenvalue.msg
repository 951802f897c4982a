# One eigenvalue lambda = re + j im of a vehicle linearized at an operating point, with the
# name of the vibration mode it belongs to. A complex pair appears as two entries (im > 0 and
# im < 0) with the same mode name.

# real part (1/s): > 0 grows (unstable), < 0 decays
float64 re
# imaginary part (rad/s): the damped angular frequency, signed
float64 im
# damped frequency |im| / (2 pi) (Hz); 0 for a real eigenvalue
float64 frequency
# damping ratio -re / |lambda| (dimensionless): 1 for a decaying real root, -1 for a growing
# one, 0 for an undamped pair and for lambda = 0
float64 damping_ratio
# mode name (weave, wobble, capsize, ...; docs/contracts.md, "Mode names")
string mode
# branch label of a speed sweep (the mode branch the root was tracked on); empty when the
# eigenvalue comes from a single operating point
string branch
