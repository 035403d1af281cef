sra: 1
model: m
description: café
