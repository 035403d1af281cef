sra: 1
model: vehicle_dlc
description: "The paper's section 5 study: a compact car (BMW 320i figures) driven by a Donges driver through the ISO 3888-1 severe double lane change at 80 km/h entry, braking at 6 m/s2 from 60 m on to 8 m/s (through the second lane change). Hydraulic brake system: 100 bar master pressure at full pedal, per-wheel line and wheel cylinder, disc brakes on the wheel hubs; front-wheel drive. Requirements: displ (the body stays inside the cones), slip (front-right longitudinal slip within 0.15), general = both."
components:
  - name: car
    type: driving.CompactCar
  - name: driver
    type: driving.Driver
    params: {track: iso3888-1, width: 1.61 m, v_entry: 80 km/h, s_brake: 60 m, decel: 6 m/s2, v_end: 8 m/s}
  - {name: cones, type: driving.ConeCheck, params: {track: iso3888-1, width: 1.61 m, front: 2.0 m, rear: 2.5 m}}
  - {name: throttle, type: signal.Gain, params: {k: 750}, doc: "drive torque per front wheel at full gas [N.m]"}
  - {name: drive_fl, type: rotational.Torque}
  - {name: drive_fr, type: rotational.Torque}
  - {name: pedal, type: signal.Add, params: {k1: 1e7, k2: 1}, doc: "master-cylinder pressure [Pa]: 100 bar at full brake demand plus the residual pressure"}
  - {name: residual, type: signal.Constant, params: {k: 3e4}, doc: "residual line pressure [Pa] (0.3 bar): the pads' drag of a few N.m when the brake is released"}
  - {name: master, type: hydraulic.SignalPressureSource}
  - {name: line_fl, type: hydraulic.LaminarResistance, params: {R: 3.75e12}}
  - {name: caliper_fl, type: hydraulic.Volume, params: {V: 20 cm3, K: 1.5e9}, init: {p: 3e4}}
  - {name: cylinder_fl, type: hydraulic.Cylinder, params: {A: 1.49e-3}}
  - {name: mount_fl, type: translational.Fixed}
  - {name: clamp_fl, type: translational.ForceSensor}
  - {name: brake_fl, type: rotational.RegularisedBrake, params: {mu: 0.38, r_eff: 0.11 m, nSurfaces: 2, w_eps: 0.5 rad/s}}
  - {name: housing_fl, type: rotational.Fixed}
  - {name: line_fr, type: hydraulic.LaminarResistance, params: {R: 3.75e12}}
  - {name: caliper_fr, type: hydraulic.Volume, params: {V: 20 cm3, K: 1.5e9}, init: {p: 3e4}}
  - {name: cylinder_fr, type: hydraulic.Cylinder, params: {A: 1.49e-3}}
  - {name: mount_fr, type: translational.Fixed}
  - {name: clamp_fr, type: translational.ForceSensor}
  - {name: brake_fr, type: rotational.RegularisedBrake, params: {mu: 0.38, r_eff: 0.11 m, nSurfaces: 2, w_eps: 0.5 rad/s}}
  - {name: housing_fr, type: rotational.Fixed}
  - {name: line_rl, type: hydraulic.LaminarResistance, params: {R: 3.75e12}}
  - {name: caliper_rl, type: hydraulic.Volume, params: {V: 20 cm3, K: 1.5e9}, init: {p: 3e4}}
  - {name: cylinder_rl, type: hydraulic.Cylinder, params: {A: 7.0e-4}}
  - {name: mount_rl, type: translational.Fixed}
  - {name: clamp_rl, type: translational.ForceSensor}
  - {name: brake_rl, type: rotational.RegularisedBrake, params: {mu: 0.38, r_eff: 0.10 m, nSurfaces: 2, w_eps: 0.5 rad/s}}
  - {name: housing_rl, type: rotational.Fixed}
  - {name: line_rr, type: hydraulic.LaminarResistance, params: {R: 3.75e12}}
  - {name: caliper_rr, type: hydraulic.Volume, params: {V: 20 cm3, K: 1.5e9}, init: {p: 3e4}}
  - {name: cylinder_rr, type: hydraulic.Cylinder, params: {A: 7.0e-4}}
  - {name: mount_rr, type: translational.Fixed}
  - {name: clamp_rr, type: translational.ForceSensor}
  - {name: brake_rr, type: rotational.RegularisedBrake, params: {mu: 0.38, r_eff: 0.10 m, nSurfaces: 2, w_eps: 0.5 rad/s}}
  - {name: housing_rr, type: rotational.Fixed}
connections:
  - [car.x, driver.x, cones.x]
  - [car.y, driver.y, cones.y]
  - [car.yaw, driver.yaw, cones.yaw]
  - [car.v, driver.v]
  - [car.s, driver.s]
  - [car.curvature, driver.curvature]
  - [driver.steer, car.steer]
  - [driver.gas, throttle.u]
  - [throttle.y, drive_fl.u, drive_fr.u]
  - [driver.brake, pedal.u1]
  - [residual.y, pedal.u2]
  - [pedal.y, master.u]
  - [master.port, line_fl.port_a, line_fr.port_a, line_rl.port_a, line_rr.port_a]
  - [line_fl.port_b, caliper_fl.port, cylinder_fl.port]
  - [cylinder_fl.flange, clamp_fl.flange_a]
  - [clamp_fl.flange_b, mount_fl.flange]
  - [clamp_fl.y, brake_fl.u]
  - [car.hub_fl, brake_fl.flange_a, drive_fl.flange]
  - [brake_fl.flange_b, housing_fl.flange]
  - [line_fr.port_b, caliper_fr.port, cylinder_fr.port]
  - [cylinder_fr.flange, clamp_fr.flange_a]
  - [clamp_fr.flange_b, mount_fr.flange]
  - [clamp_fr.y, brake_fr.u]
  - [car.hub_fr, brake_fr.flange_a, drive_fr.flange]
  - [brake_fr.flange_b, housing_fr.flange]
  - [line_rl.port_b, caliper_rl.port, cylinder_rl.port]
  - [cylinder_rl.flange, clamp_rl.flange_a]
  - [clamp_rl.flange_b, mount_rl.flange]
  - [clamp_rl.y, brake_rl.u]
  - [car.hub_rl, brake_rl.flange_a]
  - [brake_rl.flange_b, housing_rl.flange]
  - [line_rr.port_b, caliper_rr.port, cylinder_rr.port]
  - [cylinder_rr.flange, clamp_rr.flange_a]
  - [clamp_rr.flange_b, mount_rr.flange]
  - [clamp_rr.y, brake_rr.u]
  - [car.hub_rr, brake_rr.flange_a]
  - [brake_rr.flange_b, housing_rr.flange]
outputs: [car.x, car.y, car.yaw, car.v, car.a_y, car.kappa_fr, car.delta, cones.margin, driver.steer, driver.gas, driver.brake, caliper_fl.p, caliper_fr.p, caliper_rl.p, caliper_rr.p, brake_fl.tau, brake_fr.tau, brake_rl.tau, brake_rr.tau]
experiment: {t_end: 10, interval: 0.01, solver: auto, rtol: 1e-4, atol: 1e-6}
requirements:
  - name: displ
    doc: "Every corner of the body stays inside the cone corridor of the ISO 3888-1 track."
    assert:
      - 'min(cones.margin) > 0'
    validity: 'max(car.x) > 125'
  - name: slip
    doc: "The longitudinal slip of the front-right wheel stays within 15 % (no locking, no spinning)."
    assert:
      - 'max(abs(car.kappa_fr)) < 0.15'
  - name: general
    doc: "All requirements: displ and slip."
    of: [displ, slip]
    combine: all
