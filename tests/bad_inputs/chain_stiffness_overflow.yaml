# broken: a chain of springs of 1e308 N/m: an inner mass has two, 2e308 N/m, beyond double range
chain: {n: 3, m: 2, k: 1e308}
