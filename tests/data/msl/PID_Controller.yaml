sra: 1
model: PID_Controller
description: "Modelica.Blocks.Examples.PID_Controller (MSL 4.0.0, BSD-3, see LICENSE): a LimPID in PI mode (k = 100, Ti = 0.1 s, Ni = 0.1, limits +-12 N.m, initType SteadyState) drives a speed reference from KinematicPTP (pi/2 rad, 1 rad/s, 1 rad/s2, from 0.5 s) through an integrator into a two-inertia drive train with a 10 N.m load. MSL's initial equations (inertia1.phi = 0 and a = 0 fixed, the PI and der(spring.w_rel) steady) are init: steady with the given inits kept."
components:
  - {name: PI, type: signal.LimPID, params: {controllerType: PI, k: 100, Ti: 0.1, Td: 0.1, yMax: 12, yMin: -12, Ni: 0.1, initType: SteadyState}}
  - {name: inertia1, type: rotational.Inertia, params: {J: 1}, init: {phi: 0, a: 0}}
  - {name: torque, type: rotational.Torque}
  - {name: spring, type: rotational.SpringDamper, params: {c: 1e4, d: 100}}
  - {name: inertia2, type: rotational.Inertia, params: {J: 2}}
  - {name: kinematicPTP, type: signal.KinematicPTP, params: {startTime: 0.5, deltaq: 1.570796326794897, qd_max: 1, qdd_max: 1}}
  - {name: integrator, type: signal.Integrator, init: {x: 0}}
  - {name: speedSensor, type: rotational.SpeedSensor}
  - {name: loadTorque, type: rotational.ConstantTorque, params: {tau: 10}}
connections:
  - [spring.flange_b, inertia2.flange_a]
  - [inertia1.flange_b, spring.flange_a, speedSensor.flange]
  - [torque.flange, inertia1.flange_a]
  - [kinematicPTP.y, integrator.u]
  - [loadTorque.flange, inertia2.flange_b]
  - [PI.y, torque.u]
  - [speedSensor.y, PI.u_m]
  - [integrator.y, PI.u_s]
outputs: [PI.I.y, inertia1.phi, inertia1.w, integrator.y, spring.phi_rel, spring.w_rel]
experiment: {t_end: 4, init: steady}
