# The parameterisation baseline of thesis Fig. 2.1 (parameter_lines.cpp): CGAL's
# Surface_mesh_parameterization needs Eigen (Debian: libeigen3-dev).
find_package(Eigen3 3.3 NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_executable(parameter_lines parameter_lines.cpp)
  target_link_libraries(parameter_lines PRIVATE straightstrip_lib Eigen3::Eigen straightstrip_warnings
                                                straightstrip_allocator)
  target_compile_definitions(parameter_lines PRIVATE CGAL_EIGEN3_ENABLED)
  set_target_properties(parameter_lines PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/paper_figures)
else()
  message(WARNING "Eigen3 not found (Debian: libeigen3-dev): the Fig. 2.1 baseline (parameter_lines) is not built")
endif()

if(STRAIGHTSTRIP_TESTS)
  if(TARGET parameter_lines)
    add_test(NAME figures.parameter_lines
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_parameter_lines.sh $<TARGET_FILE:straightstrip>
                     $<TARGET_FILE:parameter_lines>)
  endif()
  # The whole figure script on small meshes (a few minutes when the machine is shared).
  add_test(NAME figures.make_figures_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(figures.make_figures_quick PROPERTIES TIMEOUT 900)
endif()
