sra: 1
model: m
components:
  - {name: R1, type: electrical.Resistor}
  - {name: M, type: translational.Mass, params: {m: 1}}
  - {name: G, type: electrical.Ground}
connections:
  - [R1.p, M.flange_a]
  - [R1.n, G.p]
