# A 50 ms steering-torque pulse that excites wobble (about 6-10 Hz), then free response.
name: wobble_impulse
duration: 5.0
steering_torque:
  - {type: impulse, t0: 1.0, amplitude: 20.0, width: 0.05}
