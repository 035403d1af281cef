# Hand-written: what the augmentation of before.yaml with select.yaml must give (Figure 2).
sra: 1
model: circuit_fig2
description: The circuit of the paper's Figure 2 in nominal form
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 12}}
  - {name: R1, type: faults.electrical.Resistor, params: {R: "100 Ohm"}}
  - {name: R2, type: electrical.Resistor, params: {R: "220 Ohm"}}
  - {name: L1, type: electrical.Inductor, params: {L: "10 mH"}}
  - {name: C1, type: electrical.Capacitor, params: {C: "47 uF"}}
  - {name: G, type: electrical.Ground}
  - {name: shortToGround1, type: faults.electrical.ShortToGround}
  - {name: looseContact1, type: faults.electrical.LooseContact}
  - {name: short1, type: faults.electrical.Short}
connections:
  - [V1.p, R1.p, L1.p]
  - [R1.n, looseContact1.p, short1.p]
  - [L1.n, C1.p, shortToGround1.p, short1.n]
  - [R2.n, C1.n, V1.n, G.p]
  - [looseContact1.n, R2.p]
outputs: [C1.v, R2.i]
experiment: {t_end: 0.1}
faults:
  - {name: R1.R, class: component, kind: parametric, domain: electrical, target: R1, element: R1, parameter: R, function: multiplicative}
  - {name: shortToGround1, class: connector, kind: short_to_ground, domain: electrical, target: L1.n, element: shortToGround1}
  - {name: looseContact1, class: connector, kind: loose_contact, domain: electrical, target: R2.p, element: looseContact1}
  - {name: short1, class: bridge, kind: short, domain: electrical, target: R1.n~L1.n, element: short1}
