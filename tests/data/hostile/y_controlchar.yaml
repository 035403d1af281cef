sra: 1
model: m
description: "bell"
