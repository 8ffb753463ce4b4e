# broken: a number at the top
42
