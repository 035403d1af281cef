sra: 1
model: First
description: Modelica.Mechanics.Rotational.Examples.First (MSL 4.0.0), simple drive train; supports fixed
components:
  - {name: fixed, type: rotational.Fixed}
  - {name: torque, type: rotational.Torque}
  - {name: inertia1, type: rotational.Inertia, params: {J: 0.1}}
  - {name: idealGear, type: rotational.IdealGear, params: {ratio: 10}}
  - {name: inertia2, type: rotational.Inertia, params: {J: 2}, init: {phi: 0, w: 0}}
  - {name: spring, type: rotational.Spring, params: {c: 1.0e4}, init: {phi_rel: 0}}
  - {name: inertia3, type: rotational.Inertia, params: {J: 2}, init: {w: 0}}
  - {name: damper, type: rotational.Damper, params: {d: 10}}
  - {name: sine, type: signal.Sine, params: {amplitude: 10, f: 5}}
connections:
  - [torque.flange, inertia1.flange_a]
  - [inertia1.flange_b, idealGear.flange_a]
  - [idealGear.flange_b, inertia2.flange_a]
  - [inertia2.flange_b, spring.flange_a, damper.flange_a]
  - [spring.flange_b, inertia3.flange_a]
  - [damper.flange_b, fixed.flange]
  - [sine.y, torque.u]
outputs: [damper.phi_rel, damper.w_rel, inertia3.phi, inertia3.w]
experiment: {t_end: 1.0, interval: 0.001}
