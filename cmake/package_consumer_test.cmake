# ctest package_consumer (cmake -P): installs the libraries already built in BUILD_DIR into a
# prefix inside the build tree (no rebuild: cmake --install copies), configures and builds
# examples/consumer against that prefix alone with find_package(rotorad), runs it and checks its
# body8 eigenvalues against `rotorad linearize uh60a --speed 100 --reduce body8`.
#
# -DBUILD_DIR= -DCONSUMER_SOURCE= -DWORK_DIR= -DCLI= -DCXX_COMPILER= [-DLAUNCHER=] [-DGENERATOR=]
foreach(v BUILD_DIR CONSUMER_SOURCE WORK_DIR CLI CXX_COMPILER)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "package_consumer_test.cmake: -D${v}= is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${prefix})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component rotorad_Development)
if(NOT EXISTS ${prefix}/include/rotorad/analysis/trim.h)
  message(FATAL_ERROR "the install has no include/rotorad/analysis/trim.h")
endif()
file(GLOB_RECURSE config ${prefix}/*/rotoradConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "the install has no rotoradConfig.cmake")
endif()
get_filename_component(config_dir ${config} DIRECTORY)

# the consumer sees only the prefix: no source tree, no package registry
set(args -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
         -Drotorad_DIR=${config_dir} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(GENERATOR)
  list(APPEND args -G ${GENERATOR})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} ${args})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# with a .mat file to write: the library opens the installed plugin librotorad_matio.so (found by
# the RUNPATH that the package gives its consumers, io/plugin_loader.h), not the build tree's; the
# dynamic loader's report (LD_DEBUG=libs, on stderr) says which file it initialised
set(mat ${WORK_DIR}/consumer.mat)
file(REMOVE ${mat})
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${WORK_DIR}/build/rotorad_consumer ${mat}
                RESULT_VARIABLE rc OUTPUT_VARIABLE consumer ERROR_VARIABLE loader)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "running the consumer failed (${rc}):\n${consumer}")
endif()
message("${consumer}")
if(NOT consumer MATCHES "trim converged")
  message(FATAL_ERROR "the consumer's trim did not converge")
endif()
if(NOT EXISTS ${mat})
  message(FATAL_ERROR "the consumer wrote no ${mat}")
endif()
file(GLOB_RECURSE installed_plugin ${prefix}/*/librotorad_matio.so)
string(REGEX MATCH "calling init: [^\n]*librotorad_matio.so" mapped "${loader}")
if(NOT installed_plugin OR NOT mapped STREQUAL "calling init: ${installed_plugin}")
  message(FATAL_ERROR "the consumer's .mat plugin is \"${mapped}\", not the one installed under ${prefix} (${installed_plugin})")
endif()

# every eigenvalue (real, imag to 6 digits) as the CLI prints it, in the same order
run("rotorad linearize" ${CLI} linearize uh60a --speed 100 --reduce body8)
string(REGEX MATCHALL "\n +[-+0-9.e]+ +[-+0-9.e]+ +[-+0-9.e]+ +[-+0-9.e]+  [^\n]+" rows "${run_output}")
string(REGEX MATCHALL "\n[-+0-9.e]+ [-+0-9.e]+ [^\n]+" mine "${consumer}")
list(LENGTH rows n_cli)
list(LENGTH mine n_mine)
if(NOT n_cli EQUAL 8 OR NOT n_mine EQUAL 8)
  message(FATAL_ERROR "expected 8 eigenvalues from both, got ${n_cli} (CLI) and ${n_mine} (consumer)")
endif()
foreach(i RANGE 7)
  list(GET rows ${i} row)
  list(GET mine ${i} m)
  string(REGEX MATCH "([-+0-9.e]+) +([-+0-9.e]+) +[-+0-9.e]+ +[-+0-9.e]+  ([^\n]+)" _ "${row}")
  set(expected "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3}")
  string(STRIP "${m}" m)
  if(NOT m STREQUAL expected)
    message(FATAL_ERROR "eigenvalue ${i}: consumer \"${m}\", CLI \"${expected}\"")
  endif()
endforeach()
message("package_consumer: 8 body8 eigenvalues agree with the CLI")
