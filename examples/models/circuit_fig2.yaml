sra: 1
model: circuit_fig2
description: "Figure 2 of the paper in nominal form: a 12 V source feeding two resistors in series, an inductor and a capacitor. Nodes n_R (R1-R2), n_RL (R2-L1) and n_LC (L1-C1) are the junctions of consuming components where connector and bridge faults go (the paper's faults: examples/selections/circuit_fig2.yaml)."
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 12 V}}
  - {name: R1, type: electrical.Resistor, params: {R: 100 Ohm}}
  - {name: R2, type: electrical.Resistor, params: {R: 220 Ohm}}
  - {name: L1, type: electrical.Inductor, params: {L: 0.5 H}, init: {i: 0}}
  - {name: C1, type: electrical.Capacitor, params: {C: 1 mF}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, R2.p]
  - [R2.n, L1.p]
  - [L1.n, C1.p]
  - [C1.n, V1.n, G.p]
outputs: [C1.v, L1.i, R1.v]
experiment: {t_end: 2.0}
