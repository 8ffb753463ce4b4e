# a chain of a billion masses: refused at its n before any array of the chain is formed (it took 15 GB)
chain: {n: 1000000000, m: 1, k: 1}
