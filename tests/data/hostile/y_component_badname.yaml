sra: 1
model: m
components:
  - {name: 'R 1', type: electrical.Resistor}
