# straightstrip: straight strip tiling (Kahlert 2009 thesis), exact-arithmetic reference.
cmake_minimum_required(VERSION 3.22)
project(straightstrip VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRAIGHTSTRIP_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(STRAIGHTSTRIP_TESTS "Build the test suite" ON)
option(STRAIGHTSTRIP_JEMALLOC "Link jemalloc as the allocator of every executable" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything built (CI's second build,
# .ci/run); any report aborts. jemalloc is left out: ASan brings its own allocator.
option(STRAIGHTSTRIP_SANITIZE "Build with ASan + UBSan (CI's sanitizer job)" OFF)
# The fuzz targets (tests/fuzz/) as libFuzzer fuzzers, everything instrumented for coverage and
# sanitized; needs clang (bench/fuzz.sh configures it).
option(STRAIGHTSTRIP_LIBFUZZER "Build tests/fuzz/ with clang's libFuzzer (implies STRAIGHTSTRIP_SANITIZE)" OFF)
if(STRAIGHTSTRIP_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRAIGHTSTRIP_LIBFUZZER needs clang (CXX=clang++)")
  endif()
  set(STRAIGHTSTRIP_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(STRAIGHTSTRIP_SANITIZE)
  set(STRAIGHTSTRIP_JEMALLOC OFF)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# CGAL's CORE (exact real numbers with square roots) sits on GMP and MPFR.
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)

# The exact kernel allocates and frees expression nodes and MPFR/GMP limbs by the hundred
# million; on the 5K hat glibc's malloc spent about half the run in malloc_consolidate and
# unlink_chunk over a heap of some 8 GB, and a strip took 13-16 minutes where it takes 8 with
# jemalloc (README, "Long runs"). The allocator decides no result.
add_library(straightstrip_allocator INTERFACE)
if(STRAIGHTSTRIP_JEMALLOC)
  find_library(JEMALLOC_LIBRARY jemalloc)
  if(JEMALLOC_LIBRARY)
    target_link_libraries(straightstrip_allocator INTERFACE ${JEMALLOC_LIBRARY})
  else()
    message(WARNING "jemalloc not found (Debian: libjemalloc-dev): glibc's malloc is used, and long "
                    "exact-kernel runs are up to twice as slow")
  endif()
endif()

add_library(straightstrip_warnings INTERFACE)
target_compile_options(straightstrip_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${STRAIGHTSTRIP_WERROR}>:-Werror>)

# The library: every pipeline stage, with the two kernels instantiated once here so
# that tests and tools do not each recompile the exact number types.
file(GLOB_RECURSE STRAIGHTSTRIP_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER STRAIGHTSTRIP_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cpp$")
list(FILTER STRAIGHTSTRIP_SOURCES EXCLUDE REGEX ".*/src/view/.*")
add_library(straightstrip_lib STATIC ${STRAIGHTSTRIP_SOURCES})
target_include_directories(straightstrip_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${GMPXX_INCLUDE_DIR})
target_link_libraries(straightstrip_lib
  PUBLIC CGAL::CGAL CGAL::CGAL_Core nlohmann_json::nlohmann_json
         ${GMPXX_LIBRARY} ${GMP_LIBRARY} ${MPFR_LIBRARY}
  PRIVATE straightstrip_warnings)
# CGAL's CORE headers trip -Wpedantic/-Wshadow; they are system headers to us.
target_compile_definitions(straightstrip_lib PUBLIC CGAL_DISABLE_ROUNDING_MATH_CHECK=ON)

# The viewer page and its server (src/view, docs/serve_api.md): three.js from npm (pinned in
# src/view/web/package-lock.json, installed by .ci/install-deps) compiled into the binary with
# the page's own files, and Debian's cpp-httplib for `serve`. No network at build time.
set(STRAIGHTSTRIP_WEB ${CMAKE_CURRENT_SOURCE_DIR}/src/view/web)
set(STRAIGHTSTRIP_WEB_ASSETS
    three=${STRAIGHTSTRIP_WEB}/node_modules/three/build/three.module.min.js
    orbit_controls=${STRAIGHTSTRIP_WEB}/node_modules/three/examples/jsm/controls/OrbitControls.js
    page.html=${STRAIGHTSTRIP_WEB}/page.html
    viewer.js=${STRAIGHTSTRIP_WEB}/viewer.js)
set(asset_files "")
foreach(pair ${STRAIGHTSTRIP_WEB_ASSETS})
  string(REGEX REPLACE "^[^=]*=" "" file ${pair})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: run `bash .ci/install-deps` (npm ci in src/view/web)")
  endif()
  list(APPEND asset_files ${file})
endforeach()
string(REPLACE ";" "|" asset_arg "${STRAIGHTSTRIP_WEB_ASSETS}")
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${asset_arg}" -DOUTPUT=${CMAKE_BINARY_DIR}/web_assets.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/src/view/embed_assets.cmake
  DEPENDS ${asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/src/view/embed_assets.cmake
  COMMENT "Embedding the viewer's web assets"
  VERBATIM)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # the page's data, deflated (zlib1g-dev comes with libcpp-httplib-dev)
file(GLOB STRAIGHTSTRIP_VIEW_SOURCES CONFIGURE_DEPENDS src/view/*.cpp)
add_library(straightstrip_view STATIC ${STRAIGHTSTRIP_VIEW_SOURCES} ${CMAKE_BINARY_DIR}/web_assets.cpp)
target_link_libraries(straightstrip_view PUBLIC straightstrip_lib PkgConfig::HTTPLIB Threads::Threads
                      PRIVATE ZLIB::ZLIB straightstrip_warnings)

add_executable(straightstrip src/cli/main.cpp)
target_link_libraries(straightstrip PRIVATE straightstrip_lib straightstrip_view CLI11::CLI11 straightstrip_warnings
                      straightstrip_allocator)
set_target_properties(straightstrip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(STRAIGHTSTRIP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
add_subdirectory(paper_figures)
