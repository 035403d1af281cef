sra: 1
model: Damper
description: Modelica.Mechanics.Translational.Examples.Damper (MSL 4.0.0)
components:
  - {name: mass1, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 3, v: 10}}
  - {name: damper1, type: translational.Damper, params: {d: 25}}
  - {name: fixed1, type: translational.Fixed, params: {s0: 4.5}}
  - {name: mass2, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 3, v: 10}}
  - {name: damper2, type: translational.Damper, params: {d: 25}}
  - {name: fixed2, type: translational.Fixed, params: {s0: 4.5}}
  - {name: mass3, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 3, v: 10}}
  - {name: fixed3, type: translational.Fixed, params: {s0: 4.5}}
  - {name: spring2, type: translational.Spring, params: {s_rel0: 1, c: 1}}
  - {name: springDamper3, type: translational.SpringDamper, params: {s_rel0: 1, d: 25, c: 1}}
connections:
  - [mass1.flange_b, damper1.flange_a]
  - [damper1.flange_b, fixed1.flange]
  - [mass2.flange_b, damper2.flange_a, spring2.flange_a]
  - [damper2.flange_b, spring2.flange_b, fixed2.flange]
  - [mass3.flange_b, springDamper3.flange_a]
  - [springDamper3.flange_b, fixed3.flange]
outputs: [damper1.s_rel, damper1.v_rel, damper2.s_rel, damper2.v_rel, springDamper3.s_rel, springDamper3.v_rel]
experiment: {t_end: 1.0, interval: 0.001}
