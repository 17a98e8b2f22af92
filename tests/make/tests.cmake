# What make itself costs (tests/make/): a package check remembered until a package is
# removed; a configure only when the build folder's options change.
kf_add_test(make.package-stamps 0 "package-stamps: a stamped check asks dpkg nothing. a package removed after it, or during it, is found missing" SKIPPABLE
            LABELS make COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make/package-stamps ${PROJECT_SOURCE_DIR} ${KF_WORK}/make-package-stamps)
kf_add_test(make.configure-once 0 "configure-once: a new folder configured with Ninja. make build and make build-tests with nothing changed configured nothing" SKIPPABLE
            LABELS make COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make/configure-once ${PROJECT_SOURCE_DIR} ${KF_WORK}/make-configure-once)
