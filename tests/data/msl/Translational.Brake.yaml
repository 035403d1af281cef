sra: 1
model: Brake
description: Modelica.Mechanics.Translational.Examples.Brake (MSL 4.0.0); brake1's support is fixed, as brake's
components:
  - {name: brake, type: translational.Brake, params: {fn_max: 1}}
  - {name: mass1, type: translational.Mass, params: {m: 1}, init: {s: 0, v: 1}}
  - {name: step, type: signal.Step, params: {start_time: 0.1, height: 2}}
  - {name: brake1, type: translational.Brake, params: {fn_max: 1}}
  - {name: mass2, type: translational.Mass, params: {m: 1}, init: {s: 0, v: 1}}
connections:
  - [mass1.flange_b, brake.flange_a]
  - [step.y, brake.f_normalized, brake1.f_normalized]
  - [mass2.flange_b, brake1.flange_a]
outputs: [mass1.s, mass1.v, mass2.s, mass2.v, brake.mode, brake.startBackward, brake.startForward, brake1.mode,
          brake1.startBackward, brake1.startForward]
experiment: {t_end: 2.0, interval: 0.001}
