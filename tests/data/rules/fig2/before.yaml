sra: 1
model: circuit_fig2
description: The circuit of the paper's Figure 2 in nominal form
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 12}}
  - {name: R1, type: electrical.Resistor, params: {R: "100 Ohm"}}
  - {name: R2, type: electrical.Resistor, params: {R: "220 Ohm"}}
  - {name: L1, type: electrical.Inductor, params: {L: "10 mH"}}
  - {name: C1, type: electrical.Capacitor, params: {C: "47 uF"}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p, L1.p]          # junction 1: the source feeds both branches
  - [R1.n, R2.p]                # between the two resistors
  - [L1.n, C1.p]                # between the inductor and the capacitor
  - [R2.n, C1.n, V1.n, G.p]     # junction 2: the common return
outputs: [C1.v, R2.i]
experiment: {t_end: 0.1}
