# The cutting core of voxray mill: tools, their swept volumes, the voxel stock they cut.
target_sources(voxray_lib PRIVATE tool.cpp tool_table.cpp swept_volume.cpp sweep_rows.cpp stock.cpp stock_cut.cpp stock_collision.cpp)
