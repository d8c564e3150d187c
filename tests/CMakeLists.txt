# One Catch2 v2 executable per tests/test_*.cpp, sharing a prebuilt main and helpers.
add_library(rotorad_test_support STATIC catch_main.cpp support.cpp)
target_link_libraries(rotorad_test_support PUBLIC Catch2::Catch2 rotorad_sim rotorad_periodic rotorad_trim_linear rotorad_linear rotorad_trim rotorad_io rotorad_ad fmt::fmt)
target_compile_definitions(rotorad_test_support PUBLIC
  ROTORAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ROTORAD_CLI="$<TARGET_FILE:rotorad>")

file(GLOB ROTORAD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${ROTORAD_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rotorad_test_support)
  add_dependencies(${name} rotorad)
  if(name STREQUAL "test_matrix_export")
    add_test(NAME ${name} COMMAND ${name} "~[octave]")  # the Octave case runs alone, below
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "unit")
endforeach()

# The Octave load of a .mat file as its own test, skipped (not passed) where Octave is absent.
add_test(NAME matrix_export_octave COMMAND test_matrix_export "[octave]")
set_tests_properties(matrix_export_octave PROPERTIES SKIP_RETURN_CODE 77 LABELS "unit")

add_test(NAME validation_report_smoke COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/validation_report.py --smoke --bin $<TARGET_FILE:rotorad> --flat-wake-profile $<TARGET_FILE:flat_wake_profile> --out ${CMAKE_BINARY_DIR}/validation_smoke)
set_tests_properties(validation_report_smoke PROPERTIES LABELS "report")

# The installed C++ package: install the built libraries into build/package_consumer/prefix, build
# examples/consumer against it with find_package(rotorad), run it (cmake/package_consumer_test.cmake).
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCONSUMER_SOURCE=${CMAKE_SOURCE_DIR}/examples/consumer
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/package_consumer -DCLI=$<TARGET_FILE:rotorad>
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 "-DGENERATOR=${CMAKE_GENERATOR}" -P ${CMAKE_SOURCE_DIR}/cmake/package_consumer_test.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 LABELS "package")

# The Python module's pytest suite (tests/python/test_*.py) with the module from build/python.
if(TARGET rotorad_python)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_module PROPERTIES TIMEOUT 900 LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ROTORAD_CLI=$<TARGET_FILE:rotorad>;ROTORAD_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()

# test_reliability checks that Ipopt restores the caller's OpenMP thread setting.
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_reliability PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(test_reliability PRIVATE ROTORAD_TEST_HAVE_OPENMP)
endif()
