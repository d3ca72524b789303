# Benchmarks live here, never in the test suite; they are run by bench/run.sh.

# One CGAL geodesic field per mesh, beside each tiling's time (versus_smsp.sh).
add_executable(smsp_field smsp_field.cpp)
target_link_libraries(smsp_field PRIVATE CGAL::CGAL)
