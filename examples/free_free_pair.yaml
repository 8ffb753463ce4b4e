# Two masses joined by one spring, floating free (e.g. two rail cars and a coupling).
# One rigid-body mode (ω = 0, both move together) and ω = √(k(m1+m2)/(m1·m2)).
name: Free-free pair
masses:
  car1: 1500     # kg
  car2: 1000     # kg
springs:
  coupling: {between: [car1, car2], k: 6.0e5   }   # N/m
