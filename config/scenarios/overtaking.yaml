# Overtaking a slow car: red (autonomous, kinematic bicycle) wants 6 m/s in the
# right lane behind a car doing 2 m/s; yellow (human, double integrator) comes up
# the left lane from behind at 7 m/s. Exact collision model with a 0.3 m margin.
scenario: overtaking
sampling_time: 0.2
horizon: 15
steps: 60

road:
  lower_edge: -1.75
  upper_edge: 5.25
  lane_centres: [0.0, 3.5]

collision:
  model: separating_hyperplane
  margin: 0.3            # m, kept between every pair at all times
  # The side guide is off in this scene: red overtakes in 8 of 8 runs without it
  # (538-603 evaluations per solve on average) and in 6 of 8 with it (the
  # courteous-human, stubborn-belief runs stop behind the slow car, at the
  # evaluation limit in 44-60 of 60 steps). (gpgstack-experiment -s
  # config/scenarios/overtaking.yaml -q)
  guide: {enabled: false}
  pairs:
    - [red, slow]
    - [red, yellow]
    - [yellow, slow]

vehicles:
  - name: red
    role: autonomous
    goal: {type: pass, vehicle: slow}      # wholly ahead of the slow car, back in a lane
    dynamics: kinematic_bicycle
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [0.0, 0.0, 0.0, 4.0]
    input_lower: [-3.0, -0.5]
    input_upper: [2.0, 0.5]
    road_boundary: true
    parameters: {lane: 0.05, speed: 0.5, acceleration: 0.1, steering: 0.5}
    costs:
      - {type: lane, lane_y: 0.0, weight: lane}
      - {type: speed, speed: 6.0, weight: speed}
      - {type: input, input: 0, weight: acceleration}
      - {type: input, input: 1, weight: steering}

  - name: slow
    role: obstacle
    dynamics: constant_velocity
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [10.0, 0.0, 0.0, 2.0]

  - name: yellow
    role: human
    dynamics: double_integrator
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [-14.0, 3.5, 0.0, 7.0]
    input_lower: [-3.0]
    input_upper: [2.0]
    parameters: {speed: 0.2, acceleration: 0.1}
    behaviours:
      courteous: {speed: 0.2, acceleration: 0.1}   # lets red in
      stubborn: {speed: 5.0, acceleration: 0.1}    # holds 7 m/s
    learned: [speed, acceleration]
    costs:
      - {type: speed, speed: 7.0, weight: speed}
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
