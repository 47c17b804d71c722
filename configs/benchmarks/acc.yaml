# Adaptive cruise control (Ames, Grizzle, Tabuada, CDC 2014, Table 1; the
# CBF-CLF-Helper ACC demo): a follower at 20 m/s, 100 m behind a lead car at
# 14 m/s, wants 24 m/s. The CLF-QP tracks the desired speed, the CBF keeps the
# headway barrier h = z - T v - (v0 - v)^2 / (2 cd g) >= 0 (relative degree 1).
# The wheel force is limited to |F| <= 0.3 m g (the model's defaults).
# The demo solves one CBF-CLF-QP; here the CLF-QP is the performance stage and
# the CBF filter projects its force onto the CBF's half-line. With one input
# that is the same answer: the CLF-QP's cost is convex in F, so its minimiser
# over the interval the CBF and the box allow is its unconstrained minimiser
# clipped to that interval, which is the projection.
# Measured (docs/benchmarks.md): min h = 1.8e-5 > 0, final v = 14.0146 m/s
# (the lead's 14), final gap 25.226 m (T v0 = 25.2 m).
model: {type: acc, mass: 1650.0, gravity: 9.81, f0: 0.1, f1: 5.0, f2: 0.25, lead_speed: 14.0}
initial_state: {p: 0.0, v: 20.0, z: 100.0}
simulation: {duration: 20.0, control_period: 0.02}
barriers:
  - {type: acc_headway, time_headway: 1.8, cd: 0.3}
controller:
  type: clf_qp
  speed_ref: 24.0
  clf_qp: {rate: 5.0, slack_weight: 2.0e-2}   # input_weight defaults to 2 / m^2
filter:
  type: cbf
  class_k: {type: linear, penalty: 5.0}
# The error-bound map over speed and gap (the position p does not enter h):
# empty where h < 0. With L[Lg h] = 0 both bounds have closed forms (the
# largest eps with max_F margin >= 0 is h + (Lf h + max_F Lg h F) / p, and
# with this symmetric force box Proposition 2's is half of it), so they grow
# with the gap:
# eps_max = 100 m covers the grid.
bound_map: {v: [10.0, 30.0, 41], z: [10.0, 110.0, 51], eps_max: 100.0}
