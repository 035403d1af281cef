requirements: 3
