# broken: a list at the top
- m1: 1.0
- m2: 1.0
