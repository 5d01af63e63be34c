# SPDX-License-Identifier: MIT
graspkit_add_test(report
  SRCS
    charts_test.cc
    html_page_test.cc
  LINK_LIBS graspkit_report
)
# Every kind of page made from the samples by the real binary and loaded in headless
# chromium (skipped with a message when it is not installed: scripts/install-deps --tests
# installs it); screenshots are kept in the build folder's test-artifacts/report/.
graspkit_add_test(report_browser
  SRCS
    browser.cc
    browser_test.cc
  LINK_LIBS graspkit_report opencv_imgcodecs nlohmann_json::nlohmann_json
  LABELS cli
)
target_compile_definitions(test_report_browser PRIVATE GRASPKIT_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/test-artifacts/report")
