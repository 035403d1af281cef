sra: 1
model: divided_supply
description: a 12 V supply feeding two dividers included from one file
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 12}}
  - {name: G, type: electrical.Ground}
subsystems:
  - {name: f1, file: divider.yaml, params: {low.R.R: 1 kOhm}, expose: {inp: R1.p, mid: R1.n}}
  - {name: f2, file: divider.yaml, expose: {inp: R1.p}}
connections:
  - [V1.p, f1.inp, f2.inp]
  - [V1.n, G.p]
outputs: [f1.R1.v, f2.low.R.v]
experiment: {t_end: 0.01}
requirements:
  - {name: mid_above_5V, assert: ['final(f1.low.R.v) > 5']}
