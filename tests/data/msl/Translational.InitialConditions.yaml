sra: 1
model: InitialConditions
description: Modelica.Mechanics.Translational.Examples.InitialConditions (MSL 4.0.0)
components:
  - {name: fixed2, type: translational.Fixed, params: {s0: 1}}
  - {name: s2, type: translational.Spring, params: {s_rel0: 2, c: 1000}}
  - {name: m3, type: translational.Mass, params: {m: 1, L: 3}, init: {s: 4.5, v: 0}}
  - {name: sd2, type: translational.SpringDamper, params: {s_rel0: 4, c: 111, d: 1}}
  - {name: m4, type: translational.Mass, params: {m: 1, L: 5}, init: {s: 12.5, v: 0}}
  - {name: fixed1, type: translational.Fixed, params: {s0: -1}}
  - {name: s1, type: translational.Spring, params: {s_rel0: 1, c: 1000}, init: {s_rel: 0.5}}
  - {name: m1, type: translational.Mass, params: {m: 1, L: 1}, init: {v: 0}}
  - {name: sd1, type: translational.SpringDamper, params: {s_rel0: 1, c: 111, d: 1}, init: {s_rel: 1, v_rel: 0}}
  - {name: m2, type: translational.Mass, params: {m: 1, L: 2}}
connections:
  - [s2.flange_a, fixed2.flange]
  - [s1.flange_a, fixed1.flange]
  - [m1.flange_a, s1.flange_b]
  - [sd1.flange_a, m1.flange_b]
  - [m2.flange_a, sd1.flange_b]
  - [m4.flange_a, sd2.flange_b]
  - [sd2.flange_a, m3.flange_b]
  - [m3.flange_a, s2.flange_b]
outputs: [m1.s, m1.v, m3.s, m3.v, sd1.s_rel, sd1.v_rel, sd2.s_rel, sd2.v_rel]
experiment: {t_end: 5.0, interval: 0.001}
