# Crossing two lanes past a car: red (autonomous, kinematic bicycle) starts in the
# right lane at 5 m/s, wants the left one, 7 m across, and 6.5 m/s; blue drives at
# 5 m/s in the middle lane, half a length ahead (constant velocity); yellow
# (human, double integrator) drives in the left lane ahead. Red must pass blue
# before it can cross its lane. Exact collision model, 0.3 m margin.
scenario: crossing
sampling_time: 0.2
horizon: 15
steps: 60

road:
  lower_edge: -1.75
  upper_edge: 8.75
  lane_centres: [0.0, 3.5, 7.0]

collision:
  model: separating_hyperplane
  margin: 0.3            # m, kept between every pair at all times
  pairs:
    - [red, blue]
    - [red, yellow]
    - [yellow, blue]

vehicles:
  - name: red
    role: autonomous
    goal: {type: lane, lane_y: 7.0}          # in the left lane, heading settled
    dynamics: kinematic_bicycle
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [0.0, 0.0, 0.0, 5.0]
    input_lower: [-3.0, -0.5]
    input_upper: [2.0, 0.5]
    road_boundary: true
    parameters: {lane: 0.1, speed: 0.2, acceleration: 0.1, steering: 0.5}
    costs:
      - {type: lane, lane_y: 7.0, weight: lane}
      - {type: speed, speed: 6.5, weight: speed}
      - {type: input, input: 0, weight: acceleration}
      - {type: input, input: 1, weight: steering}

  - name: blue
    role: obstacle
    dynamics: constant_velocity
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [2.0, 3.5, 0.0, 5.0]

  - name: yellow
    role: human
    dynamics: double_integrator
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [12.0, 7.0, 0.0, 5.0]
    input_lower: [-3.0]
    input_upper: [2.0]
    parameters: {speed: 0.2, acceleration: 0.1}
    behaviours:
      courteous: {speed: 0.2, acceleration: 0.1}
      stubborn: {speed: 5.0, acceleration: 0.1}
    learned: [speed, acceleration]
    costs:
      - {type: speed, speed: 5.0, weight: speed}
      - {type: input, input: 0, weight: acceleration}

shared_costs:
  - {type: proximity, between: [red, yellow], kappa: 4.0, sigma_x: 2.0, sigma_y: 1.5}

# GPG solver (each GPG car solves its own game): the paper's settings.
solver:
  tolerance: 1.0e-3              # epsilon
  constraint_tolerance: 1.0e-2   # delta, both constraint groups
  initial_tolerance: 1.0
  tolerance_update_factor: 0.1
  max_iterations: 25             # outer
  max_time: 0.15                 # s, whole ALM call (realtime mode only); within the 200 ms deadline
  max_evaluations: 9000          # whole ALM call, both modes: ~0.15 s of the exact model here (~60 per ms)
  alm_penalty: {initial: 0.1, update_factor: 5.0, increase_threshold: 0.1, max: 1.0e12}
  quadratic_penalty: {initial: 10.0, update_factor: 5.0, increase_threshold: 0.1, max: 1.0e12}
  inner:
    max_iterations: 500
    max_time: 0.15
    max_evaluations: 9000
    lbfgs_memory: 20
    stop_criterion: approx_kkt

# Online learning of the human's parameters by the autonomous car (the paper's
# section IV), with the settings of the authors' code.
learning:
  observations: 1                # L
  regularization: 0.5            # xi in xi*||theta - theta_t||^2
  constraint_scale: 10           # complementarity and feasibility constraints x10
  multiplier_warm_start: negated # mu = max(0, -y): the KKT sign; as_is: max(0, y), the authors' code
  fit_bound_multipliers: false   # true: start mu_b where it explains inputs on bounds (authors: 0)
  inactive_threshold: 0.1        # multipliers of constraints inactive by more than this are pinned to 0 (authors: none)
  apply_unconverged: false       # an update that did not converge leaves the belief as it was (authors: applied)
  solver:
    tolerance: 1.0
    constraint_tolerance: 1.0e-2
    initial_tolerance: 1.0
    max_iterations: 20
    max_time: 0.1                # s (realtime mode only)
    max_evaluations: 3700        # both modes: ~0.1 s here (~37 per ms)
    alm_penalty: {initial: 1.0, update_factor: 2.0, increase_threshold: 0.1, max: 1.0e12}
    inner:
      max_iterations: 100000
      max_time: 0.1
      max_evaluations: 3700
      lbfgs_memory: 20
      stop_criterion: approx_kkt
      direction: gauss_newton_cg   # Gauss-Newton model of the KKT residual by CG, damped as Levenberg-Marquardt (authors: L-BFGS)
