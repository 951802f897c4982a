# An operating point of the vehicle model: the state, algebraic variables and inputs that the
# linearization was taken at. SI units, angles in radians (REP 103); the names are those of
# Model.state_names / Model.input_names (docs/conventions.md).

# forward speed of the rear contact point (m/s)
float64 speed
# path radius (m), positive turning left (counter-clockwise seen from above); 0 = straight
float64 radius
# yaw rate (rad/s), positive counter-clockwise seen from above
float64 yaw_rate
# true when a trim (Newton on the steady-state equations) converged to this point; false when
# the point is an instantaneous state that need not be steady
bool trimmed
# norm of the steady-state residual at this point (mixed SI units); NaN never, 0 when unknown
float64 trim_residual

# the model state x (len(state) == len(state_names)); SI units, radians, rad/s
string[] state_names
float64[] state
# the algebraic variables z of a model with constraints (may be empty)
string[] algebraic_names
float64[] algebraic
# the inputs u: steering_torque (N m), drive_force (N), rider_lean_torque (N m) where present
string[] input_names
float64[] inputs
