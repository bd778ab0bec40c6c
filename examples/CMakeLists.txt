# Examples: each runs in CI (registered as a test in tests/CMakeLists.txt) and writes into out/.
add_executable(example_wheel wheel.cpp)
target_link_libraries(example_wheel PRIVATE gestalt_kernel gestalt_io)
