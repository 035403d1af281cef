domains: [elec
