sra: 1
model: Accelerate
description: Modelica.Mechanics.Translational.Examples.Accelerate (MSL 4.0.0)
components:
  - {name: accelerate, type: translational.Accelerate, init: {s: 0, v: 0}}
  - {name: mass, type: translational.Mass, params: {m: 1, L: 1}}
  - {name: constantAcc, type: signal.Constant, params: {k: 1}}
connections:
  - [accelerate.flange, mass.flange_a]
  - [constantAcc.y, accelerate.a_ref]
outputs: [accelerate.s, accelerate.v]
experiment: {t_end: 1.0, interval: 0.001}
