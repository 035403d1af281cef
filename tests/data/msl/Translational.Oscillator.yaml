sra: 1
model: Oscillator
description: Modelica.Mechanics.Translational.Examples.Oscillator (MSL 4.0.0)
components:
  - {name: mass1, type: translational.Mass, params: {m: 1, L: 1}, init: {s: -0.5, v: 0}}
  - {name: spring1, type: translational.Spring, params: {s_rel0: 1, c: 10000}}
  - {name: fixed1, type: translational.Fixed, params: {s0: 1}}
  - {name: force1, type: translational.Force}
  - {name: sine1, type: signal.Sine, params: {f: 15.9155}}
  - {name: mass2, type: translational.Mass, params: {m: 1, L: 1}, init: {s: -0.5, v: 0}}
  - {name: spring2, type: translational.Spring, params: {s_rel0: 1, c: 10000}}
  - {name: fixed2, type: translational.Fixed, params: {s0: 1}}
  - {name: force2, type: translational.Force}
  - {name: sine2, type: signal.Sine, params: {f: 15.9155}}
  - {name: damper1, type: translational.Damper, params: {d: 10}}
connections:
  - [mass1.flange_b, spring1.flange_a]
  - [spring1.flange_b, fixed1.flange]
  - [mass2.flange_b, spring2.flange_a, damper1.flange_a]
  - [damper1.flange_b, spring2.flange_b, fixed2.flange]
  - [sine1.y, force1.u]
  - [sine2.y, force2.u]
  - [force2.flange, mass2.flange_a]
  - [force1.flange, mass1.flange_a]
outputs: [damper1.s_rel, damper1.v_rel, mass1.s, mass1.v]
experiment: {t_end: 1.0, interval: 0.001}
