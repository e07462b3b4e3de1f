# Two libraries that never include each other: policy checking (logic only) and model checking
# (over bt). Each has its own include/pdbt/<name>/ and namespace pdbt::<name>.
add_subdirectory(policy)
add_subdirectory(mc)
