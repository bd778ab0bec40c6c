add_executable(gestalt main.cpp commands.cpp render_command.cpp procedural_command.cpp particles_command.cpp simplify_command.cpp volume_command.cpp)
target_link_libraries(gestalt PRIVATE gestalt_kernel gestalt_io)
