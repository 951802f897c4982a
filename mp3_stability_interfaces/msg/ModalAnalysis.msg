# The modal analysis of one operating point: the vehicle, the model, the steady state and its
# eigenvalues with mode names (the paper's method, Sponziello, Frendo, Guiggiani 2008).

# stamp: the simulated time of the state analysed (or 0 for an offline study); frame_id empty
std_msgs/Header header
# vehicle name or file the model was built from (e.g. mp3)
string vehicle
# model variant (full, simplified, ...) and its name as Model.name
string model
# speed of the operating point (m/s) and its target where a sweep commanded one (m/s; 0 = none)
float64 speed
float64 target_speed
# path radius (m), positive turning left; 0 = straight
float64 radius
# true when the point was judged steady (speed and rates settled) before it was analysed
bool steady
# what the point is (e.g. "refined to the steady state at the current speed and yaw rate")
string note
SteadyState steady_state
# every eigenvalue of the state matrix A, sorted by mode then by decreasing real part
Eigenvalue[] eigenvalues
