sra: 1
model: rc
description: RC low-pass with one requirement (the hostile-input corpus' nominal model)
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10, t_start: 0.1}}
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: C1, type: electrical.Capacitor, params: {C: 100 uF}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, C1.p]
  - [C1.n, V1.n, G.p]
outputs: [C1.v, R1.i]
requirements:
  - name: charged
    assert: ['at(C1.v, 0.9) > 9']
experiment: {t_end: 1.0}
