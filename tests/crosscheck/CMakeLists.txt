# Cross-checks of rigscope-cli against three.js (npm `three`, pinned by package-lock.json), run by node.
# They need node and `npm ci` in this folder; without node_modules they report "Skipped" (exit 77),
# without node they are registered as skipped too, so the suite passes either way.

find_program(RIGSCOPE_NODE node)
set(_crosscheck_dir ${CMAKE_CURRENT_LIST_DIR})

function(rigscope_add_crosscheck name)
  if(RIGSCOPE_NODE)
    add_test(NAME ${name} COMMAND ${RIGSCOPE_NODE} ${_crosscheck_dir}/run.mjs ${ARGN})
  else()
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIP: node not found: the three.js cross-checks need node 18+'; exit 77")
  endif()
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "crosscheck"
                                          ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

set(_cli $<TARGET_FILE:rigscope-cli>)
rigscope_add_crosscheck(crosscheck_optimize_meep_sample optimize_meep.mjs --cli ${_cli} --sample ${RIGSCOPE_SAMPLE_CHARACTER})
rigscope_add_crosscheck(crosscheck_optimize_meep_synthetic optimize_meep.mjs --cli ${_cli} --synthetic)
rigscope_add_crosscheck(crosscheck_optimize_meep_assets optimize_meep.mjs --cli ${_cli} --assets ${RIGSCOPE_TEST_ASSETS})
rigscope_add_crosscheck(crosscheck_optimize_lossless_sample lossless_three.mjs --cli ${_cli} --sample ${RIGSCOPE_SAMPLE_CHARACTER})
rigscope_add_crosscheck(crosscheck_optimize_lossless_synthetic lossless_three.mjs --cli ${_cli} --synthetic)
rigscope_add_crosscheck(crosscheck_optimize_lossless_assets lossless_three.mjs --cli ${_cli} --assets ${RIGSCOPE_TEST_ASSETS})
rigscope_add_crosscheck(crosscheck_bounds_sample bounds_three.mjs --cli ${_cli} --sample ${RIGSCOPE_SAMPLE_CHARACTER})
rigscope_add_crosscheck(crosscheck_bounds_synthetic bounds_three.mjs --cli ${_cli} --synthetic)
rigscope_add_crosscheck(crosscheck_bounds_assets bounds_three.mjs --cli ${_cli} --assets ${RIGSCOPE_TEST_ASSETS})
# map --write-vrm against @pixiv/three-vrm: every mapped bone is three-vrm's humanoid bone on the same node.
rigscope_add_crosscheck(crosscheck_vrm_three_assets vrm_three.mjs --cli ${_cli} --assets ${RIGSCOPE_TEST_ASSETS})

# The three.js-made golden cases for the core meep pass (same-time keys the CLI cannot be given): the node
# check keeps the committed file equal to what the pinned three.js gives; the Qt test needs no node.
rigscope_add_crosscheck(crosscheck_meep_golden_current make_meep_golden.mjs --check)
if(COMMAND rigscope_add_test)
  rigscope_add_test(NAME test_crosscheck_meep_golden SOURCES ${_crosscheck_dir}/test_crosscheck_meep_golden.cpp
                    LABELS crosscheck)
endif()
