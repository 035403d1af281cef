sra: 1
model: vehicle_commonroad_dlc
description: "Reference case against CommonRoad's multi-body model (benchmarks/commonroad_reference.py, docs/driving.md): CommonRoad vehicle 2 (BMW 320i) on its MF 5.2 tyre through the ISO 3888-1 double lane change whose lane centres are joined by half-cosine ramps over x 10-50 m and 65-100 m; pure pursuit from the rear axle with L_d = max(3 m, 0.3 s*v), steering-rate limit 0.4 rad/s and a 0.05 s actuator lag (road-wheel angles: steering ratio 1); the entry speed held by a P controller (1/s) whose acceleration command becomes wheel torques as in CommonRoad (m*R*a, drive on the rear wheels, 66 % of braking on the front); no air drag or rolling resistance. Overrides that matter: driver.v_entry (it also starts the car at that speed with its wheels rolling, v/0.344 m, unless car.vx.start or car.w_<wheel>.start are set), car.LMUX and car.LMUY (peak friction of all four tyres, slope unchanged). Requirement displ: all four body corners inside every gate."
components:
  - name: car
    type: driving.CompactCar
    params: {m: 1093.3, Iz: 1791.6, a: 1.156, b: 1.4227, track_f: 1.38684, track_r: 1.36398, h_cg: 0.57487, J_wheel: 1.7, R_wheel: 0.344, width: 1.61, length: 4.508, Cw: 0, f_roll: 0, i_steer: 1, tyre: commonroad_vehicle2}
  - name: driver
    type: driving.PurePursuitDriver
    params: {track: iso3888-1, width: 1.61 m, blend: 5 m, ramp: cosine, aim: rear_axle, lookahead: max, L_min: 3 m, T_preview: 0.3 s, l_rear: 1.4227 m, wheelbase: 2.5787 m, K_us: 0, i_steer: 1, rate_max: 0.4 rad/s, T_steer: 0.05 s, K_v: 1, a_gas: 100, a_brake: 100, v_entry: 60 km/h}
    doc: "a_gas = a_brake = 100 m/s2 at full pedal: the pedals carry the acceleration command a_cmd/100 unclipped"
  - {name: cones, type: driving.ConeCheck, params: {track: iso3888-1, width: 1.61 m, front: 2.12065 m, rear: 2.38735 m}, doc: "the 4.508 m body centred on the wheelbase"}
  - {name: drive_rear, type: signal.Add, params: {k1: 18804.76, k2: -6393.62}, doc: "rear hub torque [N.m] per wheel: 0.5*m*R*100*gas - 0.5*0.34*m*R*100*brake"}
  - {name: brake_front, type: signal.Gain, params: {k: -12411.14}, doc: "front hub torque [N.m] per wheel: -0.5*0.66*m*R*100*brake"}
  - {name: torque_fl, type: rotational.Torque}
  - {name: torque_fr, type: rotational.Torque}
  - {name: torque_rl, type: rotational.Torque}
  - {name: torque_rr, type: rotational.Torque}
connections:
  - [car.x, driver.x, cones.x]
  - [car.y, driver.y, cones.y]
  - [car.yaw, driver.yaw, cones.yaw]
  - [car.v, driver.v]
  - [car.s, driver.s]
  - [car.curvature, driver.curvature]
  - [driver.steer, car.steer]
  - [driver.gas, drive_rear.u1]
  - [driver.brake, drive_rear.u2, brake_front.u]
  - [drive_rear.y, torque_rl.u, torque_rr.u]
  - [brake_front.y, torque_fl.u, torque_fr.u]
  - [torque_fl.flange, car.hub_fl]
  - [torque_fr.flange, car.hub_fr]
  - [torque_rl.flange, car.hub_rl]
  - [torque_rr.flange, car.hub_rr]
outputs: [car.x, car.y, car.yaw, car.v, car.a_y, car.roll, car.delta, cones.margin, driver.steer, driver.gas, driver.brake]
experiment: {t_end: 8.5, interval: 0.01, solver: auto, rtol: 1e-5, atol: 1e-7}
requirements:
  - name: displ
    doc: "Every corner of the body stays inside the cone corridor of the ISO 3888-1 track."
    assert:
      - 'min(cones.margin) > 0'
    validity: 'max(car.x) > 125'
