# Mesh readers, writers and diagnostics (include/voxray/mesh/read_mesh.h, write_mesh.h,
# mesh_diagnostics.h). STL and PLY are hand-written; OBJ goes through tinyobjloader, 3MF through
# lib3mf.
target_sources(voxray_lib PRIVATE
  read_mesh.cpp
  stl_reader.cpp
  obj_reader.cpp
  ply_reader.cpp
  threemf_reader.cpp
  mesh_diagnostics.cpp
  write_mesh.cpp)
