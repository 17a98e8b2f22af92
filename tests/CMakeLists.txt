find_package(GTest REQUIRED)
include(GoogleTest)

set(KF_TEST_WARNINGS -Wall -Wextra -Werror)
set(KF_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(KF_CHECKERS ${CMAKE_CURRENT_SOURCE_DIR}/checkers)


# CTest ignores a test's exit status once PASS_REGULAR_EXPRESSION is set: a run that
# prints the right line and then fails (a sanitizer's leak report at exit) would pass.
# So every test with a pass regex runs under tests/checkers/expect-status or expect-exit,
# which print "test failed: ..." on a wrong status, and fails on that line. The check
# at the end of this file stops the configuration if a pass regex is set any other way.
set(KF_FAILED_MARK "(^|\n)test failed: ")
# kf_add_test(NAME STATUS REGEX [SKIPPABLE] [LABELS L...] COMMAND ARGS...): COMMAND
# exits with STATUS and prints something matching REGEX. SKIPPABLE: exit status 77
# means it could not run here (tools/run-tests decides whether that fails the run).
function(kf_add_test name status regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "SKIPPABLE" "" "LABELS;COMMAND")
  set(skip)
  if(arg_SKIPPABLE)
    set(skip --skippable)
  endif()
  add_test(NAME ${name} COMMAND ${KF_CHECKERS}/expect-status ${skip} ${status} ${arg_COMMAND})
  set_property(GLOBAL APPEND PROPERTY KF_STATUS_CHECKED_TESTS ${name})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}"
                       FAIL_REGULAR_EXPRESSION "${KF_FAILED_MARK}" LABELS "${arg_LABELS}")
  if(arg_SKIPPABLE)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()


# A regex here must not contain ';': CMake would split it into a list of regexes,
# any one of which passes the test.
# kf_expect(TEST LABEL STATUS REGEX ARGS...): keyframe ARGS exits with STATUS, prints
# something matching REGEX, and (when STATUS is not 0) writes nothing to
# ${KF_WORK}/TEST. ARGS may use @OUT@ for that directory.
function(kf_expect test label status regex)
  string(REPLACE "@OUT@" "${KF_WORK}/${test}" args "${ARGN}")
  add_test(NAME ${test}
           COMMAND ${KF_CHECKERS}/expect-exit ${status} ${KF_WORK}/${test} $<TARGET_FILE:keyframe> ${args})
  set_property(GLOBAL APPEND PROPERTY KF_STATUS_CHECKED_TESTS ${test})
  set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}"
                       FAIL_REGULAR_EXPRESSION "${KF_FAILED_MARK}" LABELS ${label})
endfunction()
function(kf_cli_test name status regex)
  kf_expect(cli.${name} cli ${status} "${regex}" ${ARGN})
endfunction()
# Bad input (tests/bad/): status 1 (2 for usage errors), the message, nothing written.
function(kf_bad_test name status regex)
  kf_expect(bad.${name} cli ${status} "${regex}" ${ARGN})
endfunction()

set(KF_EXAMPLE ${PROJECT_SOURCE_DIR}/examples/fly-by.key)
set(KF_CAMERA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/camera)

# Every example of examples/.
file(GLOB KF_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/*.key)

# The tests of each folder, in its tests.cmake (one scope: what one defines, the
# later ones use).
include(unit/tests.cmake)
include(fuzz/tests.cmake)
include(checkers/tests.cmake)
include(cli/tests.cmake)
include(bad/tests.cmake)
include(golden/tests.cmake)
include(camera/tests.cmake)
include(render/tests.cmake)
include(pov/tests.cmake)
include(slurm/tests.cmake)
include(poses/tests.cmake)
include(gltf/tests.cmake)
include(plots/tests.cmake)
include(video/tests.cmake)
include(view/window.cmake)
include(make/tests.cmake)
include(blender/tests.cmake)
include(view/tests.cmake)
include(style/tests.cmake)
include(docs/tests.cmake)

# Every test with a pass regex checks its exit status: it was added by kf_add_test or
# kf_expect, which run it under a wrapper that prints "test failed: " on a wrong
# status and fail on that line. A pass regex set any other way (set_tests_properties,
# set_property, the fail regex copied by hand) would let CTest ignore the status, so
# it stops the configuration. Last in this file, when every test here exists
# (get_test_property sees only this directory's tests: a subdirectory with tests of
# its own would end with this check too).
get_property(kf_checked GLOBAL PROPERTY KF_STATUS_CHECKED_TESTS)
get_property(kf_all_tests DIRECTORY PROPERTY TESTS)
foreach(test ${kf_all_tests})
  get_test_property(${test} PASS_REGULAR_EXPRESSION pass)
  if(NOT "${pass}" STREQUAL "NOTFOUND" AND NOT test IN_LIST kf_checked)
    message(FATAL_ERROR "test ${test} has a PASS_REGULAR_EXPRESSION but does not check its exit "
                        "status: add it with kf_add_test() (tests/CMakeLists.txt)")
  endif()
endforeach()
