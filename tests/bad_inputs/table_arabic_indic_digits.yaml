# broken: Python's float() reads the table's '1_0' (or Arabic-Indic digits) as a number; numpy's reader does not: refused, naming the line and the column
masses: {m1: 1, m2: 1}
springs:
  k1: {between: [ground, m1], k: 1}
  k2: {between: [m1, m2], k: 1}
forces:
  f1: {on: m2, table: tables/arabic_indic_digits.csv}
