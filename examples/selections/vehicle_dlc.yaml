# Candidate selection of the vehicle double-lane-change study (the paper's Figure 14):
#   sra augment examples/models/vehicle_dlc.yaml --select examples/selections/vehicle_dlc.yaml -o aug.yaml
# - brake pad friction drop (up to 50 % at intensity 1) on the front-left and rear-right brakes;
# - actuation force drop from a leaking brake line at the front-left wheel cylinder;
# - a jammed brake (sticking torque against the housing) on the front-right wheel hub;
# - parametric faults of the vehicle: tyre-road friction car.mu, the mass car.m and the load mass,
#   the corner springs and dampers, the anti-roll bars, and each tyre's pressure loss and tread wear
#   (car.tyre_fl.pressure_loss, car.tyre_fl.tread_wear, ...);
# - accuracy loss (gain error) of the steering signal between driver and car.
sra-selection: 1
classes: [component, connector, signal]
kinds: [pad_friction_loss, parametric, leakage, sticking, gain_error]
components: [brake_fl, brake_rr, car]
connectors:
  one-pin: [caliper_fl.port, car.hub_fr]
signals: [driver.steer]
