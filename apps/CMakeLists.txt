# The freecool command: main.cpp plus one <name>_command.cpp per subcommand, found here and
# registered through a generated list, so adding a subcommand touches no shared file.
file(GLOB FREECOOL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
set(FREECOOL_COMMAND_LIST "")
foreach(source ${FREECOOL_COMMAND_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_command$" "" name ${stem})
  string(APPEND FREECOOL_COMMAND_LIST "FREECOOL_COMMAND(${name})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/commands.inc CONTENT "${FREECOOL_COMMAND_LIST}")

add_executable(freecool main.cpp common.cpp classification_options.cpp json_schema.cpp
                        ${FREECOOL_COMMAND_SOURCES})
target_include_directories(freecool PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(freecool PRIVATE freecool_core freecool_stability freecool_particles
                                       freecool_hydro freecool_comparisons CLI11::CLI11 fmt::fmt)
install(TARGETS freecool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
