requirements: [
