# GoogleTest (libgtest-dev, libgmock-dev), for the test suite.
if(NOT TARGET ext::gtest)
  find_package(GTest REQUIRED)
  add_library(ext::gtest INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::gtest INTERFACE GTest::gtest GTest::gmock)
  add_library(ext::gtest_main INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::gtest_main INTERFACE GTest::gtest_main GTest::gmock)
endif()
