sra: 1
sra: 1
model: m
