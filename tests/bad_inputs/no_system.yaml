# broken: neither masses nor matrices
name: Nothing here
