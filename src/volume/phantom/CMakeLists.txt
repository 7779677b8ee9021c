target_sources(voxray_lib PRIVATE
  analytic_fields.cpp
  shepp_logan.cpp
  phantom_spec.cpp
  make_phantom.cpp)
