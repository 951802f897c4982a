# Steering-torque sine sweep over the weave range (about 0.5-4 Hz) at a constant drive force.
# Format: mp3_driver/manoeuvre.py (config/ros/README.md). Units: N m, N, s, Hz.
name: weave_chirp
duration: 22.0
steering_torque:
  - {type: chirp, t0: 2.0, duration: 20.0, amplitude: 1.5, f0: 0.5, f1: 4.0, sweep: logarithmic}
drive_force:
  - {type: step, t0: 0.0, amplitude: 120.0}
