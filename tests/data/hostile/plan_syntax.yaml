mode: [
