# broken: a chain of masses of 1e-310 kg (subnormal) on springs of 5 N/m: k/m overflows (it was an
# eigensolver failure, exit 70)
chain: {n: 3, m: 1e-310, k: 5}
