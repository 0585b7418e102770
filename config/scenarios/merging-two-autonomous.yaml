# The merging scene with two autonomous cars: red merges from the left lane into
# the right one, in front of yellow, an autonomous car too, which follows blue
# with a headway; green, a human, follows yellow. Red and yellow share their own
# parameters vehicle-to-vehicle (the paper's Assumption 2: they know each other's
# costs); each learns green's. While a car's shared parameters are missing or
# expired, the other treats it like a human driver: it believes the values named
# by its `unshared_belief` (the behaviours `assertive` below) and
# learns the parameters in the car's `learned` list.
scenario: merging-two-autonomous
sampling_time: 0.2     # Ts [s]; RK4 with the input held
horizon: 15            # N
steps: 55              # closed-loop steps simulated

road:
  lower_edge: -1.5
  upper_edge: 4.5
  lane_centres: [0.0, 3.0]

collision:
  model: separating_hyperplane   # the exact model (the paper's: product_form)
  margin: 0.3          # m, kept between every pair at all times
  # The side guide is on (the default), as in every exact-model scene. Red merges
  # in all 8 runs (steps 37-47), yellow in all 8, every pair at least 0.44 m
  # apart, every plan applied. Before the braking tail followed the plan's path
  # (planning::PathStop) the guide was off here: red's merging plans failed their
  # braking tail against white from step 29 (steering back to the lane heading
  # from the middle of the lane change), red braked to a stop half way between the
  # lanes and in the stubborn-human fixed run yellow drove 0.90 m into it; without
  # the guide red stopped behind white in every run.
  # (gpgstack-experiment -s config/scenarios/merging-two-autonomous.yaml -q)
  pairs:               # order as in the authors' code
    - [red, yellow]
    - [yellow, blue]
    - [yellow, white]
    - [red, blue]
    - [red, white]
    - [red, green]
    - [green, yellow]

vehicles:
  - name: red
    role: autonomous
    goal: {type: lane, lane_y: 0.0}            # merged: in the lower lane, heading settled
    dynamics: kinematic_bicycle
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [3.0, 3.0, 0.0, 5.0]       # px, py, psi, v
    input_lower: [-2.0, -0.5]                 # a [m/s^2], delta [rad]
    input_upper: [2.0, 0.5]
    road_boundary: true
    parameters: {lane: 0.05, acceleration: 0.1, steering: 0.5}
    behaviours:                               # what yellow believes without sharing
      assertive: {lane: 1.0, acceleration: 0.1, steering: 0.5}  # pushes in at once
    learned: [lane]                           # learned by yellow while unshared
    costs:
      - {type: lane, lane_y: 0.0, weight: lane}
      - {type: input, input: 0, weight: acceleration}
      - {type: input, input: 1, weight: steering}
      - {type: proximity, other: blue, kappa: 4.0, sigma_x: 2.0, sigma_y: 1.5}

  - name: yellow
    role: autonomous
    goal: {type: pass, vehicle: white}     # past the stationary car, in a lane
    dynamics: kinematic_bicycle
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [0.0, 0.0, 0.0, 5.0]
    input_lower: [-2.0, -0.5]
    input_upper: [2.0, 0.5]
    road_boundary: true
    parameters: {headway: 0.02, lane: 0.05, acceleration: 0.1, steering: 0.5}
    behaviours:                               # what red believes without sharing
      assertive: {headway: 10.0, lane: 0.05, acceleration: 0.1, steering: 0.5}  # keeps the gap shut
    learned: [headway]                        # learned by red while unshared
    costs:
      - {type: headway, leader: blue, desired_gap: 3.0, weight: headway}
      - {type: lane, lane_y: 0.0, weight: lane}
      - {type: input, input: 0, weight: acceleration}
      - {type: input, input: 1, weight: steering}

  - name: green
    role: human
    dynamics: double_integrator
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    friction: 0.0
    initial_state: [-7.0, 0.0, 0.0, 5.0]
    input_lower: [-2.0]
    input_upper: [2.0]
    road_boundary: false
    parameters: {headway: 0.02, acceleration: 0.1}
    behaviours:
      courteous: {headway: 0.02, acceleration: 0.1}
      stubborn: {headway: 10.0, acceleration: 0.1}
    learned: [headway, acceleration]
    costs:
      - {type: headway, leader: yellow, desired_gap: 3.0, weight: headway}
      - {type: input, input: 0, weight: acceleration}

  - name: blue
    role: obstacle
    dynamics: constant_velocity
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [7.0, 0.0, 0.0, 5.0]

  - name: white
    role: obstacle
    dynamics: stationary
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [45.0, 3.0, 0.0, 0.0]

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
