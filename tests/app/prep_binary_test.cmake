# The installed binary's prep command: a real package from the bundled DTM and CORINE raster
# (exit 0, the three COGs and the manifest), then bad input (an unknown legend, a missing file,
# no anchor): exit code 2, a message naming what is wrong, and no package. Run by CTest.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(dem "${SOURCE_DIR}/data/lanjaron/cnig_mdt_lanjaron_25m.tif")
set(clc "${SOURCE_DIR}/data/lanjaron/clc2018_lanjaron_25m.tif")

execute_process(COMMAND "${LITTORAL}" prep --dem "${dem}" --lcc "${clc}" --legend corine
                        --anchor 36.958,-3.459 --resolution 100 --out "${WORK_DIR}/good"
                RESULT_VARIABLE code ERROR_VARIABLE stderr OUTPUT_VARIABLE stdout)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "prep failed (${code}): ${stderr}")
endif()
foreach(file elevation.tif water.tif classes.tif manifest.json)
  if(NOT EXISTS "${WORK_DIR}/good/${file}")
    message(FATAL_ERROR "the package lacks ${file}")
  endif()
endforeach()
if(NOT stderr MATCHES "writing elevation COG.*done in")
  message(FATAL_ERROR "no progress lines on stderr: ${stderr}")
endif()

function(expect_refusal name expected)
  execute_process(COMMAND "${LITTORAL}" prep ${ARGN} --out "${WORK_DIR}/${name}"
                  RESULT_VARIABLE code ERROR_VARIABLE stderr OUTPUT_VARIABLE stdout)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "${name}: expected exit code 2, got ${code}: ${stderr}")
  endif()
  if(NOT stderr MATCHES "${expected}")
    message(FATAL_ERROR "${name}: message does not say '${expected}': ${stderr}")
  endif()
  if(EXISTS "${WORK_DIR}/${name}")
    message(FATAL_ERROR "${name}: a package directory was created")
  endif()
endfunction()
expect_refusal(bad_legend "legend 'corrine' is neither a built-in legend.*did you mean 'corine'"
               --dem "${dem}" --lcc "${clc}" --legend corrine --anchor 36.958,-3.459)
expect_refusal(missing "nope.tif: cannot be read as a raster" --dem "${SOURCE_DIR}/nope.tif"
               --anchor 36.958,-3.459)
expect_refusal(no_anchor "exactly one of --anchor LAT,LON and --scene" --dem "${dem}")
expect_refusal(bad_anchor "--anchor '36.9:-3' is not LAT,LON" --dem "${dem}" --anchor 36.9:-3)
message(STATUS "ok")
