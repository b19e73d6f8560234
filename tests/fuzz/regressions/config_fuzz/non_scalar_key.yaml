reactive:
  {[pt]: 1}: 2
