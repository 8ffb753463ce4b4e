# broken: text at the top
ground-k-m-k-m
