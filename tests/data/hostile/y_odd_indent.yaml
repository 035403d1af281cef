sra: 1
model: m
components:
  - name: R1
     type: electrical.Resistor
