# Installs the build into a scratch prefix and runs the installed broach on a one-run
# sweep and its maps, figures included: the executable must find its plotting script under
# PREFIX/share/broach/scripts. Run by CTest (tests/CMakeLists.txt) with BUILD, PREFIX, CASE.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f bin/broach share/broach/scripts/plot_maps.py share/broach/scripts/plot_gap.py
          share/broach/scripts/plot_quasi_steady.py)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(WRITE ${PREFIX}/work/spec.json "{\"case\": \"${CASE}\", \"grid\": {\"Fr\": [0.4], \"H_over_lambda\": [0.06], \"lambda_over_L\": [1.2], \"heading_deg\": [0]}, \"run\": {\"duration_s\": 2, \"panels_along\": 16}}")
execute_process(COMMAND ${PREFIX}/bin/broach sweep ${PREFIX}/work/spec.json -o ${PREFIX}/work/s.h5 -j 1
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed broach sweep failed (${rc}): ${err}")
endif()
# The installed script is marked so that its run leaves a file beside the index: the
# executable must take PREFIX/share/broach/scripts before any other place (BROACH_SCRIPTS_DIR
# unset), the source tree included.
set(script ${PREFIX}/share/broach/scripts/plot_maps.py)
file(READ ${script} text)
file(WRITE ${script} "import os, sys\nopen(os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])), 'installed_script_ran'), 'w').close()\n${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=BROACH_SCRIPTS_DIR
                        ${PREFIX}/bin/broach maps ${PREFIX}/work/s.h5 --out ${PREFIX}/work/maps
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed broach maps failed (${rc}): ${err}")
endif()
if(NOT EXISTS ${PREFIX}/work/maps/installed_script_ran)
  message(FATAL_ERROR "broach maps did not run the installed plot_maps.py")
endif()
file(GLOB pngs ${PREFIX}/work/maps/*.png)
if(NOT pngs)
  message(FATAL_ERROR "the installed broach drew no figure")
endif()
file(REMOVE_RECURSE ${PREFIX})
