# Mesh readers and diagnostics. Every mesh file is written by the test itself; the optional
# MeshSharedData test reads /work/shared/data/meshes (../shared beside the checkout) when present.
target_sources(voxray_tests PRIVATE
  mesh_readers_test.cpp
  mesh_malformed_test.cpp
  mesh_diagnostics_test.cpp
  mesh_shared_data_test.cpp
  mesh_write_test.cpp)
