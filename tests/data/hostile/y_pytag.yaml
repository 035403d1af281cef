sra: 1
model: m
description: !!python/object/apply:os.system ['echo pwned']
