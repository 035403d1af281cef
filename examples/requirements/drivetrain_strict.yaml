# A stricter stop than the model's own requirement (7 s): judge the same drivetrain, or an
# augmented copy of it, against a second specification without editing the model file.
requirements:
  - name: stop_within_5s
    doc: "The vehicle stops from 100 km/h within 5 s of the brake pedal being pressed."
    assert:
      - 'at(vehicle.v, cross(pedal.y, 0.5 * max(pedal.y)) + 5) < q(1, "km/h")'
    validity: 'max(pedal.y) > 0'
