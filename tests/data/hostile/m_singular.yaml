sra: 1
model: m
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 1}}
  - {name: V2, type: electrical.ConstantVoltage, params: {V: 2}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, V2.p]
  - [V1.n, V2.n, G.p]
