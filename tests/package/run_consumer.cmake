# Installs the built project into a temporary prefix, then configures, builds and runs a separate
# consumer project that does find_package(ompl_kino_ro REQUIRED).
set(PREFIX ${BINARY_DIR}/package_test/prefix)
set(CONSUMER_BUILD ${BINARY_DIR}/package_test/consumer)
file(REMOVE_RECURSE ${BINARY_DIR}/package_test)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
# SANITIZER_FLAGS: the library's sanitizer flags (empty in a normal build).
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${CONSUMER_BUILD}
                        -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${SANITIZER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZER_FLAGS}"
                        RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer configure failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${CONSUMER_BUILD} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer build failed: ${rc}")
endif()
execute_process(COMMAND ${CONSUMER_BUILD}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer output: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer run failed: ${rc}")
endif()
if(NOT out MATCHES "consumer: ok")
  message(FATAL_ERROR "consumer did not report success")
endif()

# The installed tool draws pictures with its installed copy of scripts/plot_result.py
# (share/ompl_kino_ro, where it looks first). The library is found through LD_LIBRARY_PATH: the
# install sets no RPATH.
foreach(_script plot_result.py bench_report.py)
  if(NOT EXISTS ${PREFIX}/share/ompl_kino_ro/${_script})
    message(FATAL_ERROR "${_script} is not installed in ${PREFIX}/share/ompl_kino_ro")
  endif()
endforeach()
file(GLOB_RECURSE _okr_lib ${PREFIX}/libompl_kino_ro.so)
get_filename_component(_okr_lib_dir "${_okr_lib}" DIRECTORY)
set(_plot_dir ${BINARY_DIR}/package_test/plot)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${_okr_lib_dir}
                        ${PREFIX}/bin/ompl_kino_ro plan --scene walls --iterations 200 --out ${_plot_dir}
                        --plot ${_plot_dir}/plan.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed tool's plan --plot failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE no_matplotlib OUTPUT_QUIET ERROR_QUIET)
if(no_matplotlib)
  message(STATUS "/usr/bin/python3 has no matplotlib: the installed tool's picture is not checked (${err})")
elseif(NOT EXISTS ${_plot_dir}/plan.png)
  message(FATAL_ERROR "the installed tool wrote no picture: ${out}${err}")
endif()
