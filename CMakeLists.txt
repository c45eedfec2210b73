cmake_minimum_required(VERSION 3.25)
project(hexray VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXRAY_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(HEXRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXRAY_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(HEXRAY_FUZZ "Build the libFuzzer harnesses in tests/fuzz/ (clang only; see scripts/fuzz)" OFF)

# The executable lands at build/hexray, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(glm REQUIRED)
find_package(CGAL REQUIRED)
# CGAL's exact arithmetic needs GMP, MPFR and GMP's C++ classes, which its
# config names as shared objects: each costs every hexray process a mapping
# and its relocations at start-up, for code that runs only when a filtered
# predicate is in doubt. Linked from their static archives where installed
# (Debian's libgmp-dev and libmpfr-dev ship them); the shared ones otherwise.
# GMP and MPFR are LGPL-3.0-or-later: hexray's sources and build are public,
# so the executable can be relinked against other versions, as the LGPL asks.
get_target_property(HEXRAY_CGAL_TARGET CGAL::CGAL ALIASED_TARGET)
if(NOT HEXRAY_CGAL_TARGET)
  set(HEXRAY_CGAL_TARGET CGAL::CGAL)
endif()
get_target_property(HEXRAY_CGAL_LINKS ${HEXRAY_CGAL_TARGET} INTERFACE_LINK_LIBRARIES)
set(HEXRAY_CGAL_STATIC_LINKS "")
foreach(lib IN LISTS HEXRAY_CGAL_LINKS)
  string(REGEX REPLACE "\\.so$" ".a" archive "${lib}")
  if(NOT archive STREQUAL lib AND EXISTS "${archive}")
    set(lib "${archive}")
  endif()
  list(APPEND HEXRAY_CGAL_STATIC_LINKS "${lib}")
endforeach()
set_target_properties(${HEXRAY_CGAL_TARGET} PROPERTIES INTERFACE_LINK_LIBRARIES "${HEXRAY_CGAL_STATIC_LINKS}")
find_package(TBB REQUIRED)
# toml++ stays Debian's shared library: compiled into io, its parser keeps
# its assertions in builds without NDEBUG (the fuzz build's scene harness
# aborted in parse_key on "[\x01") and UBSan's vptr check fails inside it.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
# Debian 12's OpenImageIOConfig.cmake insists on the command-line tools (and
# so on Qt) being installed; its pkg-config file asks for the library alone.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# pugixml (MIT) and zlib (zlib licence) are linked from their static
# archives where installed (Debian's libpugixml-dev, zlib1g-dev): two shared
# objects fewer for every hexray process to map and relocate at start-up.
set(ZLIB_USE_STATIC_LIBS ON)
find_package(ZLIB)
if(NOT ZLIB_FOUND)
  set(ZLIB_USE_STATIC_LIBS OFF)
  find_package(ZLIB REQUIRED)
endif()
find_library(HEXRAY_PUGIXML_ARCHIVE NAMES libpugixml.a HINTS ${PUGIXML_LIBRARY_DIRS})
if(HEXRAY_PUGIXML_ARCHIVE)
  add_library(hexray_pugixml INTERFACE)
  target_include_directories(hexray_pugixml SYSTEM INTERFACE ${PUGIXML_INCLUDE_DIRS})
  target_link_libraries(hexray_pugixml INTERFACE ${HEXRAY_PUGIXML_ARCHIVE})
else()
  add_library(hexray_pugixml ALIAS PkgConfig::PUGIXML)
endif()
# nanoflann (header only, Debian libnanoflann-dev): the k-d tree behind splat --adaptive-radius.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

add_library(hexray_warnings INTERFACE)
target_compile_options(hexray_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports std::string concatenation as overlapping memcpy at -O2
# (GCC bug 105329), a false positive in the standard library's own code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hexray_warnings INTERFACE -Wno-restrict)
endif()
if(HEXRAY_WERROR)
  target_compile_options(hexray_warnings INTERFACE -Werror)
endif()
if(HEXRAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Watertight ray-triangle tests rely on the shared edge's function being computed
# bit-identically (up to sign) in both triangles: no fused multiply-adds.
add_compile_options(-ffp-contract=off)

# For working on one part while another is half-written: a regex of sources to leave out.
set(HEXRAY_EXCLUDE_SOURCES "" CACHE STRING "Regex of src/ and tests/ files to leave out of the build")

# One static library per layer of ../shared/DESIGN.md, lowest first. A layer
# sees only its own headers and those of the layers it links (each through a
# folder holding one link, build/layers/NAME/NAME -> src/NAME), and links only
# layers below it, PRIVATE: an include of a higher layer does not compile.
set(HEXRAY_LAYERS core grid composite primitives scanline resample io app)
set(HEXRAY_LAYER_LIBS_core glm::glm CGAL::CGAL)
set(HEXRAY_LAYER_LIBS_grid glm::glm CGAL::CGAL TBB::tbb)
set(HEXRAY_LAYER_LIBS_composite glm::glm)
set(HEXRAY_LAYER_LIBS_primitives glm::glm TBB::tbb)
set(HEXRAY_LAYER_LIBS_scanline glm::glm TBB::tbb)
set(HEXRAY_LAYER_LIBS_resample glm::glm TBB::tbb)
set(HEXRAY_LAYER_INCLUDES_resample ${NANOFLANN_INCLUDE_DIR})
# The image and mesh libraries are not among io's libraries: OIIO binds some
# 260 shared libraries at start-up (~0.3-1.5 s), libpng and FreeType a few,
# assimp costs ~15 ms, so each lives in a module below that io loads with
# dlopen only when an image or a mesh file is touched
# (src/io/module_loader.h, src/io/image_codec.h).
set(HEXRAY_LAYER_LIBS_io glm::glm tomlplusplus::tomlplusplus hexray_pugixml ZLIB::ZLIB ${CMAKE_DL_LIBS})
set(HEXRAY_LAYER_LIBS_app glm::glm TBB::tbb CLI11::CLI11)
set(below "")
foreach(layer ${HEXRAY_LAYERS})
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp)
  list(FILTER layer_sources EXCLUDE REGEX ".*/src/app/main\\.cpp$")
  list(FILTER layer_sources EXCLUDE REGEX ".*/src/io/(oiio|png|assimp)_module/.*")
  if(HEXRAY_EXCLUDE_SOURCES)
    list(FILTER layer_sources EXCLUDE REGEX "${HEXRAY_EXCLUDE_SOURCES}")
  endif()
  set(view ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${view})
  if(NOT EXISTS ${view}/${layer})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${layer} ${view}/${layer} SYMBOLIC)
  endif()
  if(layer_sources)
    add_library(hexray_${layer} STATIC ${layer_sources})
    target_include_directories(hexray_${layer} PUBLIC ${view})
    if(HEXRAY_LAYER_INCLUDES_${layer})
      target_include_directories(hexray_${layer} SYSTEM PRIVATE ${HEXRAY_LAYER_INCLUDES_${layer}})
    endif()
    target_link_libraries(hexray_${layer} PRIVATE hexray_warnings ${HEXRAY_LAYER_LIBS_${layer}} ${below})
    target_compile_definitions(hexray_${layer} PUBLIC HEXRAY_VERSION="${PROJECT_VERSION}" GLM_FORCE_XYZW_ONLY)
  else()  # a layer with headers only (or none yet)
    add_library(hexray_${layer} INTERFACE)
    target_include_directories(hexray_${layer} INTERFACE ${view})
    target_compile_definitions(hexray_${layer} INTERFACE HEXRAY_VERSION="${PROJECT_VERSION}" GLM_FORCE_XYZW_ONLY)
  endif()
  list(APPEND below hexray_${layer})
endforeach()
# io's modules, built beside the executables, where io/module_loader.cpp looks.
target_compile_definitions(hexray_io PRIVATE HEXRAY_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}")
function(hexray_io_module name sources libraries)
  list(TRANSFORM sources PREPEND ${CMAKE_SOURCE_DIR}/src/io/)
  add_library(${name} MODULE ${sources})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${name} PRIVATE ${CMAKE_BINARY_DIR}/layers/io ${CMAKE_BINARY_DIR}/layers/core)
  target_link_libraries(${name} PRIVATE hexray_warnings glm::glm ${libraries})
  target_compile_definitions(${name} PRIVATE GLM_FORCE_XYZW_ONLY)
endfunction()
hexray_io_module(hexray_oiio oiio_module/oiio_image_codec.cpp PkgConfig::OIIO)
hexray_io_module(hexray_png "png_module/png_module.cpp;png_module/png_file.cpp;png_module/freetype_text.cpp"
                 "PkgConfig::PNG;PkgConfig::FREETYPE")
hexray_io_module(hexray_assimp assimp_module/assimp_mesh_importer.cpp assimp::assimp)

# Everything, for the executable, tests, benchmarks and fuzzers; each of them
# needs the image modules built beside it.
add_library(hexray_lib INTERFACE)
target_link_libraries(hexray_lib INTERFACE ${below} glm::glm TBB::tbb)
add_dependencies(hexray_lib hexray_oiio hexray_png hexray_assimp)

# LeakSanitizer (GCC 12, glibc 2.36) can crash scanning the dynamic TLS of
# libraries that arrive by dlopen, when TBB's threads are exiting (CI saw
# "Tracer caught signal 11" under load). In a sanitizer build the modules'
# libraries are linked up front, so their TLS is static; the modules are still
# dlopen'ed as in every build.
if(HEXRAY_SANITIZE)
  target_link_libraries(hexray_lib INTERFACE -Wl,--no-as-needed PkgConfig::OIIO PkgConfig::PNG PkgConfig::FREETYPE
                        assimp::assimp -Wl,--as-needed)
endif()

add_executable(hexray src/app/main.cpp)
target_link_libraries(hexray PRIVATE hexray_lib hexray_warnings CLI11::CLI11)
add_dependencies(hexray hexray_oiio hexray_png hexray_assimp)

enable_testing()
add_subdirectory(tests)
if(HEXRAY_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(HEXRAY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
