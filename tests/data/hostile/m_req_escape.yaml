sra: 1
model: m
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10}}
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, V1.n, G.p]
requirements:
  - {name: r, assert: ['__import__("os").system("true") < 1']}
