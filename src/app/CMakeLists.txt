# Subcommands; each cmd_*.cpp registers one (include/voxray/app/commands.h).
add_library(voxray_app STATIC cmd_render.cpp cmd_info.cpp cmd_make_phantom.cpp cmd_sweep.cpp cmd_voxelize.cpp cmd_mesh.cpp cmd_compare.cpp cmd_post.cpp cmd_mill.cpp cmd_porosity.cpp cmd_thickness.cpp cmd_scene.cpp)
target_link_libraries(voxray_app PUBLIC voxray_lib CLI11::CLI11)
