sra: 1
model: SignConvention
description: Modelica.Mechanics.Translational.Examples.SignConvention (MSL 4.0.0)
components:
  - {name: mass1, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 0, v: 0}}
  - {name: force1, type: translational.Force}
  - {name: constant1, type: signal.Constant, params: {k: 1}}
  - {name: mass2, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 0, v: 0}}
  - {name: force2, type: translational.Force}
  - {name: constant2, type: signal.Constant, params: {k: 1}}
  - {name: mass3, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 0, v: 0}}
  - {name: force3, type: translational.Force}
  - {name: constant3, type: signal.Constant, params: {k: 1}}
connections:
  - [constant1.y, force1.u]
  - [constant2.y, force2.u]
  - [constant3.y, force3.u]
  - [force1.flange, mass1.flange_a]
  - [force2.flange, mass2.flange_b]
  - [mass3.flange_b, force3.flange]
outputs: [mass1.s, mass1.v, mass2.s, mass2.v, mass3.s, mass3.v]
experiment: {t_end: 1.0, interval: 0.001}
