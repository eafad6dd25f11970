# Cross-checks of rigscope-cli against three.js (npm `three`, pinned by package-lock.json), run by node.
# They need node and `npm ci` in this folder; without node_modules they report "Skipped" (exit 77),
# without node they are registered as skipped too, so a local suite passes either way. Under CI=true (in
# the environment when ctest runs) every such skip is a failure instead (common.mjs skip()): CI never passes
# without them.

find_program(RIGSCOPE_NODE node)
set(_crosscheck_dir ${CMAKE_CURRENT_LIST_DIR})

function(rigscope_add_crosscheck name)
  if(RIGSCOPE_NODE)
    add_test(NAME ${name} COMMAND ${RIGSCOPE_NODE} ${_crosscheck_dir}/run.mjs ${ARGN})
  else()
    set(_no_node "echo 'SKIP: node not found: the three.js cross-checks need node 18+'")
    set(_in_ci "if [ \"$CI\" = true ]; then echo 'FAIL: CI=true: a cross-check that cannot run fails'; exit 1; fi")
    add_test(NAME ${name} COMMAND sh -c "${_no_node}; ${_in_ci}; exit 77")
  endif()
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "crosscheck"
                                          ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

set(_cli $<TARGET_FILE:rigscope-cli>)
# The CI rule itself: with CI=true a cross-check that cannot run (here: no real characters) must fail.
if(RIGSCOPE_NODE)
  add_test(NAME crosscheck_skip_fails_under_ci
           COMMAND env CI=true RIGSCOPE_TEST_ASSETS= ${RIGSCOPE_NODE} ${_crosscheck_dir}/run.mjs optimize_meep.mjs
                   --cli ${_cli} --assets)
  set_tests_properties(crosscheck_skip_fails_under_ci PROPERTIES LABELS "crosscheck"
                       PASS_REGULAR_EXPRESSION "^FAIL: .*CI=true: a cross-check that cannot run fails")
endif()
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
