sra: 1
model: Friction
description: Modelica.Mechanics.Rotational.Examples.Friction (MSL 4.0.0), drive train with clutch and brake; supports fixed
components:
  - {name: torque, type: rotational.Torque}
  - {name: inertia3, type: rotational.Inertia, params: {J: 1}, init: {phi: 0, w: 100}}
  - {name: clutch, type: rotational.Clutch, params: {fn_max: 160}}
  - {name: inertia2, type: rotational.Inertia, params: {J: 0.05}, init: {phi: 0, w: 90}}
  - {name: spring, type: rotational.SpringDamper, params: {c: 160, d: 1}}
  - {name: inertia1, type: rotational.Inertia, params: {J: 1}, init: {phi: 0, w: 90}}
  - {name: brake, type: rotational.Brake, params: {fn_max: 1600}}
  - {name: const, type: signal.Constant, params: {k: 1}}
  - {name: step, type: signal.Step, params: {start_time: 0.5, height: 1}}
  - {name: step2, type: signal.Step, params: {start_time: 0.5, height: -1, offset: 1}}
  - {name: sine, type: signal.Sine, params: {amplitude: 200, f: 15.915494309189533}}
  - {name: product, type: signal.Product}
connections:
  - [torque.flange, inertia3.flange_a]
  - [inertia3.flange_b, clutch.flange_a]
  - [clutch.flange_b, inertia2.flange_a]
  - [inertia2.flange_b, spring.flange_a]
  - [spring.flange_b, brake.flange_a]
  - [brake.flange_b, inertia1.flange_a]
  - [sine.y, product.u1]
  - [step2.y, product.u2]
  - [product.y, torque.u]
  - [const.y, clutch.f_normalized]
  - [step.y, brake.f_normalized]
outputs: [clutch.phi_rel, clutch.w_rel, inertia3.phi, inertia3.w, spring.phi_rel, spring.w_rel, brake.mode,
          brake.startBackward, brake.startForward, clutch.mode, clutch.startBackward, clutch.startForward]
experiment: {t_end: 3.0, interval: 0.001}
