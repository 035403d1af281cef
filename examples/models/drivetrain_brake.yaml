sra: 1
model: drivetrain_brake
description: "A 1200 kg vehicle at 100 km/h rolls on a wheel (radius 0.3 m, J = 1 kg.m2); at t = 1 s a disc brake is pressed with 28 kN: brake torque 0.4*0.1 m*2*28 kN = 2240 N.m, deceleration 2240/0.3/(1200 + 1/0.3^2) = 6.16 m/s2, standstill about 4.5 s after the brake step. The hub starts rolling with the vehicle: w = (100 km/h)/(0.3 m) = 92.59 rad/s."
components:
  - {name: vehicle, type: translational.Mass, params: {m: 1200 kg}, init: {s: 0, v: 100 km/h}}
  - {name: wheel, type: rotational.IdealRollingWheel, params: {radius: 0.3 m}}
  - {name: hub, type: rotational.Inertia, params: {J: 1 kg.m2}, init: {w: 92.5925925925926}}
  - {name: brake, type: rotational.RegularisedBrake, params: {mu: 0.4, r_eff: 0.1 m, nSurfaces: 2}}
  - {name: housing, type: rotational.Fixed}
  - {name: pedal, type: signal.Step, params: {height: 28000, start_time: 1 s}}
connections:
  - [vehicle.flange_a, wheel.flange_b]
  - [wheel.flange_a, hub.flange_a]
  - [hub.flange_b, brake.flange_a]
  - [brake.flange_b, housing.flange]
  - [pedal.y, brake.u]
outputs: [vehicle.v, brake.tau, pedal.y]
experiment: {t_end: 8.0}
requirements:
  - name: stop_within_7s
    doc: "The vehicle shall brake from 100 km/h to a stop within 7 s (the paper's section 4.2): its speed 7 s after the brake pedal is pressed is below 1 km/h."
    assert:
      - 'at(vehicle.v, cross(pedal.y, 0.5 * max(pedal.y)) + 7) < q(1, "km/h")'
    validity: 'max(pedal.y) > 0'
