sra: 1
model: m
components: !custom []
