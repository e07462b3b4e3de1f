# Model checking (pdbt::mc): one suite per engine or concern.
add_subdirectory(explicit)
add_subdirectory(symbolic)
add_subdirectory(promela)
add_subdirectory(conformance)
