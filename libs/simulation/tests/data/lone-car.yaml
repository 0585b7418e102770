# A scene without humans and without learning, for the experiment tool's tests:
# red (autonomous) passes a stopped car in its lane. The tool has one run choice
# ("-", the file's parameters) and fixed runs only.
scenario: lone-car
sampling_time: 0.2
horizon: 15
steps: 20

road:
  lower_edge: -1.75
  upper_edge: 5.25
  lane_centres: [0.0, 3.5]

collision:
  model: separating_hyperplane
  margin: 0.3
  pairs:
    - [red, stopped]

vehicles:
  - name: red
    role: autonomous
    dynamics: kinematic_bicycle
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [0.0, 0.0, 0.0, 5.0]
    input_lower: [-3.0, -0.5]
    input_upper: [2.0, 0.5]
    road_boundary: true
    parameters: {lane: 0.05, speed: 0.5, acceleration: 0.1, steering: 0.5}
    costs:
      - {type: lane, lane_y: 0.0, weight: lane}
      - {type: speed, speed: 5.0, weight: speed}
      - {type: input, input: 0, weight: acceleration}
      - {type: input, input: 1, weight: steering}

  - name: stopped
    role: obstacle
    dynamics: stationary
    shape: {lr: 2.0, lf: 2.0, width: 2.0}
    initial_state: [20.0, 0.0, 0.0, 0.0]

solver:
  tolerance: 1.0e-3
  constraint_tolerance: 1.0e-2
  max_evaluations: 9000
  quadratic_penalty: {initial: 10.0, update_factor: 5.0}
