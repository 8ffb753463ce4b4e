# broken: an empty springs section
masses:
  m1: 1.0
springs: {}
