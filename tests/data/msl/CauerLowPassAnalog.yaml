sra: 1
model: CauerLowPassAnalog
description: "Modelica.Electrical.Analog.Examples.CauerLowPassAnalog (MSL 4.0.0, BSD-3, see LICENSE): fifth-order Cauer low-pass filter, step at 1 s. c2 = 1/(1.704992^2*l1), c4 = 1/(1.179945^2*l2)."
components:
  - {name: G, type: electrical.Ground}
  - {name: C1, type: electrical.Capacitor, params: {C: 1.072}, init: {v: 0}}
  - {name: C2, type: electrical.Capacitor, params: {C: 0.2638017774665776}}
  - {name: C3, type: electrical.Capacitor, params: {C: 1.682}, init: {v: 0}}
  - {name: C4, type: electrical.Capacitor, params: {C: 0.8365378334947966}}
  - {name: C5, type: electrical.Capacitor, params: {C: 0.7262}, init: {v: 0}}
  - {name: L1, type: electrical.Inductor, params: {L: 1.304}, init: {i: 0}}
  - {name: L2, type: electrical.Inductor, params: {L: 0.8586}, init: {i: 0}}
  - {name: R1, type: electrical.Resistor, params: {R: 1}}
  - {name: R2, type: electrical.Resistor, params: {R: 1}}
  - {name: V, type: electrical.StepVoltage, params: {V: 1, offset: 0, t_start: 1}}
connections:
  - [R1.n, C1.p, L1.p, C2.p]
  - [L1.n, C2.n, C3.p, C4.p, L2.p]
  - [L2.n, C4.n, C5.p, R2.p]
  - [C1.n, G.p, C3.n, C5.n, R2.n, V.n]
  - [R1.p, V.p]
outputs: [C1.v, C3.v, C5.v, L1.i, L2.i]
experiment: {t_end: 60}
