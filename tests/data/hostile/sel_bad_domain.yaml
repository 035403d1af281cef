domains: [plasma]
