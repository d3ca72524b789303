# Unit and property tests (Catch2 2.13), one executable, every TEST_CASE its own ctest test.
find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB STRAIGHTSTRIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(straightstrip_tests main.cpp ${STRAIGHTSTRIP_TEST_SOURCES})
target_link_libraries(straightstrip_tests PRIVATE straightstrip_lib Catch2::Catch2 straightstrip_warnings straightstrip_allocator)
target_compile_definitions(straightstrip_tests PRIVATE
  STRAIGHTSTRIP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRAIGHTSTRIP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  STRAIGHTSTRIP_BINARY="$<TARGET_FILE:straightstrip>")
add_dependencies(straightstrip_tests straightstrip)
catch_discover_tests(straightstrip_tests PROPERTIES TIMEOUT 600)

# One test per degeneracy case (degeneracy_cases/NNNN_slug/), so that a failure names its
# case: the hidden Catch2 test "[degeneracy_case]" runs the case the environment names.
file(GLOB STRAIGHTSTRIP_DEGENERACY_CASES LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/degeneracy_cases/[0-9]*)
foreach(dir ${STRAIGHTSTRIP_DEGENERACY_CASES})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    add_test(NAME degeneracy.${name} COMMAND straightstrip_tests "[degeneracy_case]")
    set_tests_properties(degeneracy.${name} PROPERTIES
                         ENVIRONMENT STRAIGHTSTRIP_DEGENERACY_CASE=${name} TIMEOUT 600)
  endif()
endforeach()

# Command-line tests: each script in cli/ runs the built binary and checks exit codes,
# messages and files.
file(GLOB STRAIGHTSTRIP_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${STRAIGHTSTRIP_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} $<TARGET_FILE:straightstrip> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 600)
endforeach()

add_subdirectory(fuzz)

# The allocator the build chose is the one the binaries run with (a link that fell back to
# glibc's malloc would make long exact runs up to twice as slow, silently).
if(JEMALLOC_LIBRARY)
  add_test(NAME build.binaries_run_with_jemalloc
           COMMAND sh -c "for b in '$<TARGET_FILE:straightstrip>' '$<TARGET_FILE:straightstrip_tests>'; do ldd \"$b\" | grep -q libjemalloc || { echo \"$b does not load jemalloc\"; exit 1; }; done")
endif()

# Browser tests (docs/serve_api.md): the pages of `view` and `serve` in Debian's headless
# Chromium, driven by playwright-core (tests/browser/package.json, installed by
# .ci/install-deps). Screenshots go to browser-out/ in the build tree, for a person to look at.
find_program(NODE_EXECUTABLE node)
file(GLOB STRAIGHTSTRIP_BROWSER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/browser/*_page.mjs)
foreach(script ${STRAIGHTSTRIP_BROWSER_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME browser.${name} COMMAND ${NODE_EXECUTABLE} ${script} $<TARGET_FILE:straightstrip>)
  set_tests_properties(browser.${name} PROPERTIES TIMEOUT 300
                       ENVIRONMENT STRAIGHTSTRIP_BROWSER_OUT=${CMAKE_BINARY_DIR}/browser-out)
endforeach()
