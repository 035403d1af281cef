sra: 1
model: m
components: {R1: electrical.Resistor}
