sra: 1
model: ElastoGap
description: Modelica.Mechanics.Translational.Examples.ElastoGap (MSL 4.0.0)
components:
  - {name: fixed, type: translational.Fixed}
  - {name: rod1, type: translational.Rod, params: {L: 2}}
  - {name: rod2, type: translational.Rod, params: {L: 2}}
  - {name: springDamper1, type: translational.SpringDamper, params: {c: 10, s_rel0: 1, d: 1.5}}
  - {name: springDamper2, type: translational.SpringDamper, params: {c: 10, s_rel0: 1, d: 1.5}}
  - {name: mass1, type: translational.Mass, params: {m: 1, L: 0}, init: {s: 2, v: 0}}
  - {name: elastoGap1, type: translational.ElastoGap, params: {c: 10, s_rel0: 1.5, d: 1.5}}
  - {name: elastoGap2, type: translational.ElastoGap, params: {c: 10, s_rel0: 1.5, d: 1.5}}
  - {name: mass2, type: translational.Mass, params: {m: 1, L: 0}, init: {s: 2, v: 0}}
connections:
  - [rod1.flange_b, fixed.flange, rod2.flange_a]
  - [springDamper1.flange_a, rod1.flange_a, elastoGap1.flange_a]
  - [springDamper2.flange_b, rod2.flange_b, elastoGap2.flange_b]
  - [springDamper1.flange_b, mass1.flange_a]
  - [mass1.flange_b, springDamper2.flange_a]
  - [elastoGap1.flange_b, mass2.flange_a]
  - [mass2.flange_b, elastoGap2.flange_a]
outputs: [elastoGap1.v_rel, elastoGap2.s_rel, springDamper1.v_rel, springDamper2.s_rel]
experiment: {t_end: 5.0, interval: 0.01}
