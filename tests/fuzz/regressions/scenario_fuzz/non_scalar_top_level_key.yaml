[1, 2]: 3
name: a
