# Open-loop single lane change: a counter-steer torque doublet of 2 s, then a small step.
name: lane_change
duration: 10.0
steering_torque:
  - {type: lane_change, t0: 2.0, duration: 2.0, amplitude: 6.0}
  - {type: step, t0: 6.0, duration: 1.0, amplitude: 0.5}
  - {type: sine, t0: 7.0, duration: 2.0, amplitude: 0.3, frequency: 1.5}
