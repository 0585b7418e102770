# The physical bounds a vehicle parameter shared by another autonomous car must
# lie in (gpgstack::sharing::ParameterBounds). A value outside them is refused,
# counted and logged, and the car's last good value stays in use. Every key is
# optional; these are the built-in defaults.
cost_weight: [0.0, 1000.0]        # every cost weight (the scenes' are 0.02 ... 10)
collision_epsilon: [1.0e-9, 1.0]  # m: epsilon of the product form, or the exact model's margin
road_margin: [0.0, 5.0]           # m
acceleration: [-15.0, 15.0]       # m/s^2, both input bounds
steering: [-1.2, 1.2]             # rad, both input bounds
length: [0.5, 30.0]               # m
width: [0.3, 5.0]                 # m
max_validity_ms: 60000            # the longest validity a sender may claim
max_future_stamp_ms: 5000         # stamps further ahead than this are refused
