sra: 1
model: m
model: again
