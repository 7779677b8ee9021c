# Distributed renders over MPI ranks (docs/distributed.md); without MPI, the one-rank versions.
target_sources(voxray_lib PRIVATE ranks.cpp shared_pass.cpp shared_film_pass.cpp)
