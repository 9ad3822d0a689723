# GRANULAR_COHESIVE: a LAMMPS plugin for frictional cohesive powders.
#
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=/path/to/lammps/src
#
# builds granularcohesiveplugin.so, which LAMMPS loads with "plugin load" or
# automatically from a folder in LAMMPS_PLUGIN_PATH.  The settings (MPI or
# not, LAMMPS_SIZES) must match those of the LAMMPS build.
cmake_minimum_required(VERSION 3.20)
project(granular_cohesive VERSION 0.1.0 LANGUAGES CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Location of the LAMMPS src folder")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR must point to the src folder of a LAMMPS tree "
    "(got '${LAMMPS_SOURCE_DIR}')")
endif()
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/../cmake/Modules")
include(CheckIncludeFileCXX)
include(LAMMPSInterfacePlugin)
# the package is written in C++17 (the interface of older LAMMPS trees sets C++11)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

file(GLOB GC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/GRANULAR_COHESIVE/*.cpp)
# the /omp styles (OPENMP package) go into a second plugin
set(GC_OMP_SOURCES ${GC_SOURCES})
list(FILTER GC_OMP_SOURCES INCLUDE REGEX "_omp(_plugin)?\\.cpp$")
list(FILTER GC_SOURCES EXCLUDE REGEX "_omp(_plugin)?\\.cpp$")
add_library(granularcohesiveplugin MODULE ${GC_SOURCES})
target_include_directories(granularcohesiveplugin PRIVATE ${PROJECT_SOURCE_DIR}/src/GRANULAR_COHESIVE)
target_link_libraries(granularcohesiveplugin PRIVATE lammps)
# the structure factor uses FFTW directly, so LAMMPS needs no KSPACE package;
# with MPI it transforms in parallel with FFTW's MPI interface (libfftw3-mpi)
find_package(FFTW3 REQUIRED)
target_link_libraries(granularcohesiveplugin PRIVATE FFTW3::FFTW3)
if(BUILD_MPI)
  find_library(FFTW3_MPI_LIBRARY NAMES fftw3_mpi HINTS ${PC_FFTW3_LIBRARY_DIRS})
  find_path(FFTW3_MPI_INCLUDE_DIR fftw3-mpi.h HINTS ${FFTW3_INCLUDE_DIRS})
  if(NOT FFTW3_MPI_LIBRARY OR NOT FFTW3_MPI_INCLUDE_DIR)
    message(FATAL_ERROR "An MPI build needs FFTW's MPI interface (Debian: libfftw3-mpi-dev)")
  endif()
  target_include_directories(granularcohesiveplugin PRIVATE ${FFTW3_MPI_INCLUDE_DIR})
  target_link_libraries(granularcohesiveplugin PRIVATE ${FFTW3_MPI_LIBRARY})
  target_compile_definitions(granularcohesiveplugin PRIVATE GC_FFTW_MPI)
endif()
# inline the contact helpers into the specialised loops: without this, -fPIC
# code keeps every out-of-line member callable from outside (interposable)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(granularcohesiveplugin PRIVATE -fno-semantic-interposition)
endif()

# The contact loop evaluates touching pairs in SIMD blocks (contact_block.h)
# for the instruction set of the build machine (native), or of a named
# -march (x86-64-v3, x86-64-v4, armv8.2-a, ...); "scalar" builds for a
# baseline CPU and evaluates one contact at a time.  Either way without
# floating-point contraction, so that both paths and stock LAMMPS agree bit
# for bit, and without errno or trapping semantics, which would keep the
# compiler from vectorising square roots and the law's branches.
set(GC_SIMD "native" CACHE STRING "Contact loop: native, an -march name, or scalar")
add_library(gc_simd_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gc_simd_flags INTERFACE -ffp-contract=off -fno-math-errno
    -fno-trapping-math)
  if(NOT GC_SIMD STREQUAL "scalar")
    target_compile_options(gc_simd_flags INTERFACE -march=${GC_SIMD})
  endif()
endif()
if(GC_SIMD STREQUAL "scalar")
  target_compile_definitions(gc_simd_flags INTERFACE GC_SCALAR_CONTACTS)
endif()
message(STATUS "GRANULAR_COHESIVE contact loop: GC_SIMD=${GC_SIMD}")
target_link_libraries(granularcohesiveplugin PRIVATE gc_simd_flags)
set_target_properties(granularcohesiveplugin PROPERTIES PREFIX "" SUFFIX ".so")
if(CMAKE_SYSTEM_NAME STREQUAL Darwin)
  set_target_properties(granularcohesiveplugin PROPERTIES LINK_FLAGS "-Wl,-undefined,dynamic_lookup")
else()
  set_target_properties(granularcohesiveplugin PROPERTIES LINK_FLAGS "-rdynamic")
endif()

# granularcohesiveompplugin.so: the /omp styles, for a LAMMPS with the OPENMP
# package.  It links to the main plugin (a SONAME and a run path of its own
# folder), so the loader brings that in first whichever file LAMMPS opens first.
option(GC_OPENMP "Build the /omp styles (needs a LAMMPS with the OPENMP package)" ${BUILD_OMP})
if(GC_OPENMP)
  if(NOT BUILD_OMP)
    message(FATAL_ERROR "GC_OPENMP needs BUILD_OMP=on, as in the LAMMPS build")
  endif()
  set_property(TARGET granularcohesiveplugin APPEND_STRING PROPERTY LINK_FLAGS
    " -Wl,-soname,granularcohesiveplugin.so")
  add_library(granularcohesiveompplugin MODULE ${GC_OMP_SOURCES})
  target_include_directories(granularcohesiveompplugin PRIVATE
    ${PROJECT_SOURCE_DIR}/src/GRANULAR_COHESIVE ${LAMMPS_SOURCE_DIR}/OPENMP)
  target_link_libraries(granularcohesiveompplugin PRIVATE lammps gc_simd_flags)
  target_link_options(granularcohesiveompplugin PRIVATE -Wl,--no-as-needed
    $<TARGET_FILE:granularcohesiveplugin>)
  add_dependencies(granularcohesiveompplugin granularcohesiveplugin)
  set_target_properties(granularcohesiveompplugin PROPERTIES PREFIX "" SUFFIX ".so"
    BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN" LINK_FLAGS "-rdynamic")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(granularcohesiveompplugin PRIVATE -fno-semantic-interposition)
  endif()
endif()
message(STATUS "GRANULAR_COHESIVE /omp styles: GC_OPENMP=${GC_OPENMP}")

option(GC_ENABLE_TESTS "Build and register the tests (needs LAMMPS_BINARY_DIR)" OFF)
if(GC_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
