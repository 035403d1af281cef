sra: 1
model: ChuaCircuit
description: "Modelica.Electrical.Analog.Examples.ChuaCircuit (MSL 4.0.0, BSD-3, see LICENSE): Chua's circuit (ns, V, A). Run over the 3000 s the MAP-LIB reference compares (the trajectory turns chaotic later; its README: issue modelica/MAP-LIB_ReferenceResults#4)."
components:
  - {name: L, type: electrical.Inductor, params: {L: 18}, init: {i: 0}}
  - {name: Ro, type: electrical.Resistor, params: {R: 12.5e-3}}
  - {name: G, type: electrical.Conductor, params: {G: 0.565}}
  - {name: C1, type: electrical.Capacitor, params: {C: 10}, init: {v: 4}}
  - {name: C2, type: electrical.Capacitor, params: {C: 100}, init: {v: 0}}
  - {name: Nr, type: electrical.NonlinearResistor, params: {Ga: -0.757576, Gb: -0.409091, Ve: 1}}
  - {name: Gnd, type: electrical.Ground}
connections:
  - [L.n, Ro.p]
  - [C2.p, G.p, L.p]
  - [G.n, Nr.p, C1.p]
  - [Ro.n, C2.n, Gnd.p, C1.n, Nr.n]
outputs: [C1.v, C2.v, L.i]
experiment: {t_end: 3000, interval: 0.5}
