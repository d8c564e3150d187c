cmake_minimum_required(VERSION 3.20)
project(rotorad VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency comes from Debian packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# ColPack (column colouring) and SuiteSparse UMFPACK have no CMake configs on Debian.
pkg_check_modules(ADOLC REQUIRED IMPORTED_TARGET adolc)
find_path(COLPACK_INCLUDE_DIR ColPack/ColPackHeaders.h REQUIRED)
find_library(COLPACK_LIBRARY ColPack REQUIRED)
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
# SUNDIALS CVODE and IDA (sim/cvode_integrator.cpp, sim/ida_integrator.cpp): Debian's CMake config, else the plain libraries.
find_package(SUNDIALS 6 CONFIG QUIET COMPONENTS cvode ida nvecserial sunmatrixdense sunlinsoldense)
if(SUNDIALS_FOUND)
  set(ROTORAD_SUNDIALS_LIBRARIES SUNDIALS::cvode SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
      SUNDIALS::sunlinsoldense)
else()
  find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
  set(ROTORAD_SUNDIALS_LIBRARIES)
  foreach(lib sundials_cvode sundials_ida sundials_nvecserial sundials_sunmatrixdense sundials_sunlinsoldense)
    find_library(${lib}_LIBRARY ${lib} REQUIRED)
    list(APPEND ROTORAD_SUNDIALS_LIBRARIES ${${lib}_LIBRARY})
  endforeach()
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Reliability builds (docs/reliability.md). ROTORAD_SANITIZE: AddressSanitizer and
# UndefinedBehaviorSanitizer on everything (scripts/sanitize.sh configures build-asan with it);
# ROTORAD_FEW_SCALARS: instantiate the model for double, AutoDiffN<8> and AutoDiffDynamic only
# (core/model.h), which more than halves the compile time of that build.
option(ROTORAD_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(ROTORAD_FEW_SCALARS "instantiate only the scalar types the operations need (no AutoDiffN<16>, no ADOL-C)"
       ${ROTORAD_SANITIZE})
if(ROTORAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# ROTORAD_FUZZ: the libFuzzer target fuzz/fuzz_case (clang only; a separate build directory,
# scripts/fuzz.sh). The corpus replay (fuzz_replay, a ctest) is in every build.
option(ROTORAD_FUZZ "build the libFuzzer target (needs clang)" OFF)
if(ROTORAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROTORAD_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Native code (e.g. AVX for the 8/16-wide AD derivative chunks): on by default for source
# builds; turn off for portable binaries.
option(ROTORAD_NATIVE "compile with -march=native" ON)
if(ROTORAD_NATIVE)
  add_compile_options(-march=native)
endif()

# Built-in cases: cases/*.toml compiled into the binary so `rotorad info uh60a` needs no file.
set(ROTORAD_CASES uh60a bousman flt-rotor)
set(BUILTIN_CPP ${CMAKE_BINARY_DIR}/generated/builtin_cases.cpp)
set(BUILTIN_DEPS)
foreach(c ${ROTORAD_CASES})
  list(APPEND BUILTIN_DEPS ${CMAKE_SOURCE_DIR}/cases/${c}.toml)
endforeach()
string(REPLACE ";" "," ROTORAD_CASES_CSV "${ROTORAD_CASES}")
add_custom_command(
  OUTPUT ${BUILTIN_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${BUILTIN_CPP} -DCASE_DIR=${CMAKE_SOURCE_DIR}/cases
          -DCASES=${ROTORAD_CASES_CSV} -P ${CMAKE_SOURCE_DIR}/cmake/embed_cases.cmake
  DEPENDS ${BUILTIN_DEPS} ${CMAKE_SOURCE_DIR}/cmake/embed_cases.cmake
  COMMENT "Embedding built-in case files")

add_library(rotorad_core STATIC
  core/flat_wake.cpp
  core/parameters.cpp
  core/quadrature.cpp
  core/layout.cpp
  core/mixer.cpp
  core/model.cpp
  core/helicopter.cpp
)
target_include_directories(rotorad_core PUBLIC ${CMAKE_SOURCE_DIR})
if(ROTORAD_FEW_SCALARS)
  # PUBLIC: every translation unit must see the same set (the virtual calc of core/model.h)
  target_compile_definitions(rotorad_core PUBLIC ROTORAD_FEW_SCALARS)
endif()
target_link_libraries(rotorad_core PUBLIC Eigen3::Eigen PkgConfig::ADOLC)

add_library(rotorad_ad STATIC
  ad/adolc_jacobian.cpp
  ad/blocks.cpp
  ad/derivative_check.cpp
  ad/jacobian.cpp
  ad/sparse_jacobian.cpp
)
target_include_directories(rotorad_ad PUBLIC ${COLPACK_INCLUDE_DIR} ${UMFPACK_INCLUDE_DIR})
target_link_libraries(rotorad_ad PUBLIC rotorad_core ${COLPACK_LIBRARY} ${UMFPACK_LIBRARY} ${AMD_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})

add_library(rotorad_trim STATIC
  trim/flight_condition.cpp
  trim/harmonic_balance.cpp
  trim/ipopt_trim.cpp
  trim/trim_jacobian.cpp
  trim/trim_report.cpp
  trim/trim_run.cpp
)
target_link_libraries(rotorad_trim PUBLIC rotorad_io rotorad_ad nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT)
add_library(rotorad_linear STATIC
  linear/linearizer.cpp
  linear/frequency_response.cpp
  linear/modes.cpp
  linear/reduced_models.cpp
  linear/state_selection.cpp
  linear/trim_linearization.cpp
)
target_link_libraries(rotorad_linear PUBLIC rotorad_trim rotorad_ad)
add_library(rotorad_periodic STATIC
  periodic/harmonics.cpp
  periodic/floquet.cpp
)
target_link_libraries(rotorad_periodic PUBLIC rotorad_linear)
add_library(rotorad_sim STATIC
  sim/blocks.cpp
  sim/closed_loop.cpp
  sim/input_signals.cpp
  sim/integrator.cpp
  sim/cvode_integrator.cpp
  sim/ida_integrator.cpp
  sim/implicit_form.cpp
)
target_link_libraries(rotorad_sim PUBLIC rotorad_linear PRIVATE ${ROTORAD_SUNDIALS_LIBRARIES})
if(NOT SUNDIALS_FOUND)
  target_include_directories(rotorad_sim PRIVATE ${SUNDIALS_INCLUDE_DIR})
endif()

# Debian's MUMPS (inside Ipopt) uses OpenMP; trim/ipopt_trim.cpp limits it to one thread.
find_package(OpenMP QUIET)
if(OpenMP_CXX_FOUND)
  target_compile_definitions(rotorad_trim PRIVATE ROTORAD_HAVE_OPENMP)
  target_link_libraries(rotorad_trim PRIVATE OpenMP::OpenMP_CXX)
endif()

add_library(rotorad_io STATIC
  io/atomic_file.cpp
  io/case_file.cpp
  io/downwash_tables.cpp
  io/matrix_export.cpp
  io/model_from_case.cpp
  ${BUILTIN_CPP}
)
target_link_libraries(rotorad_io PUBLIC rotorad_core fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_link_libraries(rotorad_io PRIVATE PkgConfig::MATIO)

add_executable(rotorad
  cli/main.cpp
  cli/command_info.cpp
  cli/command_eval.cpp
  cli/command_check_derivatives.cpp
  cli/command_downwash.cpp
  cli/command_trim.cpp
  cli/command_linearize.cpp
  cli/command_simulate.cpp
  cli/linear_output.cpp
  cli/command_sweep.cpp
  cli/command_periodic.cpp
  cli/trim_options.cpp
)
target_link_libraries(rotorad PRIVATE rotorad_sim rotorad_periodic rotorad_linear rotorad_trim rotorad_io rotorad_ad CLI11::CLI11 fmt::fmt)
# `rotorad sweep` under mpirun (OpenMPI from Debian); without MPI it runs forked --jobs only.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_compile_definitions(rotorad PRIVATE ROTORAD_HAVE_MPI)
  target_link_libraries(rotorad PRIVATE MPI::MPI_CXX)
endif()

# Flat-wake downwash profile for the seed's figure 32 (CSV to stdout).
add_executable(flat_wake_profile benchmarks/flat_wake_profile.cpp)
target_link_libraries(flat_wake_profile PRIVATE rotorad_core)

# Trim solver benchmark (plain executable): scripts/run_benchmarks.sh.
add_executable(bench_trim_solvers benchmarks/trim_solvers.cpp)
target_link_libraries(bench_trim_solvers PRIVATE rotorad_trim rotorad_io)
add_executable(bench_linearization benchmarks/linearization.cpp)
target_link_libraries(bench_linearization PRIVATE rotorad_periodic rotorad_linear rotorad_io)
add_executable(bench_simulation benchmarks/simulation.cpp)
target_link_libraries(bench_simulation PRIVATE rotorad_sim rotorad_io)

# Derivative benchmarks (Google Benchmark from Debian): scripts/run_benchmarks.sh.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_derivatives benchmarks/derivatives.cpp)
  target_link_libraries(bench_derivatives PRIVATE rotorad_io rotorad_ad benchmark::benchmark)
endif()

enable_testing()
add_subdirectory(tests)
add_subdirectory(fuzz)
