# One folder per pipeline stage; each adds its sources to libvoxray.
foreach(module core volume classify shading camera film mesh csg surface voxelize integrator scene analysis)
  add_subdirectory(${module})
endforeach()
# The CLI's subcommands, kept out of libvoxray so tests link without CLI11 parsing code.
add_subdirectory(app)
