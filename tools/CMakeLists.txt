add_executable(gestalt main.cpp commands.cpp)
target_link_libraries(gestalt PRIVATE gestalt_kernel gestalt_io)
