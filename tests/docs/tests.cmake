# What README.md says about the repository is still true (tests/docs/readme_check.py):
# its Layout names every folder and tool and nothing gone, every link in it and in
# docs/ leads to a heading, every make target, make variable and keyframe option it
# names exists, and its labels and named tests are the suite's.
set(KF_README ${PROJECT_SOURCE_DIR}/README.md)
set(KF_README_CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_check.py)

kf_add_test(docs.readme-layout 0 "readme_check layout: all true" LABELS docs
            COMMAND ${KF_README_CHECK} layout ${KF_README} ${PROJECT_SOURCE_DIR})
kf_add_test(docs.links 0 "readme_check links: all true" LABELS docs
            COMMAND ${KF_README_CHECK} links ${PROJECT_SOURCE_DIR})
# The README, and the docs that took its lists of targets and options.
foreach(page README.md docs/make.md docs/options.md)
  get_filename_component(name ${page} NAME_WE)
  string(TOLOWER ${name} name)
  kf_add_test(docs.${name}-names 0 "readme_check names: all true" LABELS docs
              COMMAND ${KF_README_CHECK} names ${PROJECT_SOURCE_DIR}/${page} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:keyframe>)
endforeach()
kf_add_test(docs.readme-tests 0 "readme_check tests: all true" LABELS docs
            COMMAND ${KF_README_CHECK} tests ${KF_README} ${CMAKE_BINARY_DIR})

# Each check fails on a broken copy of the README, naming what was broken
# (tests/docs/broken-copy: the sed scripts, then the check with @COPY@ for the copy).
# kf_broken_readme(NAME REGEX SED_SCRIPT... -- CHECK_ARGS...)
function(kf_broken_readme name regex)
  kf_add_test(docs.${name} 1 "${regex}" LABELS docs
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/broken-copy ${KF_README} ${KF_WORK}/docs/${name}/README.md
                      ${ARGN})
endfunction()
kf_broken_readme(readme-layout-broken
  "the Layout does not name docs/camera.md.*the Layout names docs/no-such.md, which git does not track"
  "/^- \\[docs\\/camera.md\\]/d" "$a - `docs/no-such.md`: gone"
  -- ${KF_README_CHECK} layout @COPY@ ${PROJECT_SOURCE_DIR})
kf_broken_readme(links-broken
  "a link to docs/camera.md#no-such-heading: no heading.*a link to docs/no-such.md: no file"
  "$a [a](docs/camera.md#no-such-heading) [b](docs/no-such.md)"
  -- ${KF_README_CHECK} links ${PROJECT_SOURCE_DIR} --as README.md @COPY@)
kf_broken_readme(readme-names-broken
  "names `make no-such-target`, which is not a target.*names the make variable NO_SUCH_VARIABLE.*names the option --no-such-option"
  "$a\\    make no-such-target NO_SUCH_VARIABLE=1 KFLAGS=\"--no-such-option\""
  -- ${KF_README_CHECK} names @COPY@ ${PROJECT_SOURCE_DIR} $<TARGET_FILE:keyframe>)
kf_broken_readme(readme-tests-broken
  "lists the label no-such-label, which no test has.*does not list the label style.*names the test render.no-such-test.*says 1 tests, ctest lists"
  "s/`docs`, `style`)/`docs`, `no-such-label`)/" "s/`render.stop-rerun`/`render.no-such-test`/" "s/([0-9]* tests/(1 tests/"
  -- ${KF_README_CHECK} tests @COPY@ ${CMAKE_BINARY_DIR})
