# CSG primitives, span lists and boolean combination.
