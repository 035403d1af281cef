# Candidate selection of the vehicle double-lane-change study (the paper's Figure 14):
#   sra augment examples/models/vehicle_dlc.yaml --select examples/selections/vehicle_dlc.yaml -o aug.yaml
# - brake pad friction drop (up to 50 % at intensity 1) on the front-left and rear-right brakes;
# - actuation force drop from a leaking brake line at the front-left wheel cylinder;
# - a jammed brake (sticking torque against the housing) on the front-right wheel hub;
# - tyre-road friction change of the vehicle (parametric fault on car.mu; also car.m, the payload);
# - accuracy loss (gain error) of the steering signal between driver and car.
sra-selection: 1
classes: [component, connector, signal]
kinds: [pad_friction_loss, parametric, leakage, sticking, gain_error]
components: [brake_fl, brake_rr, car]
connectors:
  one-pin: [caliper_fl.port, car.hub_fr]
signals: [driver.steer]
