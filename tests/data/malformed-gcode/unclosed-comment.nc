G0 X1 (rapid to the start
