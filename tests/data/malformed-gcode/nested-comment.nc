(outer (inner))
