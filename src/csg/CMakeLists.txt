# CSG primitives, span lists and boolean combination.
target_sources(voxray_lib PRIVATE
  csg_solid.cpp
  span_ops.cpp
  parse_csg.cpp
  primitives/sphere.cpp
  primitives/box.cpp
  primitives/cylinder.cpp
  primitives/cone.cpp
  primitives/torus.cpp
  primitives/half_space.cpp)
