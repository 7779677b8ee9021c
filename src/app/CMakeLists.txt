# Subcommands; each cmd_*.cpp registers one (include/voxray/app/commands.h).
add_library(voxray_app STATIC cmd_render.cpp)
# TEMPORARY while the subcommands land in parallel: build those that exist.
foreach(cmd info make_phantom)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_${cmd}.cpp)
    target_sources(voxray_app PRIVATE cmd_${cmd}.cpp)
    string(TOUPPER ${cmd} _up)
    target_compile_definitions(voxray_app PUBLIC VOXRAY_HAVE_${_up})
  endif()
endforeach()
target_link_libraries(voxray_app PUBLIC voxray_lib CLI11::CLI11)
