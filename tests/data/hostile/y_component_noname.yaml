sra: 1
model: m
components:
  - {type: electrical.Resistor}
