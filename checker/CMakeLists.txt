# The checking libraries, each with its own include/pdbt/<name>/ and namespace pdbt::<name>:
# policy checking (logic only), model checking (over bt), and probabilistic model checking
# (over mc). policy and mc never include each other.
add_subdirectory(policy)
add_subdirectory(mc)
add_subdirectory(prob)
